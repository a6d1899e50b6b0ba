// The fused pass of the vocabulary's distances: d² = (squared descriptor distance) · f(|θ − θ_c|)² for one row
// against a run of columns, compiled once per instruction set (foreach_kernel_isa.hpp) so that the straight-line loop
// is vectorised by the compiler for AVX-512 and AVX2 even in a build without -march. With CAIRN_KERNEL_NS defined
// this file is the body of one copy.
#if !defined(CAIRN_KERNEL_NS)
#if !defined(CAIRN_VOCAB_DETAIL_PENALISED_ROWS_HPP)
#define CAIRN_VOCAB_DETAIL_PENALISED_ROWS_HPP

#include <cstddef>

#include "cairn/core/detail/kernel_isa.hpp"
#include "cairn/core/detail/simd.hpp"
#include "cairn/vocab/altitude.hpp"

#define CAIRN_KERNEL_BODY "cairn/vocab/detail/penalised_rows.hpp"
#include "cairn/core/detail/foreach_kernel_isa.hpp"

namespace cairn::detail {

/// out[c] = squared[c] · f(angle_gap(θ, angle[c]))² in double for c < count (squared[c] alone when the penalty is
/// disabled), in the copy `isa` names. The least d over columns is the square root of the least of these (the root
/// is monotone), so no root is taken per pair. The copies agree to about 10⁻¹⁵ relative; they give the same bits
/// unless the compiler fuses multiply-adds in the FMA copies (GCC does in its default GNU mode; Clang is told not to).
template <class T>
void penalised_squared_row(kernel_isa isa, const T* squared, const double* angle, std::size_t count, double theta,
                           const AltitudePenalty& penalty, double* out) {
  CAIRN_DETAIL_KERNEL_DISPATCH(isa, penalised_squared_row<T>(squared, angle, count, theta, penalty.a, penalty.b,
                                                             penalty.c, penalty.enabled, out))
}

}  // namespace cairn::detail

#endif
#else

namespace cairn::detail::CAIRN_KERNEL_NS {

template <class T>
void penalised_squared_row(const T* __restrict squared, const double* __restrict angle, std::size_t count, double theta,
                           double a, double b, double k, bool enabled, double* __restrict out) noexcept {
  if (!enabled) {
    for (std::size_t c = 0; c < count; ++c) out[c] = static_cast<double>(squared[c]);
    return;
  }
  // In copies of four or more double lanes the conditionals (the angle's wrap, the exp's clamps) are made by bit
  // masks, so that GCC vectorises the loop under -ftrapping-math (it if-converts conditional values only with
  // AVX-512 masking: with plain conditionals the AVX2 copy ran scalar, 6–7× slower than the AVX-512 one). In the
  // two-lane and scalar copies plain conditionals are faster. Same values either way.
  constexpr bool by_masks = simd::Vec<double>::width >= 4;
  for (std::size_t c = 0; c < count; ++c) {
    const double x = angle_gap<by_masks>(theta, angle[c]);
    const double f = 1.0 + a * exp_polynomial<by_masks>(b * exp_polynomial<by_masks>(k * x));
    out[c] = static_cast<double>(squared[c]) * (f * f);
  }
}

}  // namespace cairn::detail::CAIRN_KERNEL_NS

#endif
