#include "recording/frame_recording.h"

#include <array>
#include <cstdint>
#include <cstring>
#include <filesystem>

#include "core/error.h"

namespace swoop {

namespace {

constexpr std::array<char, 8> kMagic{'S', 'W', 'O', 'O', 'P', 'R', 'E', 'C'};
constexpr std::uint32_t kVersion = 1;
constexpr std::uint64_t kMaxPartBytes = 64u << 20;
constexpr std::streamoff kPreambleBytes = sizeof kMagic + sizeof kVersion;

template <typename T>
void put(std::ofstream& out, T value) {
  std::array<char, sizeof(T)> raw;
  for (std::size_t i = 0; i < sizeof(T); ++i) raw[i] = static_cast<char>((value >> (8 * i)) & 0xff);
  out.write(raw.data(), raw.size());
}

template <typename T>
bool get(std::ifstream& in, T& value) {
  std::array<unsigned char, sizeof(T)> raw;
  if (!in.read(reinterpret_cast<char*>(raw.data()), raw.size())) return false;
  value = 0;
  for (std::size_t i = 0; i < sizeof(T); ++i) value |= static_cast<T>(raw[i]) << (8 * i);
  return true;
}

template <typename Bytes>
void put_part(std::ofstream& out, const Bytes& bytes) {
  put<std::uint64_t>(out, bytes.size());
  out.write(reinterpret_cast<const char*>(bytes.data()), static_cast<std::streamsize>(bytes.size()));
}

template <typename Bytes>
void get_part(std::ifstream& in, Bytes& bytes, const std::string& path) {
  std::uint64_t size = 0;
  if (!get(in, size)) throw Error(ErrorCode::truncated_payload, path + ": recording ends inside a frame");
  if (size > kMaxPartBytes) throw Error(ErrorCode::oversized_payload, path + ": recorded part over 64 MiB");
  bytes.resize(size);
  if (!in.read(reinterpret_cast<char*>(bytes.data()), static_cast<std::streamsize>(size))) {
    throw Error(ErrorCode::truncated_payload, path + ": recording ends inside a frame");
  }
}

}  // namespace

FrameRecordingWriter::FrameRecordingWriter(const std::string& path) : path_(path), out_(path, std::ios::binary) {
  if (!out_) throw Error(ErrorCode::unreadable_file, path + ": cannot write");
  out_.write(kMagic.data(), kMagic.size());
  put(out_, kVersion);
}

void FrameRecordingWriter::write(const FrameMessage& frame) {
  put_part(out_, frame.header);
  put_part(out_, frame.color);
  put_part(out_, frame.depth);
  out_.flush();  // a recording cut by a kill keeps every whole frame
  if (!out_) throw Error(ErrorCode::unreadable_file, path_ + ": write failed");
  ++frames_;
}

FrameRecordingReader::FrameRecordingReader(const std::string& path) : path_(path), in_(path, std::ios::binary) {
  if (!std::filesystem::exists(path)) throw Error(ErrorCode::file_not_found, path + ": no such recording");
  std::array<char, 8> magic{};
  std::uint32_t version = 0;
  if (!in_.read(magic.data(), magic.size()) || magic != kMagic || !get(in_, version)) {
    throw Error(ErrorCode::unsupported_format, path + ": not a swoop recording");
  }
  if (version != kVersion) {
    throw Error(ErrorCode::unsupported_format, path + ": recording version " + std::to_string(version));
  }
}

std::optional<FrameMessage> FrameRecordingReader::next() {
  if (in_.peek() == std::char_traits<char>::eof()) return std::nullopt;
  FrameMessage frame;
  get_part(in_, frame.header, path_);
  get_part(in_, frame.color, path_);
  get_part(in_, frame.depth, path_);
  return frame;
}

void FrameRecordingReader::rewind() {
  in_.clear();
  in_.seekg(kPreambleBytes);
}

}  // namespace swoop
