#pragma once
// The ROS 2 messages swoop reads and writes, as CDR (cdr.h), field for field
// as their published definitions (sensor_msgs, geometry_msgs, tf2_msgs,
// vision_msgs 4): small value types with units in the names, and their DDS
// names (ROS 2's convention: topic /ns/name is rt/ns/name, type pkg/msg/T is
// pkg::msg::dds_::T_). Decoders throw swoop::Error (truncated_payload,
// corrupt_payload, oversized_payload, unsupported_format) for a message that
// is not what it says.

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <array>
#include <cstdint>
#include <span>
#include <string>
#include <vector>

#include "cloud/point_cloud.h"
#include "geometry/camera_intrinsics.h"

namespace swoop::ros2 {

using CdrBytes = std::vector<std::uint8_t>;

struct RosType {
  const char* ros_name;  // "sensor_msgs/msg/Image"
  const char* dds_name;  // "sensor_msgs::msg::dds_::Image_"
};
inline constexpr RosType kImageType{"sensor_msgs/msg/Image", "sensor_msgs::msg::dds_::Image_"};
inline constexpr RosType kCompressedImageType{"sensor_msgs/msg/CompressedImage",
                                              "sensor_msgs::msg::dds_::CompressedImage_"};
inline constexpr RosType kCameraInfoType{"sensor_msgs/msg/CameraInfo", "sensor_msgs::msg::dds_::CameraInfo_"};
inline constexpr RosType kPointCloud2Type{"sensor_msgs/msg/PointCloud2", "sensor_msgs::msg::dds_::PointCloud2_"};
inline constexpr RosType kPoseStampedType{"geometry_msgs/msg/PoseStamped", "geometry_msgs::msg::dds_::PoseStamped_"};
inline constexpr RosType kTfMessageType{"tf2_msgs/msg/TFMessage", "tf2_msgs::msg::dds_::TFMessage_"};
inline constexpr RosType kDetection3DArrayType{"vision_msgs/msg/Detection3DArray",
                                               "vision_msgs::msg::dds_::Detection3DArray_"};

// "/camera/color/image_raw" -> "rt/camera/color/image_raw"
std::string dds_topic(const std::string& ros_topic);

struct Header {
  Header() = default;
  Header(std::int64_t stamp, std::string frame) : stamp_ns(stamp), frame_id(std::move(frame)) {}
  std::int64_t stamp_ns = 0;  // builtin_interfaces/Time: seconds and nanoseconds since the epoch
  std::string frame_id;
};

struct Image {
  Header header;
  std::uint32_t height = 0, width = 0;
  std::string encoding;  // "rgb8", "bgr8", "16UC1", ...
  bool big_endian = false;
  std::uint32_t step = 0;  // bytes per row
  std::vector<std::uint8_t> data;
};

struct CompressedImage {
  Header header;
  std::string format;  // "jpeg", "16UC1; compressedDepth rvl", ...
  std::vector<std::uint8_t> data;
};

struct CameraInfo {
  Header header;
  std::uint32_t height = 0, width = 0;
  std::string distortion_model;  // "plumb_bob", "rational_polynomial", ...
  std::vector<double> d;
  std::array<double, 9> k{};   // row-major intrinsics, pixels
  std::array<double, 9> r{};   // rectification
  std::array<double, 12> p{};  // projection
  std::uint32_t binning_x = 0, binning_y = 0;
  std::uint32_t roi_x_offset = 0, roi_y_offset = 0, roi_height = 0, roi_width = 0;
  bool roi_do_rectify = false;
};

struct Pose {
  Eigen::Vector3d position_m = Eigen::Vector3d::Zero();
  Eigen::Quaterniond orientation = Eigen::Quaterniond::Identity();
};

struct PoseStamped {
  Header header;
  Pose pose;
};

struct TransformStamped {
  Header header;  // the parent frame
  std::string child_frame_id;
  Eigen::Vector3d translation_m = Eigen::Vector3d::Zero();
  Eigen::Quaterniond rotation = Eigen::Quaterniond::Identity();
};

// vision_msgs/Detection3D with one hypothesis (the class and its score) at the box's centre.
struct Detection3D {
  Header header;
  std::string class_id;
  double score = 0.0;
  Pose pose;  // the hypothesis' pose and the box's centre; covariance unknown (zeros)
  Eigen::Vector3d size_m = Eigen::Vector3d::Zero();
  std::string id;
};

// A camera's model as realsense-ros fills a D4xx colour stream's: plumb_bob (its five coefficients, zeros for an
// undistorted camera), k from the focal lengths and principal point, r identity, p = [k | 0].
CameraInfo camera_info_of(const CameraIntrinsics& k, const Header& header);

CdrBytes encode(const Image& m);
CdrBytes encode(const CompressedImage& m);
CdrBytes encode(const CameraInfo& m);
CdrBytes encode(const PoseStamped& m);
CdrBytes encode_tf(const std::vector<TransformStamped>& transforms);  // tf2_msgs/TFMessage
CdrBytes encode_detections(const Header& header, const std::vector<Detection3D>& detections);
// x, y, z FLOAT32 then rgb FLOAT32 (0x00RRGGBB packed, PCL's way): 16 bytes a point, one row, dense.
CdrBytes encode_point_cloud(const Header& header, const PointCloud& cloud);

struct DecodeCaps {
  std::size_t max_bytes = 64u << 20;  // an image's data
  std::size_t max_elements = 4096;    // any other sequence
};
Image decode_image(std::span<const std::uint8_t> cdr, const DecodeCaps& caps = {});
CompressedImage decode_compressed_image(std::span<const std::uint8_t> cdr, const DecodeCaps& caps = {});
CameraInfo decode_camera_info(std::span<const std::uint8_t> cdr, const DecodeCaps& caps = {});
PoseStamped decode_pose_stamped(std::span<const std::uint8_t> cdr);

}  // namespace swoop::ros2
