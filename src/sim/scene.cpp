#include "sim/scene.h"

#include <filesystem>
#include <random>

#include "core/error.h"
#include "io/mesh_io.h"

namespace swoop {

namespace {

using ShapePtr = std::shared_ptr<const Shape>;

Eigen::Matrix3d yaw_rotation(double yaw_rad) {
  return Eigen::AngleAxisd(yaw_rad, Eigen::Vector3d::UnitZ()).toRotationMatrix();
}

}  // namespace

std::optional<SurfaceHit> SceneObject::intersect(const Ray& ray) const {
  if (!slab_interval(ray, bounds)) return std::nullopt;
  std::optional<SurfaceHit> best;
  for (const ShapePtr& part : parts) {
    const auto hit = part->intersect(ray);
    if (hit && (!best || hit->t < best->t)) best = hit;
  }
  return best;
}

bool SceneObject::contains(const Eigen::Vector3d& p) const {
  for (const ShapePtr& part : parts) {
    if (part->contains(p)) return true;
  }
  return false;
}

SceneObject make_object(std::string class_name, cv::Vec3b color_bgr, std::vector<ShapePtr> parts, int samples) {
  SceneObject object;
  object.class_name = std::move(class_name);
  object.color_bgr = color_bgr;
  object.parts = std::move(parts);
  for (const ShapePtr& part : object.parts) object.bounds.extend(part->bounds());
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  Eigen::Vector3d sum = Eigen::Vector3d::Zero();
  int inside = 0;
  for (int i = 0; i < samples; ++i) {
    const Eigen::Vector3d p =
        object.bounds.min() + Eigen::Vector3d(unit(rng), unit(rng), unit(rng)).cwiseProduct(object.bounds.sizes());
    if (object.contains(p)) {
      sum += p;
      ++inside;
    }
  }
  object.centre_world = {inside ? Eigen::Vector3d(sum / inside) : object.bounds.center()};
  return object;
}

SceneObject make_bottle(const Eigen::Vector2d& xy, double z, const BottleShape& s) {
  const double shoulder = z + s.body_height_m, neck = shoulder + s.shoulder_height_m;
  return make_object("bottle", {60, 170, 40},
                     {std::make_shared<Frustum>(xy, z, shoulder, s.body_radius_m, s.body_radius_m),
                      std::make_shared<Frustum>(xy, shoulder, neck, s.body_radius_m, s.neck_radius_m),
                      std::make_shared<Frustum>(xy, neck, neck + s.neck_height_m, s.neck_radius_m, s.neck_radius_m)});
}

SceneObject make_teddy(const Eigen::Vector2d& xy, double z, double yaw_rad) {
  const Eigen::Matrix3d r = yaw_rotation(yaw_rad);
  const Eigen::Vector3d base(xy.x(), xy.y(), z);
  // Local frame: -x is the bear's front, +z up; parts as (centre, semi-axes).
  const std::vector<std::pair<Eigen::Vector3d, Eigen::Vector3d>> parts = {
      {{0.0, 0.0, 0.095}, {0.085, 0.080, 0.090}},     // body
      {{-0.005, 0.0, 0.205}, {0.060, 0.065, 0.058}},  // head
      {{-0.060, 0.0, 0.195}, {0.025, 0.028, 0.022}},  // muzzle
      {{0.0, 0.050, 0.258}, {0.015, 0.022, 0.020}},   // ears
      {{0.0, -0.050, 0.258}, {0.015, 0.022, 0.020}},
      {{-0.040, 0.085, 0.120}, {0.030, 0.028, 0.060}},   // left arm, hanging
      {{-0.055, -0.080, 0.150}, {0.055, 0.028, 0.028}},  // right arm, raised forward
      {{-0.080, 0.045, 0.030}, {0.070, 0.035, 0.030}},   // legs, sitting
      {{-0.080, -0.045, 0.030}, {0.070, 0.035, 0.030}},
  };
  std::vector<ShapePtr> shapes;
  for (const auto& [centre, semi] : parts) shapes.push_back(std::make_shared<Ellipsoid>(base + r * centre, semi, r));
  return make_object("teddy bear", {40, 90, 150}, std::move(shapes));
}

SceneObject make_cup(const Eigen::Vector2d& xy, double z) {
  return make_object(
      "cup", {200, 200, 210},
      {std::make_shared<Frustum>(xy, z, z + 0.095, 0.033, 0.040),
       std::make_shared<Box>(Eigen::Vector3d(xy.x(), xy.y() + 0.048, z + 0.05), Eigen::Vector3d(0.012, 0.02, 0.05))});
}

SceneObject make_box(const Eigen::Vector2d& xy, double z, const Eigen::Vector3d& size_m, double yaw_rad) {
  return make_object("box", {30, 60, 200},
                     {std::make_shared<Box>(Eigen::Vector3d(xy.x(), xy.y(), z + size_m.z() / 2), size_m, yaw_rad)});
}

SceneObject make_stand(const Eigen::Vector2d& xy, double height_m, double side_m) {
  return make_object(
      "dining table", {70, 100, 120},
      {std::make_shared<Box>(Eigen::Vector3d(xy.x(), xy.y(), height_m / 2), Eigen::Vector3d(side_m, side_m, height_m))},
      2000);
}

SceneObject make_mesh_object(const std::string& path, const std::string& class_name, const Eigen::Vector2d& xy,
                             double z, double scale) {
  MeshData mesh = read_triangle_mesh(path);
  Eigen::AlignedBox3d box;
  for (auto& v : mesh.vertices) box.extend(v *= scale);
  const Eigen::Vector3d shift(xy.x() - box.center().x(), xy.y() - box.center().y(), z - box.min().z());
  for (auto& v : mesh.vertices) v += shift;
  auto shape = std::make_shared<TriangleMesh>(std::move(mesh.vertices), std::move(mesh.triangles));
  SceneObject object = make_object(class_name, {150, 150, 150}, {shape}, 0);
  object.centre_world = {shape->volume_centroid()};
  return object;
}

}  // namespace swoop
