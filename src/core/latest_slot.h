#pragma once
// A one-item slot between two threads that holds the newest item only: a newer
// one replaces it unread, so a slow reader works on the freshest data and
// nothing queues.

#include <chrono>
#include <condition_variable>
#include <mutex>
#include <optional>

namespace swoop {

template <class T>
class LatestSlot {
 public:
  bool put(T item) {  // true when an unread item was replaced
    std::lock_guard lock(mutex_);
    const bool replaced = item_.has_value();
    item_ = std::move(item);
    ready_.notify_one();
    return replaced;
  }
  // The item, waiting up to `wait` for one; nullopt when none came.
  std::optional<T> take(std::chrono::milliseconds wait = std::chrono::milliseconds(0)) {
    std::unique_lock lock(mutex_);
    ready_.wait_for(lock, wait, [&] { return item_.has_value(); });
    std::optional<T> out = std::move(item_);
    item_.reset();
    return out;
  }

 private:
  std::mutex mutex_;
  std::condition_variable ready_;
  std::optional<T> item_;
};

}  // namespace swoop
