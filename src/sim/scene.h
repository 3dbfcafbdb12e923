#pragma once
// What the simulated camera sees: a floor and solid objects, each object a
// union of primitives with a colour, a COCO class name, and its ground truth
// (the centre of its volume and its width), built from a few named kinds or
// a mesh file.

#include <memory>
#include <opencv2/core.hpp>
#include <string>
#include <vector>

#include "geometry/frames.h"
#include "sim/shapes.h"

namespace swoop {

struct SceneObject {
  std::string class_name;  // COCO name: "bottle", "teddy bear", "cup", ...
  cv::Vec3b color_bgr{128, 128, 128};
  std::vector<std::shared_ptr<const Shape>> parts;  // a union of solids
  Position<WorldFrame> centre_world;                // centre of the volume: the localisation truth
  Eigen::AlignedBox3d bounds;                       // of the union, world frame

  std::optional<SurfaceHit> intersect(const Ray& ray) const;
  bool contains(const Eigen::Vector3d& p_world) const;
};

struct Scene {
  bool floor = true;  // the plane z = 0, a 10 cm checkerboard
  std::vector<SceneObject> objects;
};

// Finishes an object from its parts: bounds, and the volume centroid by seeded Monte-Carlo sampling
// (`samples` points in the bounds; 1 mm or better for the objects here).
SceneObject make_object(std::string class_name, cv::Vec3b color_bgr, std::vector<std::shared_ptr<const Shape>> parts,
                        int samples = 200000);

// Objects stand on a surface of height `base_z_m` (0: the floor) with their vertical axis at `base_xy`.
struct BottleShape {
  double body_radius_m = 0.035, body_height_m = 0.15;
  double shoulder_height_m = 0.04, neck_radius_m = 0.013, neck_height_m = 0.03;
};
SceneObject make_bottle(const Eigen::Vector2d& base_xy, double base_z_m, const BottleShape& shape = {});
// An asymmetric union of ellipsoids (body, head, muzzle, ears, arms, legs), about 25 cm tall and 20 cm thick,
// facing world -x (towards a camera on the far side of -x) turned by yaw_rad.
SceneObject make_teddy(const Eigen::Vector2d& base_xy, double base_z_m, double yaw_rad = 0.0);
SceneObject make_cup(const Eigen::Vector2d& base_xy, double base_z_m);
SceneObject make_box(const Eigen::Vector2d& base_xy, double base_z_m, const Eigen::Vector3d& size_m, double yaw_rad);
// A table-like stand: its top at `height_m`.
SceneObject make_stand(const Eigen::Vector2d& centre_xy, double height_m, double side_m = 0.4);
// A closed mesh (PLY or OBJ), scaled by `scale`, its lowest point put on the surface at base_xy. Its centre is
// the mesh's volume centroid. Throws swoop::Error(file_not_found / unsupported_format).
SceneObject make_mesh_object(const std::string& path, const std::string& class_name, const Eigen::Vector2d& base_xy,
                             double base_z_m, double scale = 1.0);

}  // namespace swoop
