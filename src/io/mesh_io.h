#pragma once
// Triangle meshes from PLY or OBJ files, for the simulator.

#include <Eigen/Core>
#include <string>
#include <vector>

namespace swoop {

struct MeshData {
  std::vector<Eigen::Vector3d> vertices;  // metres, the file's frame
  std::vector<Eigen::Vector3i> triangles;
};

// Throws swoop::Error: file_not_found, unsupported_format (not a PLY or OBJ mesh, or no triangles).
MeshData read_triangle_mesh(const std::string& path);

}  // namespace swoop
