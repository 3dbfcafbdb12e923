#pragma once
// Per-frame work allocates and frees the same few megabytes every frame. By
// default glibc hands such memory back to the kernel at each free (trimming the
// heap, unmapping large blocks) and faults it in again on the next frame: in
// `swoop vision` that turned the geometric segmenter's 1.7 ms per frame into
// 8.7 ms. Processes that run frames call this once, first: freed memory then
// stays with the process for reuse (up to the thresholds in memory.cpp).

namespace swoop {

void keep_freed_memory_for_reuse();

}  // namespace swoop
