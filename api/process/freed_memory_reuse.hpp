#pragma once
// Results of 20 s responses are megabytes; glibc hands blocks that large straight back to the
// kernel (mmap threshold 128 KiB), so every job pays a page fault per 4 KiB on fresh pages
// (about 14 us each on these machines: 5 ms on a 3 ms computation). Raising the mmap and trim
// thresholds keeps freed memory in the process for the next job. Called once by each binary.

namespace aeroresp::api {

void keep_freed_memory_for_reuse();

}  // namespace aeroresp::api
