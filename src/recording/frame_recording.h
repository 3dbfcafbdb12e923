#pragma once
// One file holding a compressed native stream with its headers, as received:
// "SWOOPREC" + u32 version 1, then per frame three length-prefixed parts
// (u64 little-endian length, then the bytes): header, colour, depth.
// Replaying it sends the same payload bytes.

#include <fstream>
#include <optional>
#include <string>

#include "wire/frame_message.h"

namespace swoop {

class FrameRecordingWriter {
 public:
  explicit FrameRecordingWriter(const std::string& path);  // throws swoop::Error(unreadable_file)
  void write(const FrameMessage& frame);
  std::size_t frames_written() const { return frames_; }

 private:
  std::string path_;
  std::ofstream out_;
  std::size_t frames_ = 0;
};

class FrameRecordingReader {
 public:
  // Throws swoop::Error: file_not_found, unsupported_format (not a recording, another version).
  explicit FrameRecordingReader(const std::string& path);
  // The next frame, nothing at the end. Throws truncated_payload for a file cut inside a frame,
  // oversized_payload for a part longer than 64 MiB.
  std::optional<FrameMessage> next();
  void rewind();

 private:
  std::string path_;
  std::ifstream in_;
};

}  // namespace swoop
