#include "foxglove/foxglove_messages.h"

#include <google/protobuf/descriptor.pb.h>

#include <algorithm>
#include <cstring>
#include <functional>
#include <set>

#include "CameraCalibration.pb.h"
#include "CompressedImage.pb.h"
#include "FrameTransforms.pb.h"
#include "ImageAnnotations.pb.h"
#include "PointCloud.pb.h"
#include "PoseInFrame.pb.h"
#include "RawImage.pb.h"
#include "SceneUpdate.pb.h"
#include "core/error.h"

namespace swoop {

namespace {

std::vector<std::uint8_t> descriptor_set_of(const google::protobuf::Descriptor* type) {
  google::protobuf::FileDescriptorSet set;
  std::set<std::string> added;
  std::function<void(const google::protobuf::FileDescriptor*)> add = [&](const google::protobuf::FileDescriptor* f) {
    if (!added.insert(std::string(f->name())).second) return;
    for (int i = 0; i < f->dependency_count(); ++i) add(f->dependency(i));
    f->CopyTo(set.add_file());
  };
  add(type->file());
  std::vector<std::uint8_t> bytes(set.ByteSizeLong());
  set.SerializeToArray(bytes.data(), static_cast<int>(bytes.size()));
  return bytes;
}

void set_time(google::protobuf::Timestamp& t, std::int64_t ns) {
  t.set_seconds(ns / 1'000'000'000);
  t.set_nanos(static_cast<std::int32_t>(ns % 1'000'000'000));
}

void set_vector(foxglove::Vector3& out, const Eigen::Vector3d& v) {
  out.set_x(v.x());
  out.set_y(v.y());
  out.set_z(v.z());
}

void set_quaternion(foxglove::Quaternion& out, const Eigen::Quaterniond& q) {
  out.set_x(q.x());
  out.set_y(q.y());
  out.set_z(q.z());
  out.set_w(q.w());
}

void set_pose(foxglove::Pose& out, const Eigen::Vector3d& position_m, const Eigen::Quaterniond& orientation) {
  set_vector(*out.mutable_position(), position_m);
  set_quaternion(*out.mutable_orientation(), orientation);
}

void set_color(foxglove::Color& out, const SceneColor& c) {
  out.set_r(c.r);
  out.set_g(c.g);
  out.set_b(c.b);
  out.set_a(c.a);
}

foxglove::PackedElementField field(const char* name, std::uint32_t offset,
                                   foxglove::PackedElementField::NumericType type) {
  foxglove::PackedElementField f;
  f.set_name(name);
  f.set_offset(offset);
  f.set_type(type);
  return f;
}

std::uint8_t byte_of(float channel) {
  return static_cast<std::uint8_t>(std::clamp(channel, 0.0f, 1.0f) * 255.0f + 0.5f);
}

void add_primitives(foxglove::SceneEntity& entity, const Scene& scene) {
  for (const SceneSphere& s : scene.spheres) {
    foxglove::SpherePrimitive& p = *entity.add_spheres();
    set_pose(*p.mutable_pose(), s.centre_m, Eigen::Quaterniond::Identity());
    set_vector(*p.mutable_size(), Eigen::Vector3d::Constant(s.diameter_m));
    set_color(*p.mutable_color(), s.color);
  }
  for (const SceneBox& b : scene.boxes) {
    foxglove::CubePrimitive& p = *entity.add_cubes();
    set_pose(*p.mutable_pose(), b.centre_m, b.orientation);
    set_vector(*p.mutable_size(), b.size_m);
    set_color(*p.mutable_color(), b.color);
  }
  for (const SceneLine& l : scene.lines) {
    foxglove::LinePrimitive& p = *entity.add_lines();
    p.set_type(foxglove::LinePrimitive::LINE_STRIP);
    set_pose(*p.mutable_pose(), Eigen::Vector3d::Zero(), Eigen::Quaterniond::Identity());
    p.set_thickness(l.thickness_m);
    for (const Eigen::Vector3d& v : l.points_m) {
      foxglove::Point3& q = *p.add_points();
      q.set_x(v.x());
      q.set_y(v.y());
      q.set_z(v.z());
    }
    set_color(*p.mutable_color(), l.color);
  }
  for (const SceneText& t : scene.texts) {
    foxglove::TextPrimitive& p = *entity.add_texts();
    set_pose(*p.mutable_pose(), t.position_m, Eigen::Quaterniond::Identity());
    p.set_billboard(true);
    p.set_font_size(14.0);
    p.set_scale_invariant(true);
    set_color(*p.mutable_color(), t.color);
    p.set_text(t.text);
  }
}

}  // namespace

MessageBytes serialised(const google::protobuf::MessageLite& m) {
  MessageBytes bytes(m.ByteSizeLong());
  m.SerializeToArray(bytes.data(), static_cast<int>(bytes.size()));
  return bytes;
}

MessageSchema schema_of(const google::protobuf::Descriptor* type) {
  return {std::string(type->full_name()), descriptor_set_of(type)};
}

MessageSchema schema_of(FoxgloveType type) {
  switch (type) {
    case FoxgloveType::compressed_image:
      return schema_of(foxglove::CompressedImage::descriptor());
    case FoxgloveType::raw_image:
      return schema_of(foxglove::RawImage::descriptor());
    case FoxgloveType::point_cloud:
      return schema_of(foxglove::PointCloud::descriptor());
    case FoxgloveType::scene_update:
      return schema_of(foxglove::SceneUpdate::descriptor());
    case FoxgloveType::frame_transforms:
      return schema_of(foxglove::FrameTransforms::descriptor());
    case FoxgloveType::pose_in_frame:
      return schema_of(foxglove::PoseInFrame::descriptor());
    case FoxgloveType::camera_calibration:
      return schema_of(foxglove::CameraCalibration::descriptor());
    case FoxgloveType::image_annotations:
      return schema_of(foxglove::ImageAnnotations::descriptor());
  }
  throw Error(ErrorCode::invalid_argument, "no such Foxglove type");
}

MessageBytes compressed_image_message(std::int64_t stamp_ns, const std::string& frame_id,
                                      std::span<const std::uint8_t> data, const std::string& format) {
  foxglove::CompressedImage m;
  set_time(*m.mutable_timestamp(), stamp_ns);
  m.set_frame_id(frame_id);
  m.set_data(data.data(), data.size());
  m.set_format(format);
  return serialised(m);
}

MessageBytes depth_image_message(std::int64_t stamp_ns, const std::string& frame_id, const cv::Mat& depth) {
  if (depth.type() != CV_16UC1) throw Error(ErrorCode::invalid_argument, "a depth image is CV_16UC1");
  foxglove::RawImage m;
  set_time(*m.mutable_timestamp(), stamp_ns);
  m.set_frame_id(frame_id);
  m.set_width(static_cast<std::uint32_t>(depth.cols));
  m.set_height(static_cast<std::uint32_t>(depth.rows));
  m.set_encoding("16UC1");
  m.set_step(static_cast<std::uint32_t>(depth.cols * 2));
  const cv::Mat pixels = depth.isContinuous() ? depth : depth.clone();
  m.set_data(pixels.data, pixels.total() * pixels.elemSize());
  return serialised(m);
}

MessageBytes pose_message(std::int64_t stamp_ns, const std::string& frame_id, const Eigen::Vector3d& position_m,
                          const Eigen::Quaterniond& orientation) {
  foxglove::PoseInFrame m;
  set_time(*m.mutable_timestamp(), stamp_ns);
  m.set_frame_id(frame_id);
  set_pose(*m.mutable_pose(), position_m, orientation);
  return serialised(m);
}

MessageBytes camera_calibration_message(std::int64_t stamp_ns, const std::string& frame_id, const CameraIntrinsics& k) {
  foxglove::CameraCalibration m;
  set_time(*m.mutable_timestamp(), stamp_ns);
  m.set_frame_id(frame_id);
  m.set_width(static_cast<std::uint32_t>(k.width_px));
  m.set_height(static_cast<std::uint32_t>(k.height_px));
  m.set_distortion_model("plumb_bob");
  for (double c : k.coeffs) m.add_d(k.distortion == Distortion::none ? 0.0 : c);
  for (double v : {k.fx_px, 0.0, k.cx_px, 0.0, k.fy_px, k.cy_px, 0.0, 0.0, 1.0}) m.add_k(v);
  for (double v : {1.0, 0.0, 0.0, 0.0, 1.0, 0.0, 0.0, 0.0, 1.0}) m.add_r(v);
  for (double v : {k.fx_px, 0.0, k.cx_px, 0.0, 0.0, k.fy_px, k.cy_px, 0.0, 0.0, 0.0, 1.0, 0.0}) m.add_p(v);
  return serialised(m);
}

MessageBytes point_cloud_message(std::int64_t stamp_ns, const std::string& frame_id, const PointCloud& cloud) {
  constexpr std::uint32_t kStride = 16;
  foxglove::PointCloud m;
  set_time(*m.mutable_timestamp(), stamp_ns);
  m.set_frame_id(frame_id);
  set_pose(*m.mutable_pose(), Eigen::Vector3d::Zero(), Eigen::Quaterniond::Identity());
  m.set_point_stride(kStride);
  using Type = foxglove::PackedElementField;
  for (auto f : {field("x", 0, Type::FLOAT32), field("y", 4, Type::FLOAT32), field("z", 8, Type::FLOAT32),
                 field("red", 12, Type::UINT8), field("green", 13, Type::UINT8), field("blue", 14, Type::UINT8),
                 field("alpha", 15, Type::UINT8)}) {
    *m.add_fields() = f;
  }
  std::string& data = *m.mutable_data();
  data.resize(cloud.size() * kStride);
  for (std::size_t i = 0; i < cloud.size(); ++i) {
    char* point = data.data() + i * kStride;
    const Eigen::Vector3f xyz = cloud.points_m[i].cast<float>();
    std::memcpy(point, xyz.data(), 12);  // little-endian hosts: as stored
    const Eigen::Vector3f rgb = cloud.has_colors() ? cloud.colors_rgb[i] : Eigen::Vector3f::Constant(0.6f);
    const std::uint8_t rgba[4] = {byte_of(rgb.x()), byte_of(rgb.y()), byte_of(rgb.z()), 255};
    std::memcpy(point + 12, rgba, 4);
  }
  return serialised(m);
}

MessageBytes scene_update_message(std::int64_t stamp_ns, const Scene& scene) {
  foxglove::SceneUpdate m;
  foxglove::SceneEntity& entity = *m.add_entities();
  set_time(*entity.mutable_timestamp(), stamp_ns);
  entity.set_frame_id(scene.frame_id);
  entity.set_id(scene.entity_id);
  add_primitives(entity, scene);
  return serialised(m);
}

MessageBytes frame_transforms_message(std::int64_t stamp_ns, const std::vector<NamedTransform>& transforms) {
  foxglove::FrameTransforms m;
  for (const NamedTransform& t : transforms) {
    foxglove::FrameTransform& f = *m.add_transforms();
    set_time(*f.mutable_timestamp(), stamp_ns);
    f.set_parent_frame_id(t.parent_frame);
    f.set_child_frame_id(t.child_frame);
    set_vector(*f.mutable_translation(), t.translation_m);
    set_quaternion(*f.mutable_rotation(), t.rotation);
  }
  return serialised(m);
}

namespace {

void set_point(foxglove::Point2& out, const ImagePoint& p) {
  out.set_x(p.x_px);
  out.set_y(p.y_px);
}

}  // namespace

MessageBytes image_annotations_message(std::int64_t stamp_ns, const ImageMarks& marks) {
  foxglove::ImageAnnotations m;
  for (const ImageCircle& c : marks.circles) {
    foxglove::CircleAnnotation& a = *m.add_circles();
    set_time(*a.mutable_timestamp(), stamp_ns);
    set_point(*a.mutable_position(), c.centre);
    a.set_diameter(c.diameter_px);
    a.set_thickness(c.thickness_px);
    set_color(*a.mutable_outline_color(), c.color);
    set_color(*a.mutable_fill_color(), {0.0, 0.0, 0.0, 0.0});
  }
  for (const ImagePolyline& l : marks.lines) {
    foxglove::PointsAnnotation& a = *m.add_points();
    set_time(*a.mutable_timestamp(), stamp_ns);
    a.set_type(l.closed ? foxglove::PointsAnnotation::LINE_LOOP : foxglove::PointsAnnotation::LINE_STRIP);
    for (const ImagePoint& p : l.points) set_point(*a.add_points(), p);
    set_color(*a.mutable_outline_color(), l.color);
    a.set_thickness(l.thickness_px);
  }
  for (const ImageText& t : marks.texts) {
    foxglove::TextAnnotation& a = *m.add_texts();
    set_time(*a.mutable_timestamp(), stamp_ns);
    set_point(*a.mutable_position(), t.position);
    a.set_text(t.text);
    a.set_font_size(t.font_size_px);
    set_color(*a.mutable_text_color(), t.color);
    set_color(*a.mutable_background_color(), t.background);
  }
  return serialised(m);
}

}  // namespace swoop
