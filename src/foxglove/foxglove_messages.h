#pragma once
// Foxglove's message schemas (foxglove/proto, written from their published
// definitions) built from swoop's own types, serialised: what an MCAP
// recording and the live view (vision/live_view.h) carry, so a viewer shows the
// same thing from a file or a socket. Stamps are nanoseconds since the epoch.

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <cstdint>
#include <opencv2/core.hpp>
#include <span>
#include <string>
#include <vector>

#include "cloud/point_cloud.h"
#include "geometry/camera_intrinsics.h"

namespace google::protobuf {
class Descriptor;
class MessageLite;
}  // namespace google::protobuf

namespace swoop {

enum class FoxgloveType {
  compressed_image,
  raw_image,
  point_cloud,
  scene_update,
  frame_transforms,
  pose_in_frame,
  camera_calibration,
  image_annotations
};

struct MessageSchema {
  std::string name;                          // "foxglove.CompressedImage"
  std::vector<std::uint8_t> descriptor_set;  // a FileDescriptorSet of its file and every file it imports
};
MessageSchema schema_of(FoxgloveType type);
MessageSchema schema_of(const google::protobuf::Descriptor* type);  // any protobuf message type

using MessageBytes = std::vector<std::uint8_t>;
MessageBytes serialised(const google::protobuf::MessageLite& message);  // any protobuf message

MessageBytes compressed_image_message(std::int64_t stamp_ns, const std::string& frame_id,
                                      std::span<const std::uint8_t> data, const std::string& format);
// CV_16UC1 as "16UC1", rows as stored (little-endian hosts).
MessageBytes depth_image_message(std::int64_t stamp_ns, const std::string& frame_id, const cv::Mat& depth);
MessageBytes pose_message(std::int64_t stamp_ns, const std::string& frame_id, const Eigen::Vector3d& position_m,
                          const Eigen::Quaterniond& orientation);
// The camera model as Foxglove's 3D panel takes it: K and P from the focal lengths and principal point, R the
// identity, "plumb_bob" with swoop's k1, k2, p1, p2, k3 (zeros without distortion; the inverse Brown-Conrady of a
// D4xx colour stream given as realsense-ros gives it, its coefficients under plumb_bob).
MessageBytes camera_calibration_message(std::int64_t stamp_ns, const std::string& frame_id,
                                        const CameraIntrinsics& intrinsics);
// x, y, z as float32 then red, green, blue, alpha as uint8 (grey for a cloud without colours): 16 bytes a point.
MessageBytes point_cloud_message(std::int64_t stamp_ns, const std::string& frame_id, const PointCloud& cloud);

struct SceneColor {
  double r = 1.0, g = 1.0, b = 1.0, a = 1.0;
};
struct SceneSphere {
  Eigen::Vector3d centre_m;
  double diameter_m = 0.01;
  SceneColor color;
};
struct SceneBox {
  Eigen::Vector3d centre_m;
  Eigen::Quaterniond orientation = Eigen::Quaterniond::Identity();
  Eigen::Vector3d size_m;
  SceneColor color;
};
struct SceneLine {
  std::vector<Eigen::Vector3d> points_m;  // a strip
  double thickness_m = 0.003;
  SceneColor color;
};
struct SceneText {
  Eigen::Vector3d position_m;
  std::string text;
  SceneColor color;
};
// One entity, replacing the one of the same id: what is drawn for a frame.
struct Scene {
  std::string entity_id;
  std::string frame_id;
  std::vector<SceneSphere> spheres;
  std::vector<SceneBox> boxes;
  std::vector<SceneLine> lines;
  std::vector<SceneText> texts;
};
MessageBytes scene_update_message(std::int64_t stamp_ns, const Scene& scene);

// Marks over an image, in its pixels (origin: the top-left corner of the top-left pixel), each toggled apart in
// Foxglove's image panel.
struct ImagePoint {
  double x_px = 0.0, y_px = 0.0;
};
struct ImageCircle {
  ImagePoint centre;
  double diameter_px = 10.0, thickness_px = 2.0;
  SceneColor color;
};
struct ImagePolyline {
  std::vector<ImagePoint> points;
  bool closed = false;  // a loop (an outline) or a strip
  double thickness_px = 1.0;
  SceneColor color;
};
struct ImageText {
  ImagePoint position;  // its top-left corner
  std::string text;
  double font_size_px = 12.0;
  SceneColor color, background{0.0, 0.0, 0.0, 0.0};
};
struct ImageMarks {
  std::vector<ImageCircle> circles;
  std::vector<ImagePolyline> lines;
  std::vector<ImageText> texts;
};
MessageBytes image_annotations_message(std::int64_t stamp_ns, const ImageMarks& marks);

struct NamedTransform {
  std::string parent_frame, child_frame;
  Eigen::Vector3d translation_m = Eigen::Vector3d::Zero();  // the child's origin in the parent
  Eigen::Quaterniond rotation = Eigen::Quaterniond::Identity();
};
MessageBytes frame_transforms_message(std::int64_t stamp_ns, const std::vector<NamedTransform>& transforms);

}  // namespace swoop
