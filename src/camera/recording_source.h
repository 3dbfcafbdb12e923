#pragma once
// The frames of a recording made by swoop record, read one at a time and sent as
// recorded (the publisher restamps them).

#include <string>

#include "camera/frame_source.h"
#include "recording/frame_recording.h"

namespace swoop {

class RecordingSource : public FrameSource {
 public:
  // Throws the recording reader's errors: file_not_found, unsupported_format; next() truncated_payload.
  explicit RecordingSource(const std::string& path) : reader_(path) {}
  std::optional<SourcedFrame> next() override {
    std::optional<FrameMessage> message = reader_.next();
    if (!message) return std::nullopt;
    return std::move(*message);
  }
  void rewind() override { reader_.rewind(); }

 private:
  FrameRecordingReader reader_;
};

}  // namespace swoop
