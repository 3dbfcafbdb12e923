#include "segmentation/cluster_scoring.h"

#include <algorithm>
#include <cmath>

namespace swoop {

bool holds_up_a_surface(const Cluster& c, const std::vector<Plane>& planes, double threshold_m) {
  for (std::size_t i = 1; i < planes.size(); ++i) {
    if (!planes[i].raised) continue;
    const double surface_height_m = planes.front().offset_m - planes[i].offset_m;
    const double top_m = c.hi.z() + planes.front().offset_m;
    const double width_m = (c.hi - c.lo).head<2>().maxCoeff();
    if (std::abs(top_m - surface_height_m) < 3 * threshold_m && width_m > 0.8 * planes[i].radius_m) return true;
  }
  return false;
}

Eigen::Vector3d robust_extents(std::vector<Eigen::Vector3f> points) {
  Eigen::Vector3d extents = Eigen::Vector3d::Zero();
  if (points.size() < 2) return extents;
  const auto lo = static_cast<std::ptrdiff_t>(points.size() / 20),
             hi = static_cast<std::ptrdiff_t>(points.size() * 19 / 20);
  for (int axis = 0; axis < 3; ++axis) {
    const auto by_axis = [axis](const Eigen::Vector3f& a, const Eigen::Vector3f& b) { return a[axis] < b[axis]; };
    std::nth_element(points.begin(), points.begin() + lo, points.end(), by_axis);
    const float low = points[static_cast<std::size_t>(lo)][axis];
    std::nth_element(points.begin(), points.begin() + hi, points.end(), by_axis);
    extents[axis] = (points[static_cast<std::size_t>(hi)][axis] - low) / 0.9;
  }
  std::sort(extents.data(), extents.data() + 3);
  return extents;
}

double size_match(double measured_m, double expected_m) {
  const double misfit = std::log(measured_m / expected_m) / 0.2;
  return std::exp(-0.5 * misfit * misfit);
}

std::string size_class(double extent_m) {
  if (extent_m < 0.12) return "small_object";
  if (extent_m < 0.3) return "object";
  return "large_object";
}

std::optional<Instance> instance_of(Cluster& cl, const std::vector<Plane>& planes, cv::Size image,
                                    const GeometricSegmenterConfig& config) {
  if (cl.pixels < config.min_pixels) return std::nullopt;
  const bool on_border = cl.min_u == 0 || cl.min_v == 0 || cl.max_u == image.width - 1 || cl.max_v == image.height - 1;
  if (config.drop_border_clusters && on_border) return std::nullopt;
  if (holds_up_a_surface(cl, planes, config.plane_threshold_m)) return std::nullopt;
  Eigen::Vector3d extent = cl.hi - cl.lo;
  std::sort(extent.data(), extent.data() + 3);
  if (extent[2] < config.min_extent_m || extent[2] > config.max_extent_m) return std::nullopt;
  Instance inst;
  inst.class_name = size_class(extent[2]);
  inst.class_id = 0;
  inst.box_px = cl.box();
  const double fill = static_cast<double>(cl.pixels) / inst.box_px.area();
  double prior = 1.0;
  if (config.expected_length_m > 0.0 || config.expected_width_m > 0.0) {
    const Eigen::Vector3d robust = robust_extents(std::move(cl.point_samples));
    if (config.expected_length_m > 0.0) prior *= size_match(robust[2], config.expected_length_m);
    if (config.expected_width_m > 0.0) prior *= size_match(robust[1], config.expected_width_m);
  }
  inst.score = static_cast<float>(std::min(1.0, fill * prior));
  if (!cl.depth_samples.empty()) {
    auto mid = cl.depth_samples.begin() + static_cast<std::ptrdiff_t>(cl.depth_samples.size() / 2);
    std::nth_element(cl.depth_samples.begin(), mid, cl.depth_samples.end());
    inst.median_depth_m = *mid;
  }
  if (!planes.empty()) inst.support_up_camera = planes.front().normal;
  return inst;
}

}  // namespace swoop
