#include "sim/shapes.h"

#include <cmath>
#include <limits>

namespace swoop {

namespace {

constexpr double kEpsilon = 1e-9;

void keep_nearest(std::optional<SurfaceHit>& best, double t, const Eigen::Vector3d& normal) {
  if (t > kEpsilon && (!best || t < best->t)) best = SurfaceHit{t, normal.normalized()};
}

}  // namespace

std::optional<std::pair<double, double>> slab_interval(const Ray& ray, const Eigen::AlignedBox3d& box) {
  double t_near = 0.0, t_far = std::numeric_limits<double>::infinity();
  for (int i = 0; i < 3; ++i) {
    const double d = ray.direction[i];
    if (std::abs(d) < kEpsilon) {
      if (ray.origin[i] < box.min()[i] || ray.origin[i] > box.max()[i]) return std::nullopt;
      continue;
    }
    double t0 = (box.min()[i] - ray.origin[i]) / d, t1 = (box.max()[i] - ray.origin[i]) / d;
    if (t0 > t1) std::swap(t0, t1);
    t_near = std::max(t_near, t0);
    t_far = std::min(t_far, t1);
    if (t_near > t_far) return std::nullopt;
  }
  return std::make_pair(t_near, t_far);
}

Frustum::Frustum(const Eigen::Vector2d& axis_xy, double z0_m, double z1_m, double r0_m, double r1_m)
    : axis_(axis_xy), z0_(z0_m), z1_(z1_m), r0_(r0_m), r1_(r1_m) {}

std::optional<SurfaceHit> Frustum::intersect(const Ray& ray) const {
  std::optional<SurfaceHit> best;
  // Side: |p_xy - axis| = r0 + k (z - z0), k = (r1 - r0) / (z1 - z0): a quadratic in t.
  const double k = (r1_ - r0_) / (z1_ - z0_);
  const Eigen::Vector2d o = ray.origin.head<2>() - axis_;
  const Eigen::Vector2d d = ray.direction.head<2>();
  const double rz0 = r0_ + k * (ray.origin.z() - z0_);  // radius at the origin's height
  const double rdz = k * ray.direction.z();
  const double a = d.squaredNorm() - rdz * rdz;
  const double b = 2.0 * (o.dot(d) - rz0 * rdz);
  const double c = o.squaredNorm() - rz0 * rz0;
  const double disc = b * b - 4.0 * a * c;
  if (std::abs(a) > kEpsilon && disc >= 0.0) {
    for (double sign : {-1.0, 1.0}) {
      const double t = (-b + sign * std::sqrt(disc)) / (2.0 * a);
      const Eigen::Vector3d p = ray.origin + t * ray.direction;
      if (p.z() < z0_ || p.z() > z1_ || radius_at(p.z()) < 0.0) continue;
      const Eigen::Vector2d radial = p.head<2>() - axis_;
      const double r = radial.norm();
      if (r < kEpsilon) continue;
      keep_nearest(best, t, Eigen::Vector3d(radial.x() / r, radial.y() / r, -k));
    }
  }
  for (const auto& [z, r, nz] : {std::tuple{z0_, r0_, -1.0}, std::tuple{z1_, r1_, 1.0}}) {
    if (std::abs(ray.direction.z()) < kEpsilon) continue;
    const double t = (z - ray.origin.z()) / ray.direction.z();
    const Eigen::Vector3d p = ray.origin + t * ray.direction;
    if ((p.head<2>() - axis_).norm() <= r) keep_nearest(best, t, Eigen::Vector3d(0, 0, nz));
  }
  return best;
}

bool Frustum::contains(const Eigen::Vector3d& p) const {
  return p.z() >= z0_ && p.z() <= z1_ && (p.head<2>() - axis_).norm() <= radius_at(p.z());
}

Eigen::AlignedBox3d Frustum::bounds() const {
  const double r = std::max(r0_, r1_);
  return {Eigen::Vector3d(axis_.x() - r, axis_.y() - r, z0_), Eigen::Vector3d(axis_.x() + r, axis_.y() + r, z1_)};
}

Ellipsoid::Ellipsoid(const Eigen::Vector3d& centre_m, const Eigen::Vector3d& semi_axes_m,
                     const Eigen::Matrix3d& rotation)
    : centre_(centre_m), semi_(semi_axes_m), rotation_(rotation) {}

std::optional<SurfaceHit> Ellipsoid::intersect(const Ray& ray) const {
  // In the unit-sphere coordinates q = S^-1 R^T (p - c).
  const Eigen::Vector3d o = (rotation_.transpose() * (ray.origin - centre_)).cwiseQuotient(semi_);
  const Eigen::Vector3d d = (rotation_.transpose() * ray.direction).cwiseQuotient(semi_);
  const double a = d.squaredNorm(), b = 2.0 * o.dot(d), c = o.squaredNorm() - 1.0;
  const double disc = b * b - 4.0 * a * c;
  if (disc < 0.0) return std::nullopt;
  std::optional<SurfaceHit> best;
  for (double sign : {-1.0, 1.0}) {
    const double t = (-b + sign * std::sqrt(disc)) / (2.0 * a);
    const Eigen::Vector3d q = o + t * d;
    keep_nearest(best, t, rotation_ * q.cwiseQuotient(semi_));
    if (best) break;
  }
  return best;
}

bool Ellipsoid::contains(const Eigen::Vector3d& p) const {
  return (rotation_.transpose() * (p - centre_)).cwiseQuotient(semi_).squaredNorm() <= 1.0;
}

Eigen::AlignedBox3d Ellipsoid::bounds() const {
  // Half-extent along world axis i: the norm of row i of R S.
  const Eigen::Matrix3d rs = rotation_ * semi_.asDiagonal();
  const Eigen::Vector3d half(rs.row(0).norm(), rs.row(1).norm(), rs.row(2).norm());
  return {centre_ - half, centre_ + half};
}

Box::Box(const Eigen::Vector3d& centre_m, const Eigen::Vector3d& size_m, double yaw_rad)
    : centre_(centre_m), half_(size_m / 2), rotation_(Eigen::AngleAxisd(yaw_rad, Eigen::Vector3d::UnitZ())) {}

std::optional<SurfaceHit> Box::intersect(const Ray& ray) const {
  const Ray local{rotation_.transpose() * (ray.origin - centre_), rotation_.transpose() * ray.direction};
  const auto span = slab_interval(local, Eigen::AlignedBox3d(-half_, half_));
  if (!span || span->first <= kEpsilon) return std::nullopt;  // from inside or behind: not seen
  const Eigen::Vector3d p = local.origin + span->first * local.direction;
  int face = 0;
  (p.cwiseAbs().cwiseQuotient(half_)).maxCoeff(&face);
  Eigen::Vector3d normal = Eigen::Vector3d::Zero();
  normal[face] = p[face] > 0 ? 1.0 : -1.0;
  return SurfaceHit{span->first, rotation_ * normal};
}

bool Box::contains(const Eigen::Vector3d& p) const {
  return ((rotation_.transpose() * (p - centre_)).cwiseAbs() - half_).maxCoeff() <= 0.0;
}

Eigen::AlignedBox3d Box::bounds() const {
  const Eigen::Matrix3d r = rotation_.cwiseAbs();
  const Eigen::Vector3d half = r * half_;
  return {centre_ - half, centre_ + half};
}

TriangleMesh::TriangleMesh(std::vector<Eigen::Vector3d> vertices, std::vector<Eigen::Vector3i> triangles)
    : vertices_(std::move(vertices)), triangles_(std::move(triangles)) {
  for (const auto& v : vertices_) bounds_.extend(v);
}

std::optional<SurfaceHit> TriangleMesh::intersect(const Ray& ray) const {
  if (!slab_interval(ray, bounds_)) return std::nullopt;
  std::optional<SurfaceHit> best;
  for (const Eigen::Vector3i& tri : triangles_) {  // Moeller-Trumbore
    const Eigen::Vector3d& a = vertices_[tri[0]];
    const Eigen::Vector3d e1 = vertices_[tri[1]] - a, e2 = vertices_[tri[2]] - a;
    const Eigen::Vector3d h = ray.direction.cross(e2);
    const double det = e1.dot(h);
    if (std::abs(det) < 1e-14) continue;
    const Eigen::Vector3d s = ray.origin - a;
    const double u = s.dot(h) / det;
    if (u < 0.0 || u > 1.0) continue;
    const Eigen::Vector3d q = s.cross(e1);
    const double v = ray.direction.dot(q) / det;
    if (v < 0.0 || u + v > 1.0) continue;
    keep_nearest(best, e2.dot(q) / det, e1.cross(e2));
  }
  if (best && best->normal.dot(ray.direction) > 0.0) best->normal = -best->normal;
  return best;
}

bool TriangleMesh::contains(const Eigen::Vector3d& p) const {
  if (!bounds_.contains(p)) return false;
  const Ray up{p, Eigen::Vector3d(0.0123, 0.0457, 1.0)};  // off-axis: misses edges almost surely
  int crossings = 0;
  for (const Eigen::Vector3i& tri : triangles_) {
    const TriangleMesh one({vertices_[tri[0]], vertices_[tri[1]], vertices_[tri[2]]}, {{0, 1, 2}});
    crossings += one.intersect(up).has_value();
  }
  return crossings % 2 == 1;
}

Eigen::Vector3d TriangleMesh::volume_centroid() const {
  double volume = 0.0;
  Eigen::Vector3d moment = Eigen::Vector3d::Zero();
  for (const Eigen::Vector3i& tri : triangles_) {
    const Eigen::Vector3d &a = vertices_[tri[0]], &b = vertices_[tri[1]], &c = vertices_[tri[2]];
    const double v = a.dot(b.cross(c)) / 6.0;  // tetrahedron with the origin
    volume += v;
    moment += v * (a + b + c) / 4.0;
  }
  return std::abs(volume) > 1e-15 ? Eigen::Vector3d(moment / volume) : bounds_.center();
}

}  // namespace swoop
