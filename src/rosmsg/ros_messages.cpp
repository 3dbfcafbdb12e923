#include "rosmsg/ros_messages.h"

#include <algorithm>
#include <cstring>

#include "core/error.h"
#include "rosmsg/cdr.h"

namespace swoop::ros2 {

namespace {

constexpr std::int64_t kNsPerSecond = 1'000'000'000;
constexpr std::uint8_t kFloat32 = 7;  // sensor_msgs/PointField FLOAT32

void write(CdrWriter& w, const Header& h) {
  std::int64_t seconds = h.stamp_ns / kNsPerSecond, nanos = h.stamp_ns % kNsPerSecond;
  if (nanos < 0) {  // builtin_interfaces/Time keeps nanoseconds in [0, 1e9)
    --seconds;
    nanos += kNsPerSecond;
  }
  w.i32(static_cast<std::int32_t>(seconds));
  w.u32(static_cast<std::uint32_t>(nanos));
  w.string(h.frame_id);
}

Header read_header(CdrReader& r) {
  Header h;
  const std::int64_t seconds = r.i32();
  const std::uint32_t nanos = r.u32();
  if (nanos >= kNsPerSecond) throw Error(ErrorCode::corrupt_payload, "ROS time with nanosec >= 1e9");
  h.stamp_ns = seconds * kNsPerSecond + nanos;
  h.frame_id = r.string();
  return h;
}

void write_xyz(CdrWriter& w, const Eigen::Vector3d& v) {
  w.f64(v.x());
  w.f64(v.y());
  w.f64(v.z());
}

void write_quaternion(CdrWriter& w, const Eigen::Quaterniond& q) {
  w.f64(q.x());
  w.f64(q.y());
  w.f64(q.z());
  w.f64(q.w());
}

void write(CdrWriter& w, const Pose& p) {
  write_xyz(w, p.position_m);
  write_quaternion(w, p.orientation);
}

Eigen::Vector3d read_xyz(CdrReader& r) {
  const double x = r.f64(), y = r.f64(), z = r.f64();
  return {x, y, z};
}

Pose read_pose(CdrReader& r) {
  Pose p;
  p.position_m = read_xyz(r);
  const double x = r.f64(), y = r.f64(), z = r.f64(), w = r.f64();
  p.orientation = Eigen::Quaterniond(w, x, y, z);
  return p;
}

void write_field(CdrWriter& w, const char* name, std::uint32_t offset) {
  w.string(name);
  w.u32(offset);
  w.u8(kFloat32);
  w.u32(1);
}

// The packed colour PCL and RViz read from an "rgb" FLOAT32 field.
float packed_rgb(const Eigen::Vector3f& rgb) {
  const auto byte = [](float c) { return static_cast<std::uint32_t>(std::clamp(c, 0.0f, 1.0f) * 255.0f + 0.5f); };
  const std::uint32_t packed = byte(rgb.x()) << 16 | byte(rgb.y()) << 8 | byte(rgb.z());
  float out;
  std::memcpy(&out, &packed, 4);
  return out;
}

void expect_consumed(const CdrReader& r, const char* type) {
  // Trailing padding is allowed; more than an alignment's worth means the message is not this type.
  if (r.remaining() >= 8) throw Error(ErrorCode::corrupt_payload, std::string(type) + " message with bytes left over");
}

}  // namespace

std::string dds_topic(const std::string& ros_topic) {
  if (ros_topic.empty() || ros_topic[0] != '/') {
    throw Error(ErrorCode::invalid_argument, "ROS topic '" + ros_topic + "': a topic starts with /");
  }
  return "rt" + ros_topic;
}

CdrBytes encode(const Image& m) {
  CdrWriter w;
  write(w, m.header);
  w.u32(m.height);
  w.u32(m.width);
  w.string(m.encoding);
  w.boolean(m.big_endian);
  w.u32(m.step);
  w.bytes(m.data);
  return w.take();
}

CdrBytes encode(const CompressedImage& m) {
  CdrWriter w;
  write(w, m.header);
  w.string(m.format);
  w.bytes(m.data);
  return w.take();
}

CdrBytes encode(const CameraInfo& m) {
  CdrWriter w;
  write(w, m.header);
  w.u32(m.height);
  w.u32(m.width);
  w.string(m.distortion_model);
  w.f64_sequence(m.d);
  w.f64_array(m.k);
  w.f64_array(m.r);
  w.f64_array(m.p);
  w.u32(m.binning_x);
  w.u32(m.binning_y);
  for (std::uint32_t v : {m.roi_x_offset, m.roi_y_offset, m.roi_height, m.roi_width}) w.u32(v);
  w.boolean(m.roi_do_rectify);
  return w.take();
}

CdrBytes encode(const PoseStamped& m) {
  CdrWriter w;
  write(w, m.header);
  write(w, m.pose);
  return w.take();
}

CdrBytes encode_tf(const std::vector<TransformStamped>& transforms) {
  CdrWriter w;
  w.count(transforms.size());
  for (const TransformStamped& t : transforms) {
    write(w, t.header);
    w.string(t.child_frame_id);
    write_xyz(w, t.translation_m);
    write_quaternion(w, t.rotation);
  }
  return w.take();
}

CdrBytes encode_detections(const Header& header, const std::vector<Detection3D>& detections) {
  CdrWriter w;
  write(w, header);
  w.count(detections.size());
  for (const Detection3D& d : detections) {
    write(w, d.header);
    w.count(1);  // results: one hypothesis
    w.string(d.class_id);
    w.f64(d.score);
    write(w, d.pose);
    const std::array<double, 36> unknown_covariance{};
    w.f64_array(unknown_covariance);
    write(w, d.pose);  // bbox.center
    write_xyz(w, d.size_m);
    w.string(d.id);
  }
  return w.take();
}

CdrBytes encode_point_cloud(const Header& header, const PointCloud& cloud) {
  constexpr std::uint32_t kStep = 16;
  CdrWriter w;
  write(w, header);
  w.u32(1);  // height: unordered
  w.u32(static_cast<std::uint32_t>(cloud.size()));
  w.count(4);
  write_field(w, "x", 0);
  write_field(w, "y", 4);
  write_field(w, "z", 8);
  write_field(w, "rgb", 12);
  w.boolean(false);  // is_bigendian
  w.u32(kStep);
  w.u32(static_cast<std::uint32_t>(cloud.size() * kStep));
  std::vector<std::uint8_t> data(cloud.size() * kStep);
  for (std::size_t i = 0; i < cloud.size(); ++i) {
    const float point[4] = {static_cast<float>(cloud.points_m[i].x()), static_cast<float>(cloud.points_m[i].y()),
                            static_cast<float>(cloud.points_m[i].z()),
                            packed_rgb(cloud.has_colors() ? cloud.colors_rgb[i] : Eigen::Vector3f::Constant(0.6f))};
    std::memcpy(data.data() + i * kStep, point, kStep);
  }
  w.bytes(data);
  w.boolean(true);  // is_dense: no invalid points
  return w.take();
}

Image decode_image(std::span<const std::uint8_t> cdr, const DecodeCaps& caps) {
  CdrReader r(cdr);
  Image m;
  m.header = read_header(r);
  m.height = r.u32();
  m.width = r.u32();
  m.encoding = r.string();
  m.big_endian = r.boolean();
  m.step = r.u32();
  m.data = r.bytes(caps.max_bytes);
  expect_consumed(r, "sensor_msgs/Image");
  if (static_cast<std::uint64_t>(m.step) * m.height != m.data.size()) {
    throw Error(ErrorCode::size_mismatch, "sensor_msgs/Image of " + std::to_string(m.height) + " rows of " +
                                              std::to_string(m.step) + " bytes carries " +
                                              std::to_string(m.data.size()) + " bytes");
  }
  return m;
}

CompressedImage decode_compressed_image(std::span<const std::uint8_t> cdr, const DecodeCaps& caps) {
  CdrReader r(cdr);
  CompressedImage m;
  m.header = read_header(r);
  m.format = r.string();
  m.data = r.bytes(caps.max_bytes);
  expect_consumed(r, "sensor_msgs/CompressedImage");
  return m;
}

CameraInfo decode_camera_info(std::span<const std::uint8_t> cdr, const DecodeCaps& caps) {
  CdrReader r(cdr);
  CameraInfo m;
  m.header = read_header(r);
  m.height = r.u32();
  m.width = r.u32();
  m.distortion_model = r.string();
  m.d = r.f64_sequence(caps.max_elements);
  r.f64_array(m.k);
  r.f64_array(m.r);
  r.f64_array(m.p);
  m.binning_x = r.u32();
  m.binning_y = r.u32();
  m.roi_x_offset = r.u32();
  m.roi_y_offset = r.u32();
  m.roi_height = r.u32();
  m.roi_width = r.u32();
  m.roi_do_rectify = r.boolean();
  expect_consumed(r, "sensor_msgs/CameraInfo");
  return m;
}

PoseStamped decode_pose_stamped(std::span<const std::uint8_t> cdr) {
  CdrReader r(cdr);
  PoseStamped m;
  m.header = read_header(r);
  m.pose = read_pose(r);
  expect_consumed(r, "geometry_msgs/PoseStamped");
  return m;
}

CameraInfo camera_info_of(const CameraIntrinsics& k, const Header& header) {
  CameraInfo info;
  info.header = header;
  info.width = static_cast<std::uint32_t>(k.width_px);
  info.height = static_cast<std::uint32_t>(k.height_px);
  info.distortion_model = "plumb_bob";
  for (double c : k.coeffs) info.d.push_back(k.distortion == Distortion::none ? 0.0 : c);
  info.k = {k.fx_px, 0, k.cx_px, 0, k.fy_px, k.cy_px, 0, 0, 1};
  info.r = {1, 0, 0, 0, 1, 0, 0, 0, 1};
  info.p = {k.fx_px, 0, k.cx_px, 0, 0, k.fy_px, k.cy_px, 0, 0, 0, 1, 0};
  return info;
}

}  // namespace swoop::ros2
