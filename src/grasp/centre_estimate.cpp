#include "grasp/centre_estimate.h"

#include <Eigen/Geometry>
#include <cmath>

#include "core/statistics.h"

namespace swoop {

std::optional<RoundSectionFit> fit_round_section(const PointCloud& cloud, const Eigen::Vector3d& axis_in) {
  constexpr std::size_t kMinPoints = 10;
  constexpr double kMinRadius = 0.005;
  constexpr double kVotingShare = 0.8;  // near the silhouette the vote's square root amplifies noise
  if (cloud.size() < kMinPoints) return std::nullopt;
  const Eigen::Vector3d axis = axis_in.normalized();
  const Eigen::Vector3d c = centroid(cloud);
  Eigen::Vector3d view = c - c.dot(axis) * axis;  // camera -> object, normal to the axis
  if (view.norm() < 1e-6) return std::nullopt;
  view.normalize();
  const Eigen::Vector3d lateral = axis.cross(view);

  std::vector<double> across;
  across.reserve(cloud.size());
  for (const Eigen::Vector3d& p : cloud.points_m) across.push_back((p - c).dot(lateral));
  const double low = quantile(across, 0.02), high = quantile(across, 0.98);
  const double radius = (high - low) / 2, middle = (high + low) / 2;
  if (radius < kMinRadius) return std::nullopt;

  std::vector<double> votes;
  for (std::size_t i = 0; i < cloud.size(); ++i) {
    const double offset = across[i] - middle;
    if (std::abs(offset) > kVotingShare * radius) continue;
    const double depth = (cloud.points_m[i] - c).dot(view);
    votes.push_back(depth + std::sqrt(radius * radius - offset * offset));
  }
  if (votes.size() < kMinPoints / 2) return std::nullopt;
  return RoundSectionFit{c + median(votes) * view + middle * lateral, radius, votes.size()};
}

}  // namespace swoop
