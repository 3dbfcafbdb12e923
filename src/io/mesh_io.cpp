#include "io/mesh_io.h"

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "core/error.h"
#include "io/file_names.h"
#include "io/ply_file.h"

namespace swoop {

namespace {

// Wavefront OBJ: "v x y z" and "f a b c ..." lines (a corner may be "a/t/n"; negative indices count from the last
// vertex); faces split into triangles as fans.
MeshData read_obj(const std::string& path) {
  std::ifstream in(path);
  MeshData mesh;
  std::string line;
  while (std::getline(in, line)) {
    std::istringstream fields(line);
    std::string tag;
    fields >> tag;
    if (tag == "v") {
      Eigen::Vector3d v;
      if (fields >> v.x() >> v.y() >> v.z()) mesh.vertices.push_back(v);
    } else if (tag == "f") {
      std::vector<int> corners;
      for (std::string corner; fields >> corner;) {
        const long n = std::strtol(corner.c_str(), nullptr, 10);  // "a/t/n": the vertex index comes first
        const long index = n < 0 ? static_cast<long>(mesh.vertices.size()) + n : n - 1;
        corners.push_back(index >= 0 && index < 2147483647L ? static_cast<int>(index) : -1);  // -1: refused below
      }
      for (std::size_t k = 2; k < corners.size(); ++k)
        mesh.triangles.emplace_back(corners[0], corners[k - 1], corners[k]);
    }
  }
  return mesh;
}

MeshData read_by_extension(const std::string& path) {
  const std::string ext = lowercase_extension(path);
  if (ext == ".obj") return read_obj(path);
  if (ext != ".ply") throw Error(ErrorCode::unsupported_format, path + ": not a mesh file swoop reads (PLY, OBJ)");
  try {
    PlyContents ply = read_ply(path);
    return {std::move(ply.vertices.points_m), std::move(ply.triangles)};
  } catch (const Error& e) {
    throw Error(ErrorCode::unsupported_format, e.what());
  }
}

}  // namespace

MeshData read_triangle_mesh(const std::string& path) {
  if (!std::filesystem::exists(path)) throw Error(ErrorCode::file_not_found, path + ": no such mesh file");
  MeshData out = read_by_extension(path);
  if (out.triangles.empty()) {
    throw Error(ErrorCode::unsupported_format, path + ": not a triangle mesh (PLY or OBJ) with faces");
  }
  for (const Eigen::Vector3i& t : out.triangles) {
    if (t.minCoeff() < 0 || static_cast<std::size_t>(t.maxCoeff()) >= out.vertices.size()) {
      throw Error(ErrorCode::unsupported_format, path + ": a face names a vertex the file does not have");
    }
  }
  return out;
}

}  // namespace swoop
