#include "api/process/freed_memory_reuse.hpp"

#include <malloc.h>
#include <sys/mman.h>
#include <unistd.h>

#include <cstdint>
#include <cstdlib>

namespace aeroresp::api {

void keep_freed_memory_for_reuse() {
  mallopt(M_MMAP_THRESHOLD, 64 * 1024 * 1024);
  mallopt(M_TRIM_THRESHOLD, 256 * 1024 * 1024);
}

void back_the_heap_with_huge_pages() {
  constexpr std::uintptr_t kHugePage = 2 * 1024 * 1024;
  constexpr std::size_t kHeap = 64 * 1024 * 1024;
  mallopt(M_TOP_PAD, static_cast<int>(kHeap));
  // An allocation larger than the heap's free top grows it, by the pad beyond; the grown range
  // is then marked, and the kernel backs its first touches with 2 MiB pages where it has them
  // (transparent huge pages in "madvise" mode), one fault for what would be 512. Freed, the
  // block stays in the heap (the trim threshold is above it) for the allocations to come.
  const auto before = reinterpret_cast<std::uintptr_t>(sbrk(0));
  void* probe = std::malloc(kHugePage);
  if (probe == nullptr) return;
  const auto low = (before + kHugePage - 1) & ~(kHugePage - 1);
  const auto high = reinterpret_cast<std::uintptr_t>(sbrk(0)) & ~(kHugePage - 1);
  if (high > low) madvise(reinterpret_cast<void*>(low), high - low, MADV_HUGEPAGE);
  std::free(probe);
}

}  // namespace aeroresp::api
