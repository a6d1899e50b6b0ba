// Hamming distances of one bit-packed query against many bit-packed rows (XOR + popcount), the scan at the heart
// of Kanerva's (1988) sparse distributed memory. One portable popcount loop per instruction-set copy
// (foreach_kernel_isa.hpp), plus an AVX2 nibble-lookup kernel (Muła, Kurz & Lemire 2018, "Faster population counts
// using AVX2 instructions") and an AVX-512 VPOPCNTDQ kernel, chosen at run time. With CAIRN_KERNEL_NS defined (by
// foreach_kernel_isa.hpp) this file is the body of one copy.
#if !defined(CAIRN_KERNEL_NS)
#if !defined(CAIRN_CORE_DETAIL_HAMMING_HPP)
#define CAIRN_CORE_DETAIL_HAMMING_HPP

#include <array>
#include <bit>
#include <cstddef>
#include <cstdint>
#include <string_view>

#include "cairn/core/detail/kernel_isa.hpp"
#include "cairn/core/error.hpp"

#if defined(CAIRN_DETAIL_KERNEL_AVX2) || defined(CAIRN_DETAIL_KERNEL_AVX512)
#include <immintrin.h>
#endif

#define CAIRN_KERNEL_BODY "cairn/core/detail/hamming.hpp"
#include "cairn/core/detail/foreach_kernel_isa.hpp"

namespace cairn::detail {

/// The Hamming kernels: `portable` (std::popcount in the scalar copy, no instruction-set assumption), `popcnt`
/// (the same loop compiled for AVX2's target: one POPCNT per word), `avx2_lookup` (nibble lookup with VPSHUFB and
/// VPSADBW, 256 bits at a time), `avx512_vpopcntdq` (VPOPCNTDQ, 512 bits at a time, masked tail).
enum class hamming_kernel : int { portable, popcnt, avx2_lookup, avx512_vpopcntdq };

inline constexpr std::array<hamming_kernel, 4> all_hamming_kernels{
    hamming_kernel::avx512_vpopcntdq, hamming_kernel::avx2_lookup, hamming_kernel::popcnt, hamming_kernel::portable};

constexpr std::string_view hamming_kernel_name(hamming_kernel k) noexcept {
  switch (k) {
    case hamming_kernel::portable:
      return "portable";
    case hamming_kernel::popcnt:
      return "popcnt";
    case hamming_kernel::avx2_lookup:
      return "avx2_lookup";
    case hamming_kernel::avx512_vpopcntdq:
      return "avx512_vpopcntdq";
  }
  return "unknown";
}

/// Whether this build has kernel `k` and this CPU runs it.
inline bool hamming_kernel_supported(hamming_kernel k) noexcept {
  switch (k) {
    case hamming_kernel::portable:
      return true;
    case hamming_kernel::popcnt:
    case hamming_kernel::avx2_lookup:
      return kernel_isa_supported(kernel_isa::avx2);
    case hamming_kernel::avx512_vpopcntdq:
#if defined(CAIRN_DETAIL_KERNEL_AVX512)
      return kernel_isa_supported(kernel_isa::avx512) && __builtin_cpu_supports("avx512vpopcntdq");
#else
      return false;
#endif
  }
  return false;
}

/// The kernel for instruction set `isa` (normally active_kernel_isa()): VPOPCNTDQ on AVX-512 CPUs that have it,
/// else the AVX2 nibble lookup on AVX2 and AVX-512 (measured about 1.5× faster than one POPCNT per word in
/// bench/sdm_bench.cpp), else the portable loop.
inline hamming_kernel hamming_kernel_for(kernel_isa isa) noexcept {
  if (isa == kernel_isa::avx512 && hamming_kernel_supported(hamming_kernel::avx512_vpopcntdq)) {
    return hamming_kernel::avx512_vpopcntdq;
  }
  if ((isa == kernel_isa::avx512 || isa == kernel_isa::avx2) && hamming_kernel_supported(hamming_kernel::avx2_lookup)) {
    return hamming_kernel::avx2_lookup;
  }
  return hamming_kernel::portable;
}

#if defined(CAIRN_DETAIL_KERNEL_AVX2)
CAIRN_DETAIL_TARGET_PUSH(CAIRN_DETAIL_TARGET_AVX2)
inline void hamming_rows_avx2_lookup(const std::uint64_t* rows, std::size_t words, const std::uint64_t* query,
                                     std::size_t count, std::uint32_t* out) noexcept {
  const __m256i table =
      _mm256_setr_epi8(0, 1, 1, 2, 1, 2, 2, 3, 1, 2, 2, 3, 2, 3, 3, 4, 0, 1, 1, 2, 1, 2, 2, 3, 1, 2, 2, 3, 2, 3, 3, 4);
  const __m256i low = _mm256_set1_epi8(0x0f);
  const std::size_t full = words / 4 * 4;
  for (std::size_t i = 0; i < count; ++i) {
    const std::uint64_t* row = rows + i * words;
    __m256i acc = _mm256_setzero_si256();
    for (std::size_t w = 0; w < full; w += 4) {
      const __m256i x = _mm256_xor_si256(_mm256_loadu_si256(reinterpret_cast<const __m256i*>(row + w)),
                                         _mm256_loadu_si256(reinterpret_cast<const __m256i*>(query + w)));
      const __m256i counts =
          _mm256_add_epi8(_mm256_shuffle_epi8(table, _mm256_and_si256(x, low)),
                          _mm256_shuffle_epi8(table, _mm256_and_si256(_mm256_srli_epi16(x, 4), low)));
      acc = _mm256_add_epi64(acc, _mm256_sad_epu8(counts, _mm256_setzero_si256()));
    }
    std::uint64_t d = static_cast<std::uint64_t>(_mm256_extract_epi64(acc, 0)) +
                      static_cast<std::uint64_t>(_mm256_extract_epi64(acc, 1)) +
                      static_cast<std::uint64_t>(_mm256_extract_epi64(acc, 2)) +
                      static_cast<std::uint64_t>(_mm256_extract_epi64(acc, 3));
    for (std::size_t w = full; w < words; ++w) d += static_cast<std::uint64_t>(_mm_popcnt_u64(row[w] ^ query[w]));
    out[i] = static_cast<std::uint32_t>(d);
  }
}
CAIRN_DETAIL_TARGET_POP
#endif

#if defined(CAIRN_DETAIL_KERNEL_AVX512)
#define CAIRN_DETAIL_TARGET_AVX512_VPOPCNTDQ CAIRN_DETAIL_TARGET_AVX512 ",avx512vpopcntdq"
// The 8-row group must be inlined into its loop (a call passes the eight accumulators through memory: measured
// 1.4x slower); GCC 12 does not inline it on its own.
#define CAIRN_DETAIL_HAMMING_INLINE inline __attribute__((always_inline))
CAIRN_DETAIL_TARGET_PUSH(CAIRN_DETAIL_TARGET_AVX512_VPOPCNTDQ)
// Lane j of the result = the sum of the 8 lanes of v[j]: a transpose-and-add tree (3 levels, 7 adds and 14
// shuffles for 8 rows) instead of 8 horizontal sums (about 8 shuffles and adds each): the scan's arithmetic
// then stays below the memory stream.
CAIRN_DETAIL_HAMMING_INLINE __m512i hamming_transpose_sum8(const __m512i* v) noexcept {
  const __m512i t0 =
      _mm512_add_epi64(_mm512_maskz_unpacklo_epi64(0xff, v[0], v[1]), _mm512_maskz_unpackhi_epi64(0xff, v[0], v[1]));
  const __m512i t1 =
      _mm512_add_epi64(_mm512_maskz_unpacklo_epi64(0xff, v[2], v[3]), _mm512_maskz_unpackhi_epi64(0xff, v[2], v[3]));
  const __m512i t2 =
      _mm512_add_epi64(_mm512_maskz_unpacklo_epi64(0xff, v[4], v[5]), _mm512_maskz_unpackhi_epi64(0xff, v[4], v[5]));
  const __m512i t3 =
      _mm512_add_epi64(_mm512_maskz_unpacklo_epi64(0xff, v[6], v[7]), _mm512_maskz_unpackhi_epi64(0xff, v[6], v[7]));
  // t0: per 128-bit lane k, (row 0, row 1) partial sums of words 2k, 2k+1 (t1: rows 2, 3; …)
  const __m512i a = _mm512_setr_epi64(0, 1, 8, 9, 4, 5, 12, 13);
  const __m512i b = _mm512_setr_epi64(2, 3, 10, 11, 6, 7, 14, 15);
  const __m512i s0 = _mm512_add_epi64(_mm512_permutex2var_epi64(t0, a, t1), _mm512_permutex2var_epi64(t0, b, t1));
  const __m512i s1 = _mm512_add_epi64(_mm512_permutex2var_epi64(t2, a, t3), _mm512_permutex2var_epi64(t2, b, t3));
  // s0: lanes 0-3 rows 0-3 (words 0-3 of each 8), lanes 4-7 rows 0-3 (words 4-7); s1 the same for rows 4-7
  const __m512i c = _mm512_setr_epi64(0, 1, 2, 3, 8, 9, 10, 11);
  const __m512i d = _mm512_setr_epi64(4, 5, 6, 7, 12, 13, 14, 15);
  return _mm512_add_epi64(_mm512_permutex2var_epi64(s0, c, s1), _mm512_permutex2var_epi64(s0, d, s1));
}

// Software prefetch distance of the scan: 16 KiB ahead of the rows being counted (measured on Zen 5: 8 KiB is too
// close, 64 KiB no better; the hardware prefetcher alone leaves the scan at ~0.8 of the read bandwidth).
inline constexpr std::size_t hamming_prefetch_bytes = 16384;

// The distances of the 8 rows at `p`, lane j = row j (rows_here < 8: only the first rows_here rows are read, the
// other lanes are 0). Words = the row width when known at compile time (16: N = 1000 or 1024, fully unrolled),
// else 0 and `words` gives it. Prefetches the group 16 KiB ahead (prefetches never fault: reading past the rows is
// harmless).
template <std::size_t Words, bool Prefetch = true>
CAIRN_DETAIL_HAMMING_INLINE __m512i hamming_group8(const std::uint64_t* p, std::size_t words,
                                                   const std::uint64_t* query) noexcept {
  if constexpr (Words != 0) words = Words;
  if constexpr (Prefetch) {
    const std::uintptr_t ahead = reinterpret_cast<std::uintptr_t>(p) + hamming_prefetch_bytes;  // integers: the
    for (std::size_t k = 0; k < words; ++k) {  // address may lie past the array (no pointer is formed to it)
      _mm_prefetch(reinterpret_cast<const char*>(ahead + 64 * k), _MM_HINT_T0);
    }
  }
  __m512i v[8];
  for (std::size_t j = 0; j < 8; ++j) v[j] = _mm512_setzero_si512();
  const std::size_t full = words / 8 * 8;
  for (std::size_t w = 0; w < full; w += 8) {
    const __m512i q = _mm512_loadu_si512(query + w);
    for (std::size_t j = 0; j < 8; ++j) {
      v[j] = _mm512_add_epi64(v[j], _mm512_popcnt_epi64(_mm512_xor_si512(_mm512_loadu_si512(p + j * words + w), q)));
    }
  }
  if (words != full) {
    const auto tail = static_cast<__mmask8>((1U << (words - full)) - 1U);
    const __m512i q = _mm512_maskz_loadu_epi64(tail, query + full);
    for (std::size_t j = 0; j < 8; ++j) {
      v[j] = _mm512_add_epi64(
          v[j], _mm512_popcnt_epi64(_mm512_xor_si512(_mm512_maskz_loadu_epi64(tail, p + j * words + full), q)));
    }
  }
  return hamming_transpose_sum8(v);
}

// The last rows_here < 8 rows (once per call: not unrolled).
inline __m512i hamming_group_partial(const std::uint64_t* p, std::size_t words, const std::uint64_t* query,
                                     std::size_t rows_here) noexcept {
  __m512i v[8];
  const std::size_t full = words / 8 * 8;
  const auto tail = static_cast<__mmask8>((1U << (words - full)) - 1U);
  for (std::size_t j = 0; j < 8; ++j) {
    v[j] = _mm512_setzero_si512();
    if (j >= rows_here) continue;
    for (std::size_t w = 0; w < full; w += 8) {
      v[j] = _mm512_add_epi64(v[j], _mm512_popcnt_epi64(_mm512_xor_si512(_mm512_loadu_si512(p + j * words + w),
                                                                         _mm512_loadu_si512(query + w))));
    }
    if (tail != 0) {
      v[j] = _mm512_add_epi64(v[j],
                              _mm512_popcnt_epi64(_mm512_xor_si512(_mm512_maskz_loadu_epi64(tail, p + j * words + full),
                                                                   _mm512_maskz_loadu_epi64(tail, query + full))));
    }
  }
  return hamming_transpose_sum8(v);
}

template <std::size_t Words>
inline void hamming_rows_avx512_fixed(const std::uint64_t* rows, std::size_t words, const std::uint64_t* query,
                                      std::size_t count, std::uint32_t* out) noexcept {
  std::size_t i = 0;
  for (; i + 8 <= count; i += 8) {
    _mm256_storeu_si256(reinterpret_cast<__m256i*>(out + i),
                        _mm512_maskz_cvtepi64_epi32(0xff, hamming_group8<Words>(rows + i * words, words, query)));
  }
  if (i < count) {
    const __m256i d =
        _mm512_maskz_cvtepi64_epi32(0xff, hamming_group_partial(rows + i * words, words, query, count - i));
    _mm256_mask_storeu_epi32(out + i, static_cast<__mmask8>((1U << (count - i)) - 1U), d);
  }
}

inline void hamming_rows_avx512_vpopcntdq(const std::uint64_t* rows, std::size_t words, const std::uint64_t* query,
                                          std::size_t count, std::uint32_t* out) noexcept {
  if (words == 16) {
    hamming_rows_avx512_fixed<16>(rows, words, query, count, out);
  } else {
    hamming_rows_avx512_fixed<0>(rows, words, query, count, out);
  }
}

// Appends the rows of the group at row `first` whose lanes of `d` are within the radius (`hits_mask`, rare).
inline std::size_t hamming_append_hits(__m512i d, unsigned hits_mask, std::size_t first, std::uint32_t* hit_rows,
                                       std::uint32_t* hit_distances, std::size_t hits) noexcept {
  alignas(32) std::uint32_t dist[8];
  _mm256_store_si256(reinterpret_cast<__m256i*>(dist), _mm512_maskz_cvtepi64_epi32(0xff, d));
  for (; hits_mask != 0; hits_mask &= hits_mask - 1) {
    const auto j = static_cast<unsigned>(std::countr_zero(hits_mask));
    hit_rows[hits] = static_cast<std::uint32_t>(first + j);
    hit_distances[hits] = dist[j];
    ++hits;
  }
  return hits;
}

template <std::size_t Words>
inline std::size_t hamming_within_avx512_fixed(const std::uint64_t* rows, std::size_t words, const std::uint64_t* query,
                                               std::size_t count, std::uint32_t radius, std::uint32_t* hit_rows,
                                               std::uint32_t* hit_distances) noexcept {
  const __m512i r = _mm512_set1_epi64(static_cast<long long>(radius));
  std::size_t hits = 0;
  std::size_t i = 0;
  for (; i + 8 <= count; i += 8) {
    const __m512i d = hamming_group8<Words>(rows + i * words, words, query);
    const auto m = static_cast<unsigned>(_mm512_cmple_epu64_mask(d, r));
    if (m != 0) hits = hamming_append_hits(d, m, i, hit_rows, hit_distances, hits);  // rare: p ≈ 0.001 (Kanerva)
  }
  if (i < count) {
    const __m512i d = hamming_group_partial(rows + i * words, words, query, count - i);
    const auto m = static_cast<unsigned>(_mm512_cmple_epu64_mask(d, r)) & ((1U << (count - i)) - 1U);
    if (m != 0) hits = hamming_append_hits(d, m, i, hit_rows, hit_distances, hits);
  }
  return hits;
}

inline std::size_t hamming_within_avx512_vpopcntdq(const std::uint64_t* rows, std::size_t words,
                                                   const std::uint64_t* query, std::size_t count, std::uint32_t radius,
                                                   std::uint32_t* hit_rows, std::uint32_t* hit_distances) noexcept {
  if (words == 16) return hamming_within_avx512_fixed<16>(rows, words, query, count, radius, hit_rows, hit_distances);
  return hamming_within_avx512_fixed<0>(rows, words, query, count, radius, hit_rows, hit_distances);
}
// Several queries per pass: each group of 8 rows is read from memory once (prefetched with the first query) and
// tested against every query while it is in L1.
template <std::size_t Words>
inline void hamming_within_many_avx512_fixed(const std::uint64_t* rows, std::size_t words,
                                             const std::uint64_t* const* queries, std::size_t cues, std::size_t count,
                                             std::uint32_t radius, std::uint32_t* hit_rows,
                                             std::uint32_t* hit_distances, std::size_t* hits) noexcept {
  const __m512i r = _mm512_set1_epi64(static_cast<long long>(radius));
  for (std::size_t c = 0; c < cues; ++c) hits[c] = 0;
  std::size_t i = 0;
  for (; i + 8 <= count; i += 8) {
    const std::uint64_t* p = rows + i * words;
    for (std::size_t c = 0; c < cues; ++c) {
      const __m512i d = c == 0 ? hamming_group8<Words, true>(p, words, queries[c])
                               : hamming_group8<Words, false>(p, words, queries[c]);
      const auto m = static_cast<unsigned>(_mm512_cmple_epu64_mask(d, r));
      if (m != 0) hits[c] = hamming_append_hits(d, m, i, hit_rows + c * count, hit_distances + c * count, hits[c]);
    }
  }
  if (i < count) {
    for (std::size_t c = 0; c < cues; ++c) {
      const __m512i d = hamming_group_partial(rows + i * words, words, queries[c], count - i);
      const auto m = static_cast<unsigned>(_mm512_cmple_epu64_mask(d, r)) & ((1U << (count - i)) - 1U);
      if (m != 0) hits[c] = hamming_append_hits(d, m, i, hit_rows + c * count, hit_distances + c * count, hits[c]);
    }
  }
}

CAIRN_DETAIL_TARGET_POP
#undef CAIRN_DETAIL_TARGET_AVX512_VPOPCNTDQ
#undef CAIRN_DETAIL_HAMMING_INLINE
#endif

/// out[i] = popcount(rows[i·words … i·words + words) XOR query) for i < count, with kernel `k` (which must be
/// supported: callers check hamming_kernel_supported). rows and query hold `words` 64-bit words per vector.
/// Cost: count·words word operations; the kernels read rows once, front to back (memory-bandwidth bound for
/// rows larger than the caches). Thread safety: pure function of its arguments.
inline void hamming_rows(hamming_kernel k, const std::uint64_t* rows, std::size_t words, const std::uint64_t* query,
                         std::size_t count, std::uint32_t* out) noexcept {
  switch (k) {
#if defined(CAIRN_DETAIL_KERNEL_AVX512)
    case hamming_kernel::avx512_vpopcntdq:
      hamming_rows_avx512_vpopcntdq(rows, words, query, count, out);
      return;
#endif
#if defined(CAIRN_DETAIL_KERNEL_AVX2)
    case hamming_kernel::avx2_lookup:
      hamming_rows_avx2_lookup(rows, words, query, count, out);
      return;
    case hamming_kernel::popcnt:
      avx2::hamming_rows_popcount(rows, words, query, count, out);
      return;
#endif
    default:
      scalar::hamming_rows_popcount(rows, words, query, count, out);
      return;
  }
}

/// The rows within Hamming distance `radius` of `query`: for each row i < count (ascending) with
/// popcount(row_i XOR query) <= radius, writes i to hit_rows and the distance to hit_distances; returns how many.
/// Both outputs must have room for `count` values (hit_distances is also the scratch buffer of the kernels that
/// count all distances first). Same kernels, cost and preconditions as hamming_rows; the VPOPCNTDQ kernel tests
/// 8 rows per compare and writes only the hits. Thread safety: pure function of its arguments.
inline std::size_t hamming_rows_within(hamming_kernel k, const std::uint64_t* rows, std::size_t words,
                                       const std::uint64_t* query, std::size_t count, std::uint32_t radius,
                                       std::uint32_t* hit_rows, std::uint32_t* hit_distances) noexcept {
#if defined(CAIRN_DETAIL_KERNEL_AVX512)
  if (k == hamming_kernel::avx512_vpopcntdq) {
    return hamming_within_avx512_vpopcntdq(rows, words, query, count, radius, hit_rows, hit_distances);
  }
#endif
  hamming_rows(k, rows, words, query, count, hit_distances);
  std::size_t hits = 0;
  for (std::size_t i = 0; i < count; ++i) {  // compacts in place: hits <= i
    const std::uint32_t d = hit_distances[i];
    if (d <= radius) {
      hit_rows[hits] = static_cast<std::uint32_t>(i);
      hit_distances[hits] = d;
      ++hits;
    }
  }
  return hits;
}

/// The most queries hamming_rows_within_many takes per call.
inline constexpr std::size_t hamming_max_queries = 8;

/// hamming_rows_within for `cues` <= hamming_max_queries queries at once (queries[c] for c < cues): cue c's hits
/// go to hit_rows[c·count …] and hit_distances[c·count …] (each cues·count long), their number to hits[c]. The
/// VPOPCNTDQ kernel reads each group of rows from memory once for all the queries; the others run
/// hamming_rows_within once per query (the caller keeps `rows` small enough to stay in cache). Thread safety:
/// pure function of its arguments.
inline void hamming_rows_within_many(hamming_kernel k, const std::uint64_t* rows, std::size_t words,
                                     const std::uint64_t* const* queries, std::size_t cues, std::size_t count,
                                     std::uint32_t radius, std::uint32_t* hit_rows, std::uint32_t* hit_distances,
                                     std::size_t* hits) noexcept {
#if defined(CAIRN_DETAIL_KERNEL_AVX512)
  if (k == hamming_kernel::avx512_vpopcntdq) {
    if (words == 16) {
      hamming_within_many_avx512_fixed<16>(rows, words, queries, cues, count, radius, hit_rows, hit_distances, hits);
    } else {
      hamming_within_many_avx512_fixed<0>(rows, words, queries, cues, count, radius, hit_rows, hit_distances, hits);
    }
    return;
  }
#endif
  for (std::size_t c = 0; c < cues; ++c) {
    hits[c] =
        hamming_rows_within(k, rows, words, queries[c], count, radius, hit_rows + c * count, hit_distances + c * count);
  }
}

}  // namespace cairn::detail

#endif
#else

namespace cairn::detail::CAIRN_KERNEL_NS {

/// The word-at-a-time loop; the instruction set's copy decides whether std::popcount is one instruction.
inline void hamming_rows_popcount(const std::uint64_t* rows, std::size_t words, const std::uint64_t* query,
                                  std::size_t count, std::uint32_t* out) noexcept {
  for (std::size_t i = 0; i < count; ++i) {
    const std::uint64_t* row = rows + i * words;
    unsigned d = 0;
    for (std::size_t w = 0; w < words; ++w) d += static_cast<unsigned>(std::popcount(row[w] ^ query[w]));
    out[i] = d;
  }
}

}  // namespace cairn::detail::CAIRN_KERNEL_NS

#endif
