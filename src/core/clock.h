#pragma once
// Two clocks. The wall clock (system clock, nanoseconds since the epoch) is what
// travels between processes: capture and send stamps, the logs. The steady clock
// never steps (NTP, `date -s`): every interval this process acts on (a frame's
// age, the poses around a capture, how long since a summary) is measured on it.
// A stamp from elsewhere is put on the steady clock once, at receipt.

#include <chrono>
#include <cstdint>

namespace swoop {

inline std::int64_t now_ns() {
  return std::chrono::duration_cast<std::chrono::nanoseconds>(std::chrono::system_clock::now().time_since_epoch())
      .count();
}

inline std::int64_t steady_ns() {
  return std::chrono::duration_cast<std::chrono::nanoseconds>(std::chrono::steady_clock::now().time_since_epoch())
      .count();
}

// One instant read on both clocks.
struct Instant {
  std::int64_t wall_ns = 0;
  std::int64_t steady_ns = 0;

  static Instant now() { return {swoop::now_ns(), swoop::steady_ns()}; }
  // Another instant, given by its wall-clock stamp, on the steady clock: as far before (or after) this one.
  std::int64_t steady_of(std::int64_t wall_stamp_ns) const { return steady_ns - (wall_ns - wall_stamp_ns); }
};

}  // namespace swoop
