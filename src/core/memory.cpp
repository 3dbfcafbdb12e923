#include "core/memory.h"

#include <cstddef>  // defines __GLIBC__ on glibc

#if defined(__GLIBC__)
#include <malloc.h>
#endif

namespace swoop {

void keep_freed_memory_for_reuse() {
#if defined(__GLIBC__)
  // Blocks up to 32 MiB (glibc's largest setting) come from the heap instead of their own mappings, which
  // are unmapped at each free (glibc raises this threshold by itself, but only after such frees, and setting
  // it stops that); and up to 512 MiB of free heap is kept rather than trimmed.
  mallopt(M_MMAP_THRESHOLD, 32 << 20);
  mallopt(M_TRIM_THRESHOLD, 512 << 20);
#endif
}

}  // namespace swoop
