#pragma once
// Where the camera publisher gets its frames: anything that hands out one frame
// at a time, either to be encoded as it is sent (a simulator, image files, a live
// camera) or already encoded (a recording, sent as recorded with a new capture
// stamp). The executables build the sources (src/sources); the publisher only
// paces and sends.

#include <opencv2/core.hpp>
#include <optional>
#include <string>
#include <variant>
#include <vector>

#include "geometry/camera_intrinsics.h"
#include "wire/frame_message.h"

namespace swoop {

// One RGB-D frame to encode.
struct SourceFrame {
  std::string name;
  cv::Mat color_bgr;  // CV_8UC3
  cv::Mat depth;      // CV_16UC1
  CameraIntrinsics intrinsics;
};

// A frame to encode, or one encoded as recorded (native protocol bytes).
using SourcedFrame = std::variant<SourceFrame, FrameMessage>;

class FrameSource {
 public:
  virtual ~FrameSource() = default;
  // The next frame; nothing at the end of the source.
  virtual std::optional<SourcedFrame> next() = 0;
  // Starts the source over, for a camera that loops.
  virtual void rewind() = 0;
  // Once next() has said the end: what the user should know about it (a recording cut short), or nothing.
  virtual std::string end_note() const { return {}; }
};

// Frames held in memory, in order.
class FrameList : public FrameSource {
 public:
  explicit FrameList(std::vector<SourceFrame> frames) : frames_(std::move(frames)) {}
  std::optional<SourcedFrame> next() override {
    if (next_ == frames_.size()) return std::nullopt;
    return frames_[next_++];
  }
  void rewind() override { next_ = 0; }

 private:
  std::vector<SourceFrame> frames_;
  std::size_t next_ = 0;
};

}  // namespace swoop
