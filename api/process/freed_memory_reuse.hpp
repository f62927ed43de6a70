#pragma once
// Results of 20 s responses are megabytes; glibc hands blocks that large straight back to the
// kernel (mmap threshold 128 KiB), so every job pays a page fault per 4 KiB on fresh pages
// (about 14 us each on these machines: 5 ms on a 3 ms computation). Raising the mmap and trim
// thresholds keeps freed memory in the process for the next job. Called once by each binary.

namespace aeroresp::api {

void keep_freed_memory_for_reuse();

// A one-shot process (the CLI) touches its heap once: at about 14 us per 4 KiB page fault on
// these machines, the faults cost more than the computation (the reference band's run: 2,750
// faults, 41 ms of CPU). Grows the heap by 64 MiB up front and asks for it to be backed by
// transparent huge pages; where the kernel has none, only the address space grows. Call after
// keep_freed_memory_for_reuse().
void back_the_heap_with_huge_pages();

}  // namespace aeroresp::api
