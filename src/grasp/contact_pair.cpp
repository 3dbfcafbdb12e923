#include "grasp/contact_pair.h"

#include <Eigen/Geometry>
#include <limits>
#include <stdexcept>

#include "core/enum_names.h"

namespace swoop {

namespace {

ContactPair make_pair(const PointCloud& cloud, std::size_t first, std::size_t second) {
  ContactPair pair;
  pair.first = first;
  pair.second = second;
  pair.first_m = cloud.points_m[first];
  pair.second_m = cloud.points_m[second];
  const Eigen::Vector3d d = pair.second_m - pair.first_m;
  pair.width_m = d.norm();
  if (pair.width_m > 0.0) pair.closing_direction = d / pair.width_m;
  return pair;
}

}  // namespace

ClosingAxis line_of_sight_closing_axis(const PrincipalAxes& fused, bool across) {
  const Eigen::Vector3d normal = fused.largest_axis();
  const Eigen::Vector3d sight = fused.centroid_m.normalized();
  Eigen::Vector3d along = sight - sight.dot(normal) * normal;
  if (along.norm() < 1e-3) {
    return {fused.centroid_m, fused.axes.col(2)};
  }
  along.normalize();
  return {fused.centroid_m, across ? Eigen::Vector3d(normal.cross(along).normalized()) : along};
}

std::vector<std::size_t> seen_candidates(const std::vector<std::size_t>& candidates, std::size_t seen_count) {
  std::vector<std::size_t> seen;
  for (std::size_t i : candidates) {
    if (i < seen_count) seen.push_back(i);
  }
  return seen;
}

std::optional<ContactPair> contacts_along_axis(const PointCloud& cloud, const std::vector<std::size_t>& candidates,
                                               const ClosingAxis& axis) {
  if (candidates.size() < 2) return std::nullopt;
  double t_min = std::numeric_limits<double>::infinity(), t_max = -t_min;
  std::size_t first = 0, second = 0;
  for (std::size_t i : candidates) {
    const double t = (cloud.points_m[i] - axis.center_m).dot(axis.direction);
    if (t < t_min) t_min = t, first = i;
    if (t > t_max) t_max = t, second = i;
  }
  if (first == second) return std::nullopt;
  ContactPair pair = make_pair(cloud, first, second);
  pair.closing_direction = axis.direction;
  pair.width_m = t_max - t_min;
  return pair;
}

std::optional<ContactPair> contacts_original_farthest_pair(const PointCloud& cloud,
                                                           const std::vector<std::size_t>& candidates) {
  // The original thinned the candidates with uniform_down_sample(2) first.
  std::vector<std::size_t> thinned;
  for (std::size_t k = 0; k < candidates.size(); k += 2) thinned.push_back(candidates[k]);
  if (thinned.size() < 2) return std::nullopt;
  double best = -std::numeric_limits<double>::infinity();
  std::size_t best_i = 0, best_j = 0;
  for (std::size_t a = 0; a < thinned.size(); ++a) {
    const Eigen::Vector3d& p = cloud.points_m[thinned[a]];
    for (std::size_t b = a + 1; b < thinned.size(); ++b) {
      const Eigen::Vector3d& q = cloud.points_m[thinned[b]];
      const double dz = p.z() - q.z();
      const double score = (p - q).norm() + dz * dz;
      if (score > best) best = score, best_i = thinned[a], best_j = thinned[b];
    }
  }
  return make_pair(cloud, best_i, best_j);
}

}  // namespace swoop
