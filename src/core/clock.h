#pragma once
// Timestamps that travel between processes: the system clock, in nanoseconds since the epoch (the monotonic
// clock of Stopwatch means nothing to another process).

#include <chrono>
#include <cstdint>

namespace swoop {

inline std::int64_t now_ns() {
  return std::chrono::duration_cast<std::chrono::nanoseconds>(std::chrono::system_clock::now().time_since_epoch())
      .count();
}

}  // namespace swoop
