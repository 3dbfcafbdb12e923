#pragma once
// Point cloud files (PCD, PLY, XYZ: pcd_file.h, ply_file.h), each failure a
// swoop::Error naming the file.

#include <string>

#include "cloud/point_cloud.h"

namespace swoop {

// Non-finite points are dropped. `flip_axes` undoes the original code's habit
// of saving clouds with every axis negated (its files have z < 0).
PointCloud read_point_cloud(const std::string& path, bool flip_axes = false);
void write_point_cloud(const std::string& path, const PointCloud& cloud);  // format from the extension

}  // namespace swoop
