#pragma once
// The process-wide stop flag of the long-running commands: set by SIGINT or
// SIGTERM, or when an optional run duration has passed.

#include <atomic>

namespace swoop::app {

// Installs the handlers on first use.
std::atomic<bool>& stop_flag();
// Sets the stop flag after `seconds` (0: never), from a detached timer thread.
void stop_after(double seconds);

}  // namespace swoop::app
