#pragma once
// Solid primitives in the world frame for the ray-cast renderer (Open3D's
// RaycastingScene returns no hits in Debian's build): each answers the first
// hit of a ray and whether a point is inside (for volume centroids).

#include <Eigen/Geometry>
#include <optional>
#include <vector>

namespace swoop {

struct Ray {
  Eigen::Vector3d origin;
  Eigen::Vector3d direction;  // need not be unit: t is measured in its lengths
};

struct SurfaceHit {
  double t = 0.0;
  Eigen::Vector3d normal = Eigen::Vector3d::UnitZ();  // unit, world frame
};

class Shape {
 public:
  virtual ~Shape() = default;
  virtual std::optional<SurfaceHit> intersect(const Ray& ray) const = 0;  // nearest hit with t > 0
  virtual bool contains(const Eigen::Vector3d& p_world) const = 0;
  virtual Eigen::AlignedBox3d bounds() const = 0;
};

// Vertical solid of revolution between heights z0 and z1 whose radius goes linearly from r0 to r1 (a cylinder
// when equal, a cone frustum otherwise), with flat caps.
class Frustum : public Shape {
 public:
  Frustum(const Eigen::Vector2d& axis_xy, double z0_m, double z1_m, double r0_m, double r1_m);
  std::optional<SurfaceHit> intersect(const Ray& ray) const override;
  bool contains(const Eigen::Vector3d& p) const override;
  Eigen::AlignedBox3d bounds() const override;

 private:
  double radius_at(double z) const { return r0_ + (r1_ - r0_) * (z - z0_) / (z1_ - z0_); }
  Eigen::Vector2d axis_;
  double z0_, z1_, r0_, r1_;
};

// An ellipsoid with semi-axes along its own axes, turned by `rotation` (world from ellipsoid).
class Ellipsoid : public Shape {
 public:
  Ellipsoid(const Eigen::Vector3d& centre_m, const Eigen::Vector3d& semi_axes_m,
            const Eigen::Matrix3d& rotation = Eigen::Matrix3d::Identity());
  std::optional<SurfaceHit> intersect(const Ray& ray) const override;
  bool contains(const Eigen::Vector3d& p) const override;
  Eigen::AlignedBox3d bounds() const override;

 private:
  Eigen::Vector3d centre_, semi_;
  Eigen::Matrix3d rotation_;
};

// A box of the given size, centred, turned about the vertical by yaw.
class Box : public Shape {
 public:
  Box(const Eigen::Vector3d& centre_m, const Eigen::Vector3d& size_m, double yaw_rad = 0.0);
  std::optional<SurfaceHit> intersect(const Ray& ray) const override;
  bool contains(const Eigen::Vector3d& p) const override;
  Eigen::AlignedBox3d bounds() const override;

 private:
  Eigen::Vector3d centre_, half_;
  Eigen::Matrix3d rotation_;
};

// A closed triangle mesh (PLY/OBJ read through Open3D), already placed in the world.
class TriangleMesh : public Shape {
 public:
  TriangleMesh(std::vector<Eigen::Vector3d> vertices, std::vector<Eigen::Vector3i> triangles);
  std::optional<SurfaceHit> intersect(const Ray& ray) const override;
  bool contains(const Eigen::Vector3d& p) const override;  // ray parity
  Eigen::AlignedBox3d bounds() const override { return bounds_; }
  Eigen::Vector3d volume_centroid() const;  // signed tetrahedra; for a closed, consistently wound mesh

 private:
  std::vector<Eigen::Vector3d> vertices_;
  std::vector<Eigen::Vector3i> triangles_;
  Eigen::AlignedBox3d bounds_;
};

// The ray's entry and exit parameters through a box, if it meets it in front of the origin.
std::optional<std::pair<double, double>> slab_interval(const Ray& ray, const Eigen::AlignedBox3d& box);

}  // namespace swoop
