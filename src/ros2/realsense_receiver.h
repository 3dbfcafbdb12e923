#pragma once
// Frames from a RealSense run by realsense-ros (ROS 2), as one more frame
// protocol of the vision server: the colour image and the depth aligned to it,
// raw (sensor_msgs/Image rgb8 / bgr8 and 16UC1 millimetres) or through
// image_transport (CompressedImage: JPEG, and compressedDepth PNG or RVL),
// paired by their stamps, with the colour CameraInfo's intrinsics. Sensor-data
// QoS, as realsense-ros publishes. Messages are decoded on the receiving
// thread; Fast DDS's thread only keeps the newest of each topic.

#include <memory>
#include <string>

#include "codec/decode_limits.h"
#include "ros2/dds_node.h"
#include "wire/frame_receiver.h"

namespace swoop::ros2 {

struct RealsenseTopics {
  std::string camera = "/camera/camera";  // realsense-ros 4's namespace and camera name
  bool compressed = false;                // image_transport's /compressed and /compressedDepth
  std::string color() const;              // CAMERA/color/image_raw[/compressed]
  std::string depth() const;              // CAMERA/aligned_depth_to_color/image_raw[/compressedDepth]
  std::string info() const;               // CAMERA/color/camera_info
};

struct RealsenseReceiverConfig {
  DdsNodeConfig node;
  RealsenseTopics topics;
  double max_pair_gap_s = 0.02;  // colour and depth further apart than this are not one frame
  DecodeLimits limits{kLargestReceivedWidthPx, kLargestReceivedHeightPx};
};

// Throws swoop::Error(socket_error) when Fast DDS refuses the participant or a topic.
std::unique_ptr<FrameReceiver> make_realsense_receiver(const RealsenseReceiverConfig& config);

// A CameraInfo as swoop's camera model: k's focal lengths and principal point, millimetre depth, and
// plumb_bob's five coefficients read as `plumb_bob_means`: realsense-ros calls every RealSense model but
// Kannala-Brandt "plumb_bob", and a D4xx colour stream (so depth aligned to it) is inverse Brown-Conrady.
// Throws swoop::Error(unsupported_format) for another distortion model with non-zero coefficients,
// invalid_config for a degenerate k.
CameraIntrinsics intrinsics_of(const CameraInfo& info, Distortion plumb_bob_means = Distortion::inverse_brown_conrady);

}  // namespace swoop::ros2
