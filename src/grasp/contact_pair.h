#pragma once
// Where a two-finger (Fin Ray) gripper touches the object: a pair of candidate points.

#include <optional>
#include <string>

#include "cloud/principal_axes.h"
#include "core/enum_names.h"

namespace swoop {

enum class ContactMethod {
  // Fingers close across the line of sight, in the slab plane: the contacts are
  // the outermost candidates left and right, points the camera really saw, and
  // the width is the object's visible width. O(N). The default.
  across_line_of_sight,
  // Fingers close along the line of sight: the front candidate (seen) and the
  // back one (from the half-turn copy). The copy pivots on the visible-surface
  // centroid, so for thick objects this width underestimates the true depth. O(N).
  along_line_of_sight,
  // The original planner's choice: over every second candidate, the pair that
  // maximises distance + (depth difference)^2, searched over all pairs. O(N^2).
  original_farthest_pair,
};
inline constexpr EnumNames<ContactMethod, 3> kContactMethodNames{
    {{{ContactMethod::across_line_of_sight, "across_line_of_sight"},
      {ContactMethod::along_line_of_sight, "along_line_of_sight"},
      {ContactMethod::original_farthest_pair, "original_farthest_pair"}}},
    "contact method"};

struct ContactPair {
  std::size_t first = 0;  // index into the cloud searched
  std::size_t second = 0;
  Eigen::Vector3d first_m = Eigen::Vector3d::Zero();
  Eigen::Vector3d second_m = Eigen::Vector3d::Zero();
  Eigen::Vector3d closing_direction = Eigen::Vector3d::UnitX();  // unit, first -> second
  double width_m = 0.0;  // finger opening needed: separation of the pair along the closing direction
};

struct ClosingAxis {
  Eigen::Vector3d center_m = Eigen::Vector3d::Zero();
  Eigen::Vector3d direction = Eigen::Vector3d::UnitX();  // unit, in the slab plane
};

// The direction the fingers close along, in the slab plane normal to the fused
// cloud's largest axis: across or along the line of sight from the camera (at
// the origin of the camera frame) to the object. Looking straight along the
// largest axis leaves no line of sight in the plane; then the fingers close
// across the narrowest extent. `fused` is in the camera frame.
ClosingAxis line_of_sight_closing_axis(const PrincipalAxes& fused, bool across);

// The candidates the camera really saw: those before `seen_count` in a cloud that is
// the seen points followed by their half-turn copy.
std::vector<std::size_t> seen_candidates(const std::vector<std::size_t>& candidates, std::size_t seen_count);

// The first and last candidates along the closing direction; nullopt when
// fewer than two candidates are given.
std::optional<ContactPair> contacts_along_axis(const PointCloud& cloud, const std::vector<std::size_t>& candidates,
                                               const ClosingAxis& axis);

// nullopt when fewer than two candidates remain after taking every second one.
std::optional<ContactPair> contacts_original_farthest_pair(const PointCloud& cloud,
                                                           const std::vector<std::size_t>& candidates);

}  // namespace swoop
