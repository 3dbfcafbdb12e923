#include "io/mesh_io.h"

#include <open3d/geometry/TriangleMesh.h>
#include <open3d/io/TriangleMeshIO.h>
#include <open3d/utility/Logging.h>

#include <filesystem>

#include "core/error.h"

namespace swoop {

MeshData read_triangle_mesh(const std::string& path) {
  if (!std::filesystem::exists(path)) throw Error(ErrorCode::file_not_found, path + ": no such mesh file");
  open3d::utility::SetVerbosityLevel(open3d::utility::VerbosityLevel::Error);
  open3d::geometry::TriangleMesh mesh;
  if (!open3d::io::ReadTriangleMesh(path, mesh) || mesh.triangles_.empty()) {
    throw Error(ErrorCode::unsupported_format, path + ": not a triangle mesh (PLY or OBJ) with faces");
  }
  MeshData out;
  out.vertices = mesh.vertices_;
  out.triangles = mesh.triangles_;
  for (const Eigen::Vector3i& t : out.triangles) {
    if (t.minCoeff() < 0 || static_cast<std::size_t>(t.maxCoeff()) >= out.vertices.size()) {
      throw Error(ErrorCode::unsupported_format, path + ": a face names a vertex the file does not have");
    }
  }
  return out;
}

}  // namespace swoop
