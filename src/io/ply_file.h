#pragma once
// PLY files (ascii, binary little- and big-endian): vertices with x, y, z and
// optional red, green, blue; faces as vertex-index lists, split into triangles
// as fans. Other elements and properties are skipped. Clouds are written as
// binary little-endian, double x y z and uchar colours, as Open3D writes them.

#include <Eigen/Core>
#include <string>
#include <vector>

#include "cloud/point_cloud.h"

namespace swoop {

struct PlyContents {
  PointCloud vertices;                     // every vertex, colours when the file has them
  std::vector<Eigen::Vector3i> triangles;  // empty for a point cloud
};

// Throws swoop::Error(unreadable_file) naming the file and what is wrong with it.
PlyContents read_ply(const std::string& path);
void write_ply(const std::string& path, const PointCloud& cloud);

}  // namespace swoop
