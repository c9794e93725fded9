#pragma once
// Asks the OS to back a large, freshly allocated and not yet written buffer with 2 MB pages.
//
// A dense 2000 x 2000 affinity is 32 MB: 8192 first-touch page faults with 4 KB pages, which
// measured ~70 ms per matrix in a VM (more than computing its entries). With transparent huge
// pages in "madvise" mode (the common default) the same matrix takes 16 faults. Only a hint:
// values, results and the memory used are unchanged (the buffers are multiples of 2 MB but for
// their ends, which stay 4 KB pages); a no-op off Linux or when THP is disabled.

#include <cstddef>
#include <cstdint>

#if defined(__linux__)
#include <sys/mman.h>
#endif

namespace cosk::detail {

inline void advise_huge_pages([[maybe_unused]] void* data, [[maybe_unused]] std::size_t bytes) {
#if defined(__linux__) && defined(MADV_HUGEPAGE)
  constexpr std::uintptr_t huge = std::uintptr_t{2} << 20;
  if (bytes < 2 * huge) return;
  const auto first = reinterpret_cast<std::uintptr_t>(data);
  const std::uintptr_t begin = (first + huge - 1) & ~(huge - 1);  // whole 2 MB pages inside
  const std::uintptr_t end = (first + bytes) & ~(huge - 1);
  if (end > begin) madvise(reinterpret_cast<void*>(begin), end - begin, MADV_HUGEPAGE);  // hint
#endif
}

}  // namespace cosk::detail
