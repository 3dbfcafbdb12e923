#include "grasp/centre_estimate.h"

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <numbers>

#include "core/statistics.h"

namespace swoop {

namespace {

constexpr double kSliceHeight = 0.02;  // cross-sections are fitted per 2 cm of height
constexpr double kVotingShare = 0.8;   // near the silhouette the vote's square root amplifies noise
constexpr std::size_t kMinSlicePoints = 6;
const double kArcsinePercentile = std::cos(0.05 * std::numbers::pi);

struct SectionFrame {
  Eigen::Vector3d origin, axis, view, lateral;
};

// Each point of one slice votes for the depth of the axis behind it, given the slice's radius.
void vote_in_slice(const std::vector<Eigen::Vector3d>& slice, const SectionFrame& f, std::vector<double>& votes,
                   std::vector<double>& radii) {
  if (slice.size() < kMinSlicePoints) return;
  std::vector<double> across;
  for (const Eigen::Vector3d& q : slice) across.push_back(q.dot(f.lateral));
  // The 5th and 95th percentiles ignore thin protrusions (an arm, a handle). A voxelised surface is even in
  // arc length, so its lateral positions follow the arcsine law: those percentiles lie at cos(0.05 pi) = 0.988
  // of the radius.
  const double low = quantile(across, 0.05), high = quantile(across, 0.95);
  const double radius = (high - low) / (2 * kArcsinePercentile), middle = (high + low) / 2;
  if (radius <= 0.0) return;
  radii.push_back(radius);
  for (std::size_t i = 0; i < slice.size(); ++i) {
    const double offset = across[i] - middle;
    if (std::abs(offset) > kVotingShare * radius) continue;
    votes.push_back(slice[i].dot(f.view) + std::sqrt(radius * radius - offset * offset));
  }
}

}  // namespace

std::optional<RoundSectionFit> fit_round_section(const PointCloud& cloud, const Eigen::Vector3d& axis_in) {
  constexpr std::size_t kMinPoints = 10;
  constexpr double kMinRadius = 0.005;
  if (cloud.size() < kMinPoints) return std::nullopt;
  SectionFrame f;
  f.axis = axis_in.normalized();
  f.origin = centroid(cloud);
  f.view = f.origin - f.origin.dot(f.axis) * f.axis;  // camera -> object, normal to the axis
  if (f.view.norm() < 1e-6) return std::nullopt;
  f.view.normalize();
  f.lateral = f.axis.cross(f.view);

  std::vector<double> heights;
  for (const Eigen::Vector3d& p : cloud.points_m) heights.push_back((p - f.origin).dot(f.axis));
  const double bottom = *std::min_element(heights.begin(), heights.end());
  std::vector<std::vector<Eigen::Vector3d>> slices;
  for (std::size_t i = 0; i < cloud.size(); ++i) {
    const auto s = static_cast<std::size_t>((heights[i] - bottom) / kSliceHeight);
    if (s >= slices.size()) slices.resize(s + 1);
    slices[s].push_back(cloud.points_m[i] - f.origin);
  }
  std::vector<double> votes, radii;
  for (const auto& slice : slices) vote_in_slice(slice, f, votes, radii);
  if (votes.size() < kMinPoints / 2 || median(radii) < kMinRadius) return std::nullopt;
  // Only the depth is corrected: across the view the centroid is already unbiased for symmetric objects, and
  // for asymmetric ones (an arm raised) closer to the volume's centre than the silhouette's middle.
  return RoundSectionFit{f.origin + median(votes) * f.view, median(radii), votes.size()};
}

}  // namespace swoop
