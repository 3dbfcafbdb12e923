#include "core/memory.h"

#include <cstddef>  // defines __GLIBC__ on glibc

#if defined(__GLIBC__)
#include <malloc.h>
#endif

namespace swoop {

void keep_freed_memory_for_reuse() {
#if defined(__GLIBC__)
  // Blocks up to 8 MiB (a 1920x1200 float image and below: every per-frame buffer) come from the heap
  // instead of their own mappings, which are unmapped at each free (glibc raises this threshold by itself,
  // but only after such frees, and setting it stops that); larger ones, which only a peer's oversized message
  // asks for, are mapped and returned at free. At most 64 MiB of free heap is kept rather than trimmed: a few
  // frames' worth, not what an attack once made the process hold.
  mallopt(M_MMAP_THRESHOLD, 8 << 20);
  mallopt(M_TRIM_THRESHOLD, 64 << 20);
#endif
}

}  // namespace swoop
