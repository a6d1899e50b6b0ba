// Internal: the transparent-huge-page hint for large fresh buffers (Linux madvise(MADV_HUGEPAGE); a no-op
// elsewhere). On some virtual machines the first-touch page faults of filling a big buffer cost more than the
// work written into it; 2 MiB pages cut their number 512-fold. Used by the ROC sort buffers and the CSV reader.
#pragma once

#include <cstddef>
#include <cstdint>

#if defined(__linux__)
#include <sys/mman.h>
#endif

namespace cairn::detail {

/// Size of a transparent huge page on x86-64 and AArch64 Linux with 4 KiB base pages.
inline constexpr std::size_t huge_page_bytes = std::size_t{2} << 20;
/// Buffers smaller than this are not advised (at most one whole huge page would fit inside them).
inline constexpr std::size_t huge_page_min_bytes = std::size_t{4} << 20;

/// Advises the kernel to back [data, data + bytes) with transparent huge pages (the "madvise" mode of
/// /sys/kernel/mm/transparent_hugepage/enabled), best before the memory is first written: only the whole
/// 2 MiB-aligned pages inside the range, and only for ranges of at least huge_page_min_bytes. A hint: it
/// changes no value and ignores failure; it only changes how many page faults filling the buffer costs.
/// No-op where madvise or MADV_HUGEPAGE does not exist. Thread-safe. O(1).
inline void advise_huge_pages([[maybe_unused]] const void* data, [[maybe_unused]] std::size_t bytes) noexcept {
#if defined(__linux__) && defined(MADV_HUGEPAGE)
  if (bytes < huge_page_min_bytes) return;
  constexpr std::uintptr_t page = huge_page_bytes;
  const auto begin = reinterpret_cast<std::uintptr_t>(data);
  const std::uintptr_t first = (begin + page - 1) & ~(page - 1);
  const std::uintptr_t last = (begin + bytes) & ~(page - 1);
  if (last > first) (void)::madvise(reinterpret_cast<void*>(first), last - first, MADV_HUGEPAGE);
#endif
}

}  // namespace cairn::detail
