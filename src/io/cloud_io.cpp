#include "io/cloud_io.h"

#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "core/error.h"
#include "io/file_names.h"
#include "io/pcd_file.h"
#include "io/ply_file.h"

namespace swoop {

namespace {

// "x y z" per line, as Open3D's .xyz.
PointCloud read_xyz(const std::string& path) {
  std::ifstream in(path);
  PointCloud cloud;
  std::string line;
  while (std::getline(in, line)) {
    std::istringstream fields(line);
    Eigen::Vector3d p;
    if (fields >> p.x() >> p.y() >> p.z()) cloud.points_m.push_back(p);
  }
  return cloud;
}

PointCloud read_by_extension(const std::string& path) {
  const std::string ext = lowercase_extension(path);
  if (ext == ".pcd") return read_pcd(path);
  if (ext == ".ply") return read_ply(path).vertices;
  if (ext == ".xyz") return read_xyz(path);
  throw Error(ErrorCode::unreadable_file, path + ": not a point cloud file swoop reads (PCD, PLY, XYZ)");
}

}  // namespace

PointCloud read_point_cloud(const std::string& path, bool flip_axes) {
  if (!std::filesystem::exists(path)) throw Error(ErrorCode::file_not_found, path + ": no such file");
  const PointCloud all = read_by_extension(path);
  PointCloud cloud;
  cloud.reserve(all.size());
  const double sign = flip_axes ? -1.0 : 1.0;
  for (std::size_t i = 0; i < all.size(); ++i) {
    if (!all.points_m[i].allFinite()) continue;
    cloud.points_m.push_back(sign * all.points_m[i]);
    if (all.has_colors()) cloud.colors_rgb.push_back(all.colors_rgb[i]);
  }
  if (cloud.empty()) throw Error(ErrorCode::unreadable_file, path + ": holds no finite points");
  return cloud;
}

void write_point_cloud(const std::string& path, const PointCloud& cloud) {
  const std::string ext = lowercase_extension(path);
  if (ext == ".ply") return write_ply(path, cloud);
  if (ext == ".pcd") return write_pcd(path, cloud);
  throw Error(ErrorCode::unreadable_file, path + ": cannot write point cloud (the extension must be .ply or .pcd)");
}

}  // namespace swoop
