// e^y as branch-free straight-line code that vectorises inside the per-instruction-set kernels (the vocabulary's
// altitude penalty, the logistic of REINFORCE's Bernoulli units): Cody–Waite reduction and a degree-13 polynomial.
#pragma once

#include <bit>
#include <cstdint>

#if defined(__GNUC__) || defined(__clang__)
#define CAIRN_DETAIL_EXP_INLINE [[gnu::always_inline]] inline
#else
#define CAIRN_DETAIL_EXP_INLINE inline
#endif

namespace cairn::detail {

/// condition ? if_true : if_false, chosen by bit masks rather than a branch. Always inlined. Under GCC's default
/// -ftrapping-math a conditional floating-point value (a ternary, std::min/max) in a loop is control flow that GCC
/// if-converts only with AVX-512's masked arithmetic, so such a loop stays scalar in an AVX2 copy of a kernel; masks
/// are plain data and vectorise. In scalar code a well-predicted branch is cheaper (the masks cross to the integer
/// registers and back), hence the choice the functions below leave to their caller.
CAIRN_DETAIL_EXP_INLINE double select_double(bool condition, double if_true, double if_false) noexcept {
  const std::uint64_t mask = std::uint64_t{0} - static_cast<std::uint64_t>(condition);  // all ones when true
  return std::bit_cast<double>((std::bit_cast<std::uint64_t>(if_true) & mask) |
                               (std::bit_cast<std::uint64_t>(if_false) & ~mask));
}

/// condition ? if_true : if_false: by masks (select_double) when ByMasks, else as a plain conditional. Same value.
template <bool ByMasks>
CAIRN_DETAIL_EXP_INLINE double choose_double(bool condition, double if_true, double if_false) noexcept {
  if constexpr (ByMasks) {
    return select_double(condition, if_true, if_false);
  } else {
    return condition ? if_true : if_false;
  }
}

/// e^y for y in [−708, 709] (clamped there; NaN stays NaN), within 2 ulp of the exact value: y = n·ln 2 + r with |r| ≤
/// ln 2 / 2, e^r by its Taylor polynomial of degree 13 (truncation below 10⁻¹⁷ relative), times 2^n assembled in the
/// exponent bits. Branch-free straight-line code, so loops over it vectorise; the same bits on every machine unless the
/// compiler fuses multiply-adds (GCC's GNU mode at -O2 does; Clang's default fusing is switched off here). Always
/// inlined, so that the kernels' loops over it vectorise. ByMasks = true clamps by bit masks (choose_double), for
/// loops compiled for AVX2 or wider, which GCC then vectorises; the default clamps by plain conditionals, faster in
/// scalar code. Both give the same bits.
template <bool ByMasks = false>
CAIRN_DETAIL_EXP_INLINE double exp_polynomial(double y) noexcept {
#if defined(__clang__)
#pragma clang fp contract(off)  // Clang fuses a·b + c by default; every copy must round the same
#endif
  constexpr double log2e = 1.4426950408889634074;
  constexpr double ln2_hi = 6.93147180369123816490e-01;  // the upper bits of ln 2: n·ln2_hi is exact for |n| < 2^20
  constexpr double ln2_lo = 1.90821492927058770002e-10;
  constexpr double shifter = 0x1.8p52;  // adding it rounds to an integer, which lands in the low mantissa bits
  y = choose_double<ByMasks>(y < -708.0, -708.0, y);
  y = choose_double<ByMasks>(y > 709.0, 709.0, y);
  const double t = y * log2e + shifter;
  const double n = t - shifter;
  const double r = (y - n * ln2_hi) - n * ln2_lo;
  double p = 1.0 / 6227020800.0;  // 1/13!
  p = p * r + 1.0 / 479001600.0;
  p = p * r + 1.0 / 39916800.0;
  p = p * r + 1.0 / 3628800.0;
  p = p * r + 1.0 / 362880.0;
  p = p * r + 1.0 / 40320.0;
  p = p * r + 1.0 / 5040.0;
  p = p * r + 1.0 / 720.0;
  p = p * r + 1.0 / 120.0;
  p = p * r + 1.0 / 24.0;
  p = p * r + 1.0 / 6.0;
  p = p * r + 0.5;
  p = p * r + 1.0;
  p = p * r + 1.0;
  // 2^n: the bits of t are those of the shifter plus n; move n + 1023 into the exponent field
  const std::uint64_t exponent =
      (std::bit_cast<std::uint64_t>(t) + (std::uint64_t{1023} - std::bit_cast<std::uint64_t>(shifter))) << 52;
  return p * std::bit_cast<double>(exponent);
}

}  // namespace cairn::detail
