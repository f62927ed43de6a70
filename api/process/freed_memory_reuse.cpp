#include "api/process/freed_memory_reuse.hpp"

#include <malloc.h>

namespace aeroresp::api {

void keep_freed_memory_for_reuse() {
  mallopt(M_MMAP_THRESHOLD, 64 * 1024 * 1024);
  mallopt(M_TRIM_THRESHOLD, 256 * 1024 * 1024);
}

}  // namespace aeroresp::api
