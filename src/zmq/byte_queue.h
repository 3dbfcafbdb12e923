#pragma once
// Bytes on their way from one socket to the other, in order: appended at the back, taken from the front.

#include <cstddef>
#include <cstdint>
#include <span>
#include <vector>

namespace swoop {

class ByteQueue {
 public:
  void append(std::span<const std::uint8_t> bytes) {
    if (begin_ == bytes_.size()) clear();
    bytes_.insert(bytes_.end(), bytes.begin(), bytes.end());
  }
  void append(std::uint8_t byte) { append(std::span(&byte, 1)); }
  std::span<const std::uint8_t> front() const { return std::span(bytes_).subspan(begin_); }
  std::size_t size() const { return bytes_.size() - begin_; }
  bool empty() const { return size() == 0; }
  // Takes `n` bytes off the front; the storage is reused once the front catches up, and a large one let go
  // (a box of a few megabytes need not stay held between frames).
  void consume(std::size_t n) {
    begin_ += n;
    if (begin_ < bytes_.size()) {
      if (begin_ > (1u << 20) && begin_ > bytes_.size() / 2) compact();
      return;
    }
    clear();
    if (bytes_.capacity() > kKeptBytes) bytes_.shrink_to_fit();
  }

 private:
  static constexpr std::size_t kKeptBytes = 1u << 20;
  void clear() {
    bytes_.clear();
    begin_ = 0;
  }
  void compact() {
    bytes_.erase(bytes_.begin(), bytes_.begin() + static_cast<std::ptrdiff_t>(begin_));
    begin_ = 0;
  }
  std::vector<std::uint8_t> bytes_;
  std::size_t begin_ = 0;
};

}  // namespace swoop
