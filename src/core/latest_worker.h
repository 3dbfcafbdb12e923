#pragma once
// A thread of its own that works on the newest item it is offered: offering
// never waits, and an item not yet taken is replaced by a newer one, so a slow
// consumer (a viewer, a network) skips items and never holds up the producer.
// An exception from the work is counted and the thread goes on.

#include <atomic>
#include <chrono>
#include <cstdint>
#include <exception>
#include <functional>
#include <thread>

#include "core/latest_slot.h"

namespace swoop {

template <class T>
class LatestWorker {
 public:
  explicit LatestWorker(std::function<void(const T&)> work) : work_(std::move(work)), thread_([this] { run(); }) {}
  ~LatestWorker() { stop(); }
  LatestWorker(const LatestWorker&) = delete;
  LatestWorker& operator=(const LatestWorker&) = delete;

  void offer(T item) { slot_.put(std::move(item)); }
  // Ends the thread after the item in hand; offers after it are not worked on. An owner whose work uses its
  // other members calls it first in its destructor.
  void stop() {
    stop_ = true;
    if (thread_.joinable()) thread_.join();
  }
  std::uint64_t failures() const { return failures_; }

 private:
  void run() {
    while (!stop_) {
      auto item = slot_.take(std::chrono::milliseconds(100));
      if (!item) continue;
      try {
        work_(*item);
      } catch (const std::exception&) {
        ++failures_;
      }
    }
  }

  std::function<void(const T&)> work_;
  LatestSlot<T> slot_;
  std::atomic<bool> stop_{false};
  std::atomic<std::uint64_t> failures_{0};
  std::thread thread_;  // last: it starts once the rest is built
};

}  // namespace swoop
