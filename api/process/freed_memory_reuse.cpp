#include "api/process/freed_memory_reuse.hpp"

#include <malloc.h>
#include <sys/mman.h>
#include <unistd.h>

#include <cstdint>
#include <cstdlib>

namespace aeroresp::api {
namespace {
// back_the_heap_with_huge_pages()'s block, kept. Volatile: a block that is never read would
// otherwise be freed of its malloc by the optimizer, and the heap would start below the boundary.
void* volatile below_the_boundary = nullptr;
}  // namespace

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
  // (transparent huge pages in "madvise" mode), one fault for what would be 512. The probe is
  // as large as the pad so that the one word malloc writes past it, before the mark, lies in
  // the heap's far end (a 2 MiB block touched before the mark stays in 4 KiB pages).
  void* probe = std::malloc(kHeap - kHugePage);
  if (probe == nullptr) return;
  const auto start = reinterpret_cast<std::uintptr_t>(probe);
  const auto low = (start + kHugePage - 1) & ~(kHugePage - 1);
  const auto high = reinterpret_cast<std::uintptr_t>(sbrk(0)) & ~(kHugePage - 1);
  if (high > low) madvise(reinterpret_cast<void*>(low), high - low, MADV_HUGEPAGE);
  std::free(probe);
  // The heap below the first 2 MiB boundary cannot be a huge page: it is taken by a block kept
  // for the process's life (never touched beyond its header), so that the allocations to come
  // start on the boundary instead of faulting their way up to it.
  if (low - start > 64) below_the_boundary = std::malloc(low - start - 32);
}

}  // namespace aeroresp::api
