// A minimal vector abstraction for the SIMD kernels: load, store, broadcast, subtract, multiply-add and a
// correctly rounded square root, for float and double, once per instruction set in its own namespace:
// cairn::detail::avx512::simd, avx2::simd (AVX2 with FMA), sse2::simd, neon::simd (AArch64) and scalar::simd,
// each compiled for its target by attribute (see kernel_isa.hpp), so that one binary holds them all and picks one
// at run time. Every operation is one IEEE-754 operation per lane, except that multiply-add is fused where the
// copy has FMA (`fused` below; Eigen's packet psqrt is not used: under EIGEN_FAST_MATH it is an approximation).
#pragma once

#include <cmath>
#include <cstddef>
#include <cstdint>

#include "cairn/core/detail/kernel_isa.hpp"

#if defined(CAIRN_DETAIL_KERNEL_AVX512) || defined(CAIRN_DETAIL_KERNEL_AVX2) || defined(CAIRN_DETAIL_KERNEL_SSE2)
#include <immintrin.h>
#endif
#if defined(CAIRN_DETAIL_KERNEL_NEON)
#include <arm_neon.h>
#endif

/// In each namespace <isa>::simd: Vec<T> with `type` (the register), `width` (lanes), and the static operations
/// below; `register_count` (vector registers), `fused` (whether mul_add rounds once).
/// `mul_add(a, b, c)` is a·b + c, fused (one rounding) in the copies with FMA, two roundings otherwise.
/// The unfused form is much slower in the distance kernel (subtraction and addition then compete for the FP-add
/// pipes; docs/density_tree.md has the measurement), so the kernels fuse where they can; docs/density_tree.md says what
/// that means for agreement between copies and with the generic path. With width > 1 also: `mask`, less / equal
/// (ordered), any, select(m, a, b) = m ? a : b per lane, both (and), lanes_below(k) (lanes 0 … k−1 set, 0 < k < width),
/// and load_bits / store_bits, which move the bit patterns of unsigned integers of T's size through T registers.
/// AVX-512 only, for the register kernels (float; they need 32 registers): Vec<float>::min (of two non-NaN
/// values), min_bits (unsigned minimum of the bit patterns), reduce_min (least lane), reduce_min_bits(m, a) (least
/// bit pattern among the lanes in m, all ones when m is empty), widen (to two registers of doubles), load_first
/// and transpose16; all (every lane set) for both types; Vec<double>::add and div (the contributions).

#if defined(CAIRN_DETAIL_KERNEL_AVX512)
#if !defined(CAIRN_DETAIL_AVX512_IN_BASELINE)
CAIRN_DETAIL_TARGET_PUSH(CAIRN_DETAIL_TARGET_AVX512)
#endif
namespace cairn::detail::avx512::simd {

template <class T>
struct Vec;
inline constexpr bool fused = true;
inline constexpr int register_count = 32;

template <>
struct Vec<float> {
  using type = __m512;
  static constexpr std::size_t width = 16;
  static type load(const float* p) noexcept { return _mm512_loadu_ps(p); }
  static void store(float* p, type a) noexcept { _mm512_storeu_ps(p, a); }
  static type set1(float x) noexcept { return _mm512_set1_ps(x); }
  static type zero() noexcept { return _mm512_setzero_ps(); }
  static type sub(type a, type b) noexcept { return _mm512_sub_ps(a, b); }
  static type mul_add(type a, type b, type c) noexcept { return _mm512_fmadd_ps(a, b, c); }
  // The masked form with a full mask is the same vsqrtps; the plain one trips GCC 12's -Wuninitialized.
  static type sqrt(type a) noexcept { return _mm512_maskz_sqrt_ps(static_cast<__mmask16>(0xFFFF), a); }
  using mask = __mmask16;
  static mask less(type a, type b) noexcept { return _mm512_cmp_ps_mask(a, b, _CMP_LT_OQ); }
  static mask equal(type a, type b) noexcept { return _mm512_cmp_ps_mask(a, b, _CMP_EQ_OQ); }
  static bool any(mask m) noexcept { return m != 0; }
  static type select(mask m, type a, type b) noexcept { return _mm512_mask_blend_ps(m, b, a); }
  static mask both(mask a, mask b) noexcept { return static_cast<mask>(a & b); }
  static mask lanes_below(std::size_t k) noexcept { return static_cast<mask>((1u << k) - 1u); }  // 0 < k < 16
  static type load_bits(const std::uint32_t* p) noexcept { return _mm512_castsi512_ps(_mm512_loadu_si512(p)); }
  static void store_bits(std::uint32_t* p, type a) noexcept { _mm512_storeu_si512(p, _mm512_castps_si512(a)); }
  // For the squared-key parent scan (only where there are 32 registers and mask registers):
  // (maskz forms with a full mask: the plain ones trip GCC 12's -Wmaybe-uninitialized, as sqrt above)
  static type min(type a, type b) noexcept { return _mm512_maskz_min_ps(all(), a, b); }
  static type min_bits(type a, type b) noexcept {  // unsigned minimum of the bit patterns
    return _mm512_castsi512_ps(_mm512_maskz_min_epu32(all(), _mm512_castps_si512(a), _mm512_castps_si512(b)));
  }
  static mask all() noexcept { return static_cast<mask>(0xFFFF); }
  /// Loads the first `count` (1 … 16) floats at p, the other lanes 0 (no access beyond p + count).
  static type load_first(const float* p, std::size_t count) noexcept {
    return _mm512_maskz_loadu_ps(count >= 16 ? all() : static_cast<mask>((1u << count) - 1u), p);
  }
  /// Transposes 16 registers as a 16 × 16 matrix (r[i] lane j ↔ r[j] lane i): four stages that swap the
  /// off-diagonal b × b blocks, b = 8, 4, 2, 1, with two-source permutes.
  static void transpose16(type* r) noexcept {
    struct Tables {  // stage s (b = 8 >> s): lane j of the first / second result
      alignas(64) std::int32_t low[4][16];
      alignas(64) std::int32_t high[4][16];
    };
    static constexpr Tables tables = [] {
      Tables t{};
      for (int s = 0; s < 4; ++s) {
        const int b = 8 >> s;
        for (int j = 0; j < 16; ++j) {
          t.low[s][j] = (j & b) == 0 ? j : 16 + j - b;
          t.high[s][j] = (j & b) == 0 ? j + b : 16 + j;
        }
      }
      return t;
    }();
#pragma GCC unroll 4
    for (int s = 0; s < 4; ++s) {
      const int b = 8 >> s;
      const __m512i lo = _mm512_load_si512(tables.low[s]), hi = _mm512_load_si512(tables.high[s]);
#pragma GCC unroll 16
      for (int i = 0; i < 16; ++i) {
        if ((i & b) != 0) continue;
        const type a = r[i], c = r[i + b];
        r[i] = _mm512_permutex2var_ps(a, lo, c);
        r[i + b] = _mm512_permutex2var_ps(a, hi, c);
      }
    }
  }
  /// The 16 lanes as two registers of 8 doubles (exact).
  static void widen(type a, __m512d& low, __m512d& high) noexcept {
    low = _mm512_maskz_cvtps_pd(0xFF, _mm256_castpd_ps(_mm512_maskz_extractf64x4_pd(0xF, _mm512_castps_pd(a), 0)));
    high = _mm512_maskz_cvtps_pd(0xFF, _mm256_castpd_ps(_mm512_maskz_extractf64x4_pd(0xF, _mm512_castps_pd(a), 1)));
  }
  // Halving reductions written out with masked extracts: GCC 12's _mm512_reduce_* and 512 → 256 casts trip the
  // same warning.
  static float reduce_min(type a) noexcept {
    const __m256 lo = _mm256_castpd_ps(_mm512_maskz_extractf64x4_pd(0xF, _mm512_castps_pd(a), 0));
    const __m256 hi = _mm256_castpd_ps(_mm512_maskz_extractf64x4_pd(0xF, _mm512_castps_pd(a), 1));
    const __m256 m8 = _mm256_min_ps(lo, hi);
    const __m128 m4 = _mm_min_ps(_mm256_castps256_ps128(m8), _mm256_extractf128_ps(m8, 1));
    const __m128 m2 = _mm_min_ps(m4, _mm_movehl_ps(m4, m4));
    return _mm_cvtss_f32(_mm_min_ss(m2, _mm_shuffle_ps(m2, m2, 1)));
  }
  /// The least bit pattern (as unsigned) of the lanes in m; all ones when m is empty.
  static std::uint32_t reduce_min_bits(mask m, type a) noexcept {
    const __m512i x = _mm512_mask_blend_epi32(m, _mm512_set1_epi32(-1), _mm512_castps_si512(a));
    const __m256i m8 =
        _mm256_min_epu32(_mm512_maskz_extracti64x4_epi64(0xF, x, 0), _mm512_maskz_extracti64x4_epi64(0xF, x, 1));
    const __m128i m4 = _mm_min_epu32(_mm256_castsi256_si128(m8), _mm256_extracti128_si256(m8, 1));
    const __m128i m2 = _mm_min_epu32(m4, _mm_shuffle_epi32(m4, 0x4E));
    return static_cast<std::uint32_t>(_mm_cvtsi128_si32(_mm_min_epu32(m2, _mm_shuffle_epi32(m2, 0xB1))));
  }
};

template <>
struct Vec<double> {
  using type = __m512d;
  static constexpr std::size_t width = 8;
  static type load(const double* p) noexcept { return _mm512_loadu_pd(p); }
  static void store(double* p, type a) noexcept { _mm512_storeu_pd(p, a); }
  static type set1(double x) noexcept { return _mm512_set1_pd(x); }
  static type zero() noexcept { return _mm512_setzero_pd(); }
  static type sub(type a, type b) noexcept { return _mm512_sub_pd(a, b); }
  static type mul_add(type a, type b, type c) noexcept { return _mm512_fmadd_pd(a, b, c); }
  static type sqrt(type a) noexcept { return _mm512_maskz_sqrt_pd(static_cast<__mmask8>(0xFF), a); }
  using mask = __mmask8;
  static mask less(type a, type b) noexcept { return _mm512_cmp_pd_mask(a, b, _CMP_LT_OQ); }
  static mask equal(type a, type b) noexcept { return _mm512_cmp_pd_mask(a, b, _CMP_EQ_OQ); }
  static bool any(mask m) noexcept { return m != 0; }
  static type select(mask m, type a, type b) noexcept { return _mm512_mask_blend_pd(m, b, a); }
  static mask both(mask a, mask b) noexcept { return static_cast<mask>(a & b); }
  static mask lanes_below(std::size_t k) noexcept { return static_cast<mask>((1u << k) - 1u); }  // 0 < k < 8
  static type load_bits(const std::uint64_t* p) noexcept { return _mm512_castsi512_pd(_mm512_loadu_si512(p)); }
  static void store_bits(std::uint64_t* p, type a) noexcept { _mm512_storeu_si512(p, _mm512_castpd_si512(a)); }
  static mask all() noexcept { return static_cast<mask>(0xFF); }
  static type add(type a, type b) noexcept { return _mm512_add_pd(a, b); }
  static type div(type a, type b) noexcept { return _mm512_div_pd(a, b); }
};

}  // namespace cairn::detail::avx512::simd
#if !defined(CAIRN_DETAIL_AVX512_IN_BASELINE)
CAIRN_DETAIL_TARGET_POP
#endif
#endif

#if defined(CAIRN_DETAIL_KERNEL_AVX2)
#if !defined(CAIRN_DETAIL_AVX2_IN_BASELINE)
CAIRN_DETAIL_TARGET_PUSH(CAIRN_DETAIL_TARGET_AVX2)
#endif
namespace cairn::detail::avx2::simd {

template <class T>
struct Vec;
inline constexpr bool fused = true;
inline constexpr int register_count = 16;

template <>
struct Vec<float> {
  using type = __m256;
  static constexpr std::size_t width = 8;
  static type load(const float* p) noexcept { return _mm256_loadu_ps(p); }
  static void store(float* p, type a) noexcept { _mm256_storeu_ps(p, a); }
  static type set1(float x) noexcept { return _mm256_set1_ps(x); }
  static type zero() noexcept { return _mm256_setzero_ps(); }
  static type sub(type a, type b) noexcept { return _mm256_sub_ps(a, b); }
  static type mul_add(type a, type b, type c) noexcept { return _mm256_fmadd_ps(a, b, c); }
  static type sqrt(type a) noexcept { return _mm256_sqrt_ps(a); }
  using mask = __m256;
  static mask less(type a, type b) noexcept { return _mm256_cmp_ps(a, b, _CMP_LT_OQ); }
  static mask equal(type a, type b) noexcept { return _mm256_cmp_ps(a, b, _CMP_EQ_OQ); }
  static bool any(mask m) noexcept { return _mm256_movemask_ps(m) != 0; }
  static type select(mask m, type a, type b) noexcept { return _mm256_blendv_ps(b, a, m); }
  static mask both(mask a, mask b) noexcept { return _mm256_and_ps(a, b); }
  static mask lanes_below(std::size_t k) noexcept {
    return _mm256_cmp_ps(_mm256_setr_ps(0, 1, 2, 3, 4, 5, 6, 7), _mm256_set1_ps(static_cast<float>(k)), _CMP_LT_OQ);
  }
  static type load_bits(const std::uint32_t* p) noexcept {
    return _mm256_castsi256_ps(_mm256_loadu_si256(reinterpret_cast<const __m256i*>(p)));
  }
  static void store_bits(std::uint32_t* p, type a) noexcept {
    _mm256_storeu_si256(reinterpret_cast<__m256i*>(p), _mm256_castps_si256(a));
  }
};

template <>
struct Vec<double> {
  using type = __m256d;
  static constexpr std::size_t width = 4;
  static type load(const double* p) noexcept { return _mm256_loadu_pd(p); }
  static void store(double* p, type a) noexcept { _mm256_storeu_pd(p, a); }
  static type set1(double x) noexcept { return _mm256_set1_pd(x); }
  static type zero() noexcept { return _mm256_setzero_pd(); }
  static type sub(type a, type b) noexcept { return _mm256_sub_pd(a, b); }
  static type mul_add(type a, type b, type c) noexcept { return _mm256_fmadd_pd(a, b, c); }
  static type sqrt(type a) noexcept { return _mm256_sqrt_pd(a); }
  using mask = __m256d;
  static mask less(type a, type b) noexcept { return _mm256_cmp_pd(a, b, _CMP_LT_OQ); }
  static mask equal(type a, type b) noexcept { return _mm256_cmp_pd(a, b, _CMP_EQ_OQ); }
  static bool any(mask m) noexcept { return _mm256_movemask_pd(m) != 0; }
  static type select(mask m, type a, type b) noexcept { return _mm256_blendv_pd(b, a, m); }
  static mask both(mask a, mask b) noexcept { return _mm256_and_pd(a, b); }
  static mask lanes_below(std::size_t k) noexcept {
    return _mm256_cmp_pd(_mm256_setr_pd(0, 1, 2, 3), _mm256_set1_pd(static_cast<double>(k)), _CMP_LT_OQ);
  }
  static type load_bits(const std::uint64_t* p) noexcept {
    return _mm256_castsi256_pd(_mm256_loadu_si256(reinterpret_cast<const __m256i*>(p)));
  }
  static void store_bits(std::uint64_t* p, type a) noexcept {
    _mm256_storeu_si256(reinterpret_cast<__m256i*>(p), _mm256_castpd_si256(a));
  }
};

}  // namespace cairn::detail::avx2::simd
#if !defined(CAIRN_DETAIL_AVX2_IN_BASELINE)
CAIRN_DETAIL_TARGET_POP
#endif
#endif

#if defined(CAIRN_DETAIL_KERNEL_SSE2)
// The compile-time baseline: no attribute (a build with -mfma fuses here too).
namespace cairn::detail::sse2::simd {

template <class T>
struct Vec;
#if defined(__FMA__)
inline constexpr bool fused = true;
#else
inline constexpr bool fused = false;
#endif
inline constexpr int register_count = 16;

template <>
struct Vec<float> {
  using type = __m128;
  static constexpr std::size_t width = 4;
  static type load(const float* p) noexcept { return _mm_loadu_ps(p); }
  static void store(float* p, type a) noexcept { _mm_storeu_ps(p, a); }
  static type set1(float x) noexcept { return _mm_set1_ps(x); }
  static type zero() noexcept { return _mm_setzero_ps(); }
  static type sub(type a, type b) noexcept { return _mm_sub_ps(a, b); }
#if defined(__FMA__)
  static type mul_add(type a, type b, type c) noexcept { return _mm_fmadd_ps(a, b, c); }
#else
  static type mul_add(type a, type b, type c) noexcept { return _mm_add_ps(_mm_mul_ps(a, b), c); }
#endif
  static type sqrt(type a) noexcept { return _mm_sqrt_ps(a); }
  using mask = __m128;
  static mask less(type a, type b) noexcept { return _mm_cmplt_ps(a, b); }
  static mask equal(type a, type b) noexcept { return _mm_cmpeq_ps(a, b); }
  static bool any(mask m) noexcept { return _mm_movemask_ps(m) != 0; }
  static type select(mask m, type a, type b) noexcept { return _mm_or_ps(_mm_and_ps(m, a), _mm_andnot_ps(m, b)); }
  static mask both(mask a, mask b) noexcept { return _mm_and_ps(a, b); }
  static mask lanes_below(std::size_t k) noexcept {
    return _mm_cmplt_ps(_mm_setr_ps(0, 1, 2, 3), _mm_set1_ps(static_cast<float>(k)));
  }
  static type load_bits(const std::uint32_t* p) noexcept {
    return _mm_castsi128_ps(_mm_loadu_si128(reinterpret_cast<const __m128i*>(p)));
  }
  static void store_bits(std::uint32_t* p, type a) noexcept {
    _mm_storeu_si128(reinterpret_cast<__m128i*>(p), _mm_castps_si128(a));
  }
};

template <>
struct Vec<double> {
  using type = __m128d;
  static constexpr std::size_t width = 2;
  static type load(const double* p) noexcept { return _mm_loadu_pd(p); }
  static void store(double* p, type a) noexcept { _mm_storeu_pd(p, a); }
  static type set1(double x) noexcept { return _mm_set1_pd(x); }
  static type zero() noexcept { return _mm_setzero_pd(); }
  static type sub(type a, type b) noexcept { return _mm_sub_pd(a, b); }
#if defined(__FMA__)
  static type mul_add(type a, type b, type c) noexcept { return _mm_fmadd_pd(a, b, c); }
#else
  static type mul_add(type a, type b, type c) noexcept { return _mm_add_pd(_mm_mul_pd(a, b), c); }
#endif
  static type sqrt(type a) noexcept { return _mm_sqrt_pd(a); }
  using mask = __m128d;
  static mask less(type a, type b) noexcept { return _mm_cmplt_pd(a, b); }
  static mask equal(type a, type b) noexcept { return _mm_cmpeq_pd(a, b); }
  static bool any(mask m) noexcept { return _mm_movemask_pd(m) != 0; }
  static type select(mask m, type a, type b) noexcept { return _mm_or_pd(_mm_and_pd(m, a), _mm_andnot_pd(m, b)); }
  static mask both(mask a, mask b) noexcept { return _mm_and_pd(a, b); }
  static mask lanes_below(std::size_t k) noexcept {
    return _mm_cmplt_pd(_mm_setr_pd(0, 1), _mm_set1_pd(static_cast<double>(k)));
  }
  static type load_bits(const std::uint64_t* p) noexcept {
    return _mm_castsi128_pd(_mm_loadu_si128(reinterpret_cast<const __m128i*>(p)));
  }
  static void store_bits(std::uint64_t* p, type a) noexcept {
    _mm_storeu_si128(reinterpret_cast<__m128i*>(p), _mm_castpd_si128(a));
  }
};

}  // namespace cairn::detail::sse2::simd
#endif

#if defined(CAIRN_DETAIL_KERNEL_NEON)
namespace cairn::detail::neon::simd {

template <class T>
struct Vec;
inline constexpr bool fused = true;
inline constexpr int register_count = 32;

template <>
struct Vec<float> {
  using type = float32x4_t;
  static constexpr std::size_t width = 4;
  static type load(const float* p) noexcept { return vld1q_f32(p); }
  static void store(float* p, type a) noexcept { vst1q_f32(p, a); }
  static type set1(float x) noexcept { return vdupq_n_f32(x); }
  static type zero() noexcept { return vdupq_n_f32(0.0f); }
  static type sub(type a, type b) noexcept { return vsubq_f32(a, b); }
  static type mul_add(type a, type b, type c) noexcept { return vfmaq_f32(c, a, b); }
  static type sqrt(type a) noexcept { return vsqrtq_f32(a); }
  using mask = uint32x4_t;
  static mask less(type a, type b) noexcept { return vcltq_f32(a, b); }
  static mask equal(type a, type b) noexcept { return vceqq_f32(a, b); }
  static bool any(mask m) noexcept { return vmaxvq_u32(m) != 0; }
  static type select(mask m, type a, type b) noexcept { return vbslq_f32(m, a, b); }
  static mask both(mask a, mask b) noexcept { return vandq_u32(a, b); }
  static mask lanes_below(std::size_t k) noexcept {
    const float iota[4] = {0, 1, 2, 3};
    return vcltq_f32(vld1q_f32(iota), vdupq_n_f32(static_cast<float>(k)));
  }
  static type load_bits(const std::uint32_t* p) noexcept { return vreinterpretq_f32_u32(vld1q_u32(p)); }
  static void store_bits(std::uint32_t* p, type a) noexcept { vst1q_u32(p, vreinterpretq_u32_f32(a)); }
};

template <>
struct Vec<double> {
  using type = float64x2_t;
  static constexpr std::size_t width = 2;
  static type load(const double* p) noexcept { return vld1q_f64(p); }
  static void store(double* p, type a) noexcept { vst1q_f64(p, a); }
  static type set1(double x) noexcept { return vdupq_n_f64(x); }
  static type zero() noexcept { return vdupq_n_f64(0.0); }
  static type sub(type a, type b) noexcept { return vsubq_f64(a, b); }
  static type mul_add(type a, type b, type c) noexcept { return vfmaq_f64(c, a, b); }
  static type sqrt(type a) noexcept { return vsqrtq_f64(a); }
  using mask = uint64x2_t;
  static mask less(type a, type b) noexcept { return vcltq_f64(a, b); }
  static mask equal(type a, type b) noexcept { return vceqq_f64(a, b); }
  static bool any(mask m) noexcept { return vmaxvq_u32(vreinterpretq_u32_u64(m)) != 0; }
  static type select(mask m, type a, type b) noexcept { return vbslq_f64(m, a, b); }
  static mask both(mask a, mask b) noexcept { return vandq_u64(a, b); }
  static mask lanes_below(std::size_t k) noexcept {
    const double iota[2] = {0, 1};
    return vcltq_f64(vld1q_f64(iota), vdupq_n_f64(static_cast<double>(k)));
  }
  static type load_bits(const std::uint64_t* p) noexcept { return vreinterpretq_f64_u64(vld1q_u64(p)); }
  static void store_bits(std::uint64_t* p, type a) noexcept { vst1q_u64(p, vreinterpretq_u64_f64(a)); }
};

}  // namespace cairn::detail::neon::simd
#endif

namespace cairn::detail::scalar::simd {

template <class T>
struct Vec;
// Fused where the build's baseline has FMA (explicitly, so that the compiler's contraction cannot decide).
#if defined(__FMA__) || defined(__aarch64__)
inline constexpr bool fused = true;
#else
inline constexpr bool fused = false;
#endif
inline constexpr int register_count = 16;

/// Scalar fallback: one lane; the compiler may still vectorise the loops around it. No mask operations: the
/// parent pass uses its scalar loop when width == 1.
template <class T>
struct Vec {
  using type = T;
  static constexpr std::size_t width = 1;
  static type load(const T* p) noexcept { return *p; }
  static void store(T* p, type a) noexcept { *p = a; }
  static type set1(T x) noexcept { return x; }
  static type zero() noexcept { return T(0); }
  static type sub(type a, type b) noexcept { return a - b; }
  static type mul_add(type a, type b, type c) noexcept {
    if constexpr (fused) {
      return std::fma(a, b, c);
    } else {
      return a * b + c;
    }
  }
  static type sqrt(type a) noexcept { return std::sqrt(a); }
};

}  // namespace cairn::detail::scalar::simd

namespace cairn::detail {

/// Whether the copy for `isa` fuses its multiply-adds (one rounding): results are bit-identical between copies
/// that agree here, and may differ in the last bits between copies that do not.
constexpr bool kernel_isa_fused(kernel_isa isa) noexcept {
  switch (isa) {
#if defined(CAIRN_DETAIL_KERNEL_AVX512)
    case kernel_isa::avx512:
      return avx512::simd::fused;
#endif
#if defined(CAIRN_DETAIL_KERNEL_AVX2)
    case kernel_isa::avx2:
      return avx2::simd::fused;
#endif
#if defined(CAIRN_DETAIL_KERNEL_SSE2)
    case kernel_isa::sse2:
      return sse2::simd::fused;
#endif
#if defined(CAIRN_DETAIL_KERNEL_NEON)
    case kernel_isa::neon:
      return neon::simd::fused;
#endif
    default:
      return scalar::simd::fused;
  }
}

}  // namespace cairn::detail
