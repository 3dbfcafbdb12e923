#pragma once
// PCD files (PCL's format, versions 0.6 and 0.7): ascii, binary and
// binary_compressed (LZF) data; x, y, z of any numeric type and the packed
// rgb / rgba colour fields; other fields are skipped. Written as binary with
// float x y z and packed rgb, which PCL and Open3D read.

#include <string>

#include "cloud/point_cloud.h"

namespace swoop {

// Every point, non-finite ones included, with colours when the file has them. Throws swoop::Error
// (unreadable_file) naming the file and what is wrong with it.
PointCloud read_pcd(const std::string& path);
void write_pcd(const std::string& path, const PointCloud& cloud);

}  // namespace swoop
