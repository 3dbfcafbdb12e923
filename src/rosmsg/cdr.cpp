#include "rosmsg/cdr.h"

#include <bit>
#include <cstring>

#include "core/error.h"

namespace swoop::ros2 {

namespace {

static_assert(std::endian::native == std::endian::little, "CDR is written as the host stores it");
constexpr std::uint8_t kEncapsulation[4] = {0x00, 0x01, 0x00, 0x00};  // CDR_LE, no options
constexpr std::size_t kHeader = sizeof(kEncapsulation);

}  // namespace

CdrWriter::CdrWriter() : out_(std::begin(kEncapsulation), std::end(kEncapsulation)) {}

void CdrWriter::align(std::size_t n) {
  const std::size_t at = out_.size() - kHeader;
  out_.resize(out_.size() + (n - at % n) % n, 0);
}

void CdrWriter::raw(const void* p, std::size_t n) {
  const auto* b = static_cast<const std::uint8_t*>(p);
  out_.insert(out_.end(), b, b + n);
}

void CdrWriter::u8(std::uint8_t v) { out_.push_back(v); }

void CdrWriter::u32(std::uint32_t v) {
  align(4);
  raw(&v, 4);
}

void CdrWriter::f32(float v) {
  align(4);
  raw(&v, 4);
}

void CdrWriter::f64(double v) {
  align(8);
  raw(&v, 8);
}

void CdrWriter::string(std::string_view s) {
  u32(static_cast<std::uint32_t>(s.size() + 1));
  raw(s.data(), s.size());
  out_.push_back(0);
}

void CdrWriter::count(std::size_t n) { u32(static_cast<std::uint32_t>(n)); }

void CdrWriter::bytes(std::span<const std::uint8_t> data) {
  count(data.size());
  raw(data.data(), data.size());
}

void CdrWriter::f64_array(std::span<const double> values) {
  for (double v : values) f64(v);
}

void CdrWriter::f64_sequence(std::span<const double> values) {
  count(values.size());
  f64_array(values);
}

CdrReader::CdrReader(std::span<const std::uint8_t> message) {
  if (message.size() < kHeader) throw Error(ErrorCode::truncated_payload, "CDR message shorter than its header");
  if (message[0] != 0x00 || message[1] != 0x01) {
    throw Error(ErrorCode::unsupported_format, "CDR encapsulation " + std::to_string(message[0]) + "," +
                                                   std::to_string(message[1]) +
                                                   ": only little-endian CDR (0,1) is read");
  }
  data_ = message.subspan(kHeader);
}

void CdrReader::align(std::size_t n) {
  const std::size_t padding = (n - pos_ % n) % n;
  take(std::min(padding, remaining()));  // the last field may end the message without its padding
}

const std::uint8_t* CdrReader::take(std::size_t n) {
  if (n > remaining()) throw Error(ErrorCode::truncated_payload, "CDR message ends inside a field");
  const std::uint8_t* p = data_.data() + pos_;
  pos_ += n;
  return p;
}

std::uint8_t CdrReader::u8() { return *take(1); }

std::uint32_t CdrReader::u32() {
  align(4);
  std::uint32_t v;
  std::memcpy(&v, take(4), 4);
  return v;
}

float CdrReader::f32() {
  align(4);
  float v;
  std::memcpy(&v, take(4), 4);
  return v;
}

double CdrReader::f64() {
  align(8);
  double v;
  std::memcpy(&v, take(8), 8);
  return v;
}

std::size_t CdrReader::count(std::size_t max_count) {
  const std::uint32_t n = u32();
  if (n > max_count) {
    throw Error(ErrorCode::oversized_payload, "CDR sequence of " + std::to_string(n) + " elements, more than the " +
                                                  std::to_string(max_count) + " allowed");
  }
  return n;
}

std::string CdrReader::string(std::size_t max_bytes) {
  const std::size_t n = count(max_bytes + 1);
  if (n == 0) return {};  // some writers send an empty string as length 0
  const auto* p = reinterpret_cast<const char*>(take(n));
  if (p[n - 1] != '\0') throw Error(ErrorCode::corrupt_payload, "CDR string without its terminating NUL");
  return {p, n - 1};
}

std::vector<std::uint8_t> CdrReader::bytes(std::size_t max_bytes) {
  const std::size_t n = count(max_bytes);
  const std::uint8_t* p = take(n);
  return {p, p + n};
}

void CdrReader::f64_array(std::span<double> out) {
  for (double& v : out) v = f64();
}

std::vector<double> CdrReader::f64_sequence(std::size_t max_count) {
  std::vector<double> out(count(max_count));
  f64_array(out);
  return out;
}

}  // namespace swoop::ros2
