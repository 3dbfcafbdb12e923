#pragma once
// Where the vision server takes its frames from, whatever carries them: the frame link's ZeroMQ receivers
// (transport/frame_link.h) or a ROS 2 camera driver's topics (ros2/realsense_receiver.h). No socket here, so a
// receiver on another transport links no ZeroMQ.

#include <chrono>
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "core/clock.h"
#include "wire/frame_message.h"

namespace swoop {

// 1920 x 1200 covers the colour streams of the D400 series (1920 x 1080) and Kinect-class cameras; a frame of the
// codecs' 4096 x 4096 would cost seconds of segmentation.
constexpr int kLargestReceivedWidthPx = 1920;
constexpr int kLargestReceivedHeightPx = 1200;

struct ReceivedFrame {
  DecodedFrame frame;
  bool has_capture_time = false;  // imagezmq carries none: capture and send times are the receipt time
  Instant received;  // on both clocks: the wall one to compare with the camera's stamps, the steady one for ages
  std::int64_t decoded_ns = 0;
  FrameMessage payloads;  // the message bytes as received, when the link keeps them
};

class FrameReceiver {
 public:
  virtual ~FrameReceiver() = default;
  // The next whole frame pair, or nothing within `timeout`. A message that is not a valid frame is refused
  // (the REP peer is answered "ERROR ...", so it is never left waiting) and thrown as swoop::Error.
  virtual std::optional<ReceivedFrame> receive(std::chrono::milliseconds timeout) = 0;
  virtual std::string endpoint() const = 0;
  // A receiver that connects out (imagezmq_pub's SUB) reopens its link whenever it is lost
  // (persistent_connection.h); on TCP every receiver drops a connection over its message bounds
  // (zmtp_gate.h): one line for each, since the last call.
  virtual std::vector<std::string> take_link_resets() { return {}; }
  // What arrived since the start, for the server's summary, when the receiver counts more than frames (a ROS 2
  // camera's messages per topic); empty otherwise.
  virtual std::string tally() const { return {}; }
};

}  // namespace swoop
