#pragma once
// OMG CDR as ROS 2 puts it on DDS (XCDR1, little-endian, encapsulation
// 0x00 0x01 0x00 0x00): each primitive aligned to its size (8 at most) from the
// end of the 4-byte encapsulation header; a string is its length with the NUL,
// the bytes, the NUL; a sequence its count, then the elements; fixed arrays no
// count. The reader checks every length against what is left and against a
// caller's cap, so a hostile message is a named error, never a huge allocation.

#include <cstdint>
#include <span>
#include <string>
#include <string_view>
#include <vector>

namespace swoop::ros2 {

class CdrWriter {
 public:
  CdrWriter();  // the encapsulation header: CDR, little-endian
  void u8(std::uint8_t v);
  void boolean(bool v) { u8(v ? 1 : 0); }
  void u32(std::uint32_t v);
  void i32(std::int32_t v) { u32(static_cast<std::uint32_t>(v)); }
  void f32(float v);
  void f64(double v);
  void string(std::string_view s);
  void bytes(std::span<const std::uint8_t> data);  // sequence<uint8>
  void f64_array(std::span<const double> values);  // double[N]: no count
  void f64_sequence(std::span<const double> values);
  void count(std::size_t n);  // a sequence's length, before its elements
  const std::vector<std::uint8_t>& data() const { return out_; }
  std::vector<std::uint8_t> take() { return std::move(out_); }

 private:
  void align(std::size_t n);
  void raw(const void* p, std::size_t n);
  std::vector<std::uint8_t> out_;
};

class CdrReader {
 public:
  // Throws swoop::Error: truncated_payload (shorter than its header), unsupported_format (another encapsulation
  // than little-endian plain CDR).
  explicit CdrReader(std::span<const std::uint8_t> message);
  std::uint8_t u8();
  bool boolean() { return u8() != 0; }
  std::uint32_t u32();
  std::int32_t i32() { return static_cast<std::int32_t>(u32()); }
  float f32();
  double f64();
  std::string string(std::size_t max_bytes = 4096);
  std::vector<std::uint8_t> bytes(std::size_t max_bytes);
  void f64_array(std::span<double> out);
  std::vector<double> f64_sequence(std::size_t max_count);
  std::size_t count(std::size_t max_count);  // a sequence's length: Error(oversized_payload) above max_count
  std::size_t remaining() const { return data_.size() - pos_; }

 private:
  void align(std::size_t n);
  const std::uint8_t* take(std::size_t n);
  std::span<const std::uint8_t> data_;  // after the encapsulation header
  std::size_t pos_ = 0;
};

}  // namespace swoop::ros2
