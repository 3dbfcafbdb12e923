#pragma once
// Where the object's centre is, from its visible surface alone. The centroid
// of the visible surface (the paper's estimate) lies on the camera's side of
// the true centre: by pi/4 of the radius for a cylinder seen from the side,
// 2/3 of it for a sphere; the paper's teddy bear is off by 6.2 cm along the
// view. The round-section estimate assumes only that the cross-section normal
// to the object's axis is round: the visible half-width gives the radius, and
// each visible point votes for the depth of the axis behind it; the median
// vote places the centre. No object model, no learned prior.

#include <optional>

#include "cloud/point_cloud.h"
#include "core/enum_names.h"

namespace swoop {

enum class TargetEstimator { visible_centroid, round_section };
inline constexpr EnumNames<TargetEstimator, 2> kTargetEstimatorNames{
    {{{TargetEstimator::visible_centroid, "visible_centroid"}, {TargetEstimator::round_section, "round_section"}}},
    "target estimator"};

struct RoundSectionFit {
  Eigen::Vector3d centre_m;  // same frame as the cloud
  double radius_m = 0.0;
  std::size_t voters = 0;
};

// cloud: the visible surface in the camera frame (camera at the origin); axis: the object's axis direction
// (for standing objects, the vertical) in the same frame. Nothing for fewer than 10 points, a radius under
// 5 mm, or a view along the axis.
std::optional<RoundSectionFit> fit_round_section(const PointCloud& cloud, const Eigen::Vector3d& axis);

}  // namespace swoop
