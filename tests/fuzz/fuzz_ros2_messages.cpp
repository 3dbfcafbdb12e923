// libFuzzer target: the ROS 2 message decoders (CDR off a DDS topic anyone on the network may publish to) and
// the CameraInfo -> camera model step, on arbitrary bytes (see fuzz_depth_decoders.cpp).

#include <cstdint>
#include <span>

#include "core/error.h"
#include "ros2/realsense_receiver.h"
#include "rosmsg/ros_messages.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::span<const std::uint8_t> all(data, size);
  const swoop::ros2::DecodeCaps caps{1u << 20, 1024};
  try {
    swoop::ros2::decode_image(all, caps);
  } catch (const swoop::Error&) {
  }
  try {
    swoop::ros2::decode_compressed_image(all, caps);
  } catch (const swoop::Error&) {
  }
  try {
    swoop::ros2::intrinsics_of(swoop::ros2::decode_camera_info(all, caps));
  } catch (const swoop::Error&) {
  }
  try {
    swoop::ros2::decode_pose_stamped(all);
  } catch (const swoop::Error&) {
  }
  return 0;
}
