#include "io/cloud_io.h"

#include <open3d/geometry/PointCloud.h>
#include <open3d/io/PointCloudIO.h>
#include <open3d/utility/Logging.h>

#include <filesystem>

#include "core/error.h"

namespace swoop {

namespace {

// Open3D reports failures on stdout, where `swoop plan` writes its JSON.
void quiet_open3d() { open3d::utility::SetVerbosityLevel(open3d::utility::VerbosityLevel::Error); }

}  // namespace

PointCloud read_point_cloud(const std::string& path, bool flip_axes) {
  if (!std::filesystem::exists(path)) throw Error(ErrorCode::file_not_found, path + ": no such file");
  quiet_open3d();
  open3d::geometry::PointCloud o3d;
  bool ok = false;
  try {
    ok = open3d::io::ReadPointCloud(path, o3d, {"auto", true, true, false});
  } catch (const std::exception&) {
    ok = false;
  }
  if (!ok) throw Error(ErrorCode::unreadable_file, path + ": not a readable point cloud (PCD, PLY, XYZ, PTS)");
  if (o3d.points_.empty()) throw Error(ErrorCode::unreadable_file, path + ": holds no finite points");
  PointCloud cloud;
  const double sign = flip_axes ? -1.0 : 1.0;
  cloud.points_m.reserve(o3d.points_.size());
  for (const auto& p : o3d.points_) cloud.points_m.push_back(sign * p);
  cloud.colors_rgb.reserve(o3d.colors_.size());
  for (const auto& c : o3d.colors_) cloud.colors_rgb.push_back(c.cast<float>());
  return cloud;
}

void write_point_cloud(const std::string& path, const PointCloud& cloud) {
  quiet_open3d();
  open3d::geometry::PointCloud o3d;
  o3d.points_ = cloud.points_m;
  o3d.colors_.reserve(cloud.colors_rgb.size());
  for (const auto& c : cloud.colors_rgb) o3d.colors_.push_back(c.cast<double>());
  bool ok = false;
  try {
    ok = open3d::io::WritePointCloud(path, o3d);
  } catch (const std::exception&) {
    ok = false;
  }
  if (!ok)
    throw Error(ErrorCode::unreadable_file, path + ": cannot write point cloud (check the folder and extension)");
}

}  // namespace swoop
