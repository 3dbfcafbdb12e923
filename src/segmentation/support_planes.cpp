#include "segmentation/support_planes.h"

#include <Eigen/Eigenvalues>
#include <map>
#include <optional>
#include <random>

#include "core/label_sets.h"

namespace swoop {

namespace {

std::optional<Plane> plane_through(const Eigen::Vector3d& a, const Eigen::Vector3d& b, const Eigen::Vector3d& c) {
  const Eigen::Vector3d n = (b - a).cross(c - a);
  if (n.norm() < 1e-9) return std::nullopt;
  Plane plane{n.normalized(), 0.0};
  plane.offset_m = -plane.normal.dot(a);
  if (plane.offset_m < 0.0) {  // the camera (origin) is on the positive side
    plane.normal = -plane.normal;
    plane.offset_m = -plane.offset_m;
  }
  return plane;
}

// Least-squares plane through points (the normal is the least-variance direction).
Plane fit_plane(const std::vector<Eigen::Vector3d>& points) {
  Eigen::Vector3d mean = Eigen::Vector3d::Zero();
  for (const auto& p : points) mean += p;
  mean /= static_cast<double>(points.size());
  Eigen::Matrix3d cov = Eigen::Matrix3d::Zero();
  for (const auto& p : points) cov.noalias() += (p - mean) * (p - mean).transpose();
  Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> solver;
  solver.computeDirect(cov);
  Plane plane{solver.eigenvectors().col(0), 0.0};
  plane.offset_m = -plane.normal.dot(mean);
  if (plane.offset_m < 0.0) {
    plane.normal = -plane.normal;
    plane.offset_m = -plane.offset_m;
  }
  return plane;
}

// Up-facing depth samples joined on the sampling lattice: their points and heights above the floor.
struct Patch {
  std::vector<Eigen::Vector3d> points_m;
  std::vector<double> heights_m;
};

// A patch as a surface parallel to the floor at its median height, reaching as far as its points do (plus
// a margin for the pixels between samples); none if it is narrower than min_span_m.
std::optional<Plane> raised_surface(const Plane& floor, Patch patch, double min_span_m) {
  Eigen::Vector3d centre = Eigen::Vector3d::Zero();
  for (const Eigen::Vector3d& p : patch.points_m) centre += p;
  centre /= static_cast<double>(patch.points_m.size());
  double radius = 0.0;
  for (const Eigen::Vector3d& p : patch.points_m) {
    const Eigen::Vector3d d = p - centre;
    radius = std::max(radius, (d - floor.normal.dot(d) * floor.normal).norm());
  }
  if (2 * radius < min_span_m) return std::nullopt;
  auto mid = patch.heights_m.begin() + static_cast<std::ptrdiff_t>(patch.heights_m.size() / 2);
  std::nth_element(patch.heights_m.begin(), mid, patch.heights_m.end());
  Plane surface = floor;
  surface.offset_m = floor.offset_m - *mid;
  surface.raised = true;
  surface.centre_m = centre;
  surface.radius_m = radius + 0.02;
  return surface;
}

struct Sample {
  Eigen::Vector3d point_m;
  int u = 0, v = 0;
  bool claimed = false;  // by an earlier plane
};

// From the neighbours one sampling step away on each side; none where one of them has no reading.
std::optional<Eigen::Vector3d> normal_at(const cv::Mat& depth_m, const RayTable& rays, int step, int u, int v) {
  if (u < step || v < step || u + step >= depth_m.cols || v + step >= depth_m.rows) return std::nullopt;
  const auto point = [&](int du, int dv) -> std::optional<Eigen::Vector3d> {
    const float z = depth_m.at<float>(v + dv, u + du);
    if (z <= 0.0f) return std::nullopt;
    return rays.point_m((v + dv) * depth_m.cols + u + du, z);
  };
  const auto left = point(-step, 0), right = point(step, 0), up = point(0, -step), down = point(0, step);
  if (!left || !right || !up || !down) return std::nullopt;
  const Eigen::Vector3d n = (*right - *left).cross(*down - *up);
  if (n.norm() < 1e-12) return std::nullopt;
  return n.normalized();
}

// Raised surfaces: samples off the floor whose normal is the floor's, joined with their neighbours on the
// sampling lattice at about the same height; a patch with enough samples and wide enough is a stand or table
// top. Vertical faces and curved sides have other normals, however wide they are.
void add_raised_surfaces(const cv::Mat& depth_m, const RayTable& rays, const GeometricSegmenterConfig& config,
                         const std::vector<Sample>& samples, std::vector<Plane>& planes) {
  const Plane floor = planes.front();
  const int step = config.sample_stride_px;
  const double min_alignment = std::cos(config.max_raised_tilt_rad);
  const double min_height_m = 2 * config.plane_threshold_m, max_height_step_m = 3 * config.plane_threshold_m;
  cv::Mat lattice((depth_m.rows + step - 1) / step, (depth_m.cols + step - 1) / step, CV_32SC1, cv::Scalar(-1));
  std::vector<double> height_of(samples.size(), 0.0);
  LabelSets sets;
  std::vector<std::size_t> sample_of_label;
  for (std::size_t i = 0; i < samples.size(); ++i) {
    const Sample& s = samples[i];
    height_of[i] = floor.signed_distance_m(s.point_m);
    if (s.claimed || height_of[i] < min_height_m) continue;
    const auto n = normal_at(depth_m, rays, step, s.u, s.v);
    if (!n || std::abs(n->dot(floor.normal)) < min_alignment) continue;
    const int label = sets.add();
    sample_of_label.push_back(i);
    const int row = s.v / step, col = s.u / step;
    lattice.at<std::int32_t>(row, col) = label;
    for (const auto& [r, c] : {std::pair{row, col - 1}, std::pair{row - 1, col}}) {
      const std::int32_t other = r >= 0 && c >= 0 ? lattice.at<std::int32_t>(r, c) : -1;
      if (other >= 0 && std::abs(height_of[sample_of_label[other]] - height_of[i]) < max_height_step_m) {
        sets.join(label, other);
      }
    }
  }
  std::map<std::int32_t, Patch> patches;
  for (std::size_t label = 0; label < sample_of_label.size(); ++label) {
    Patch& patch = patches[sets.find(static_cast<std::int32_t>(label))];
    patch.points_m.push_back(samples[sample_of_label[label]].point_m);
    patch.heights_m.push_back(height_of[sample_of_label[label]]);
  }
  for (auto& [root, patch] : patches) {
    if (static_cast<int>(patch.points_m.size()) < config.min_raised_samples) continue;
    if (auto surface = raised_surface(floor, std::move(patch), config.min_raised_span_m)) planes.push_back(*surface);
  }
}

}  // namespace

std::vector<Plane> find_support_planes(const cv::Mat& depth_m, const RayTable& rays,
                                       const GeometricSegmenterConfig& config) {
  const int width = depth_m.cols;
  std::vector<Sample> samples;
  for (int v = 0; v < depth_m.rows; v += config.sample_stride_px) {
    for (int u = 0; u < width; u += config.sample_stride_px) {
      const float z = depth_m.at<float>(v, u);
      if (z > 0.0f) samples.push_back({rays.point_m(v * width + u, z), u, v});
    }
  }
  std::vector<Plane> planes;
  std::mt19937 rng(config.seed);
  const std::size_t total = samples.size();
  for (int p = 0; p < config.max_planes && total >= 3; ++p) {
    std::vector<std::size_t> free;
    for (std::size_t i = 0; i < total; ++i) {
      if (!samples[i].claimed) free.push_back(i);
    }
    if (free.size() < 3) break;
    std::uniform_int_distribution<std::size_t> pick(0, free.size() - 1);
    // Every hypothesis is scored on the same random subset: cheap, and fair between hypotheses.
    std::vector<Eigen::Vector3d> subset;
    for (int s = 0; s < config.ransac_subset; ++s) subset.push_back(samples[free[pick(rng)]].point_m);
    std::optional<Plane> best;
    std::size_t best_count = 0;
    for (int it = 0; it < config.ransac_iterations; ++it) {
      const auto hypothesis = plane_through(samples[free[pick(rng)]].point_m, samples[free[pick(rng)]].point_m,
                                            samples[free[pick(rng)]].point_m);
      if (!hypothesis) continue;
      std::size_t count = 0;
      for (const Eigen::Vector3d& q : subset) {
        count += std::abs(hypothesis->signed_distance_m(q)) < config.plane_threshold_m;
      }
      if (count > best_count) best_count = count, best = hypothesis;
    }
    if (!best) break;
    std::vector<Eigen::Vector3d> inliers;
    std::vector<std::size_t> inlier_ids;
    for (std::size_t i : free) {
      if (std::abs(best->signed_distance_m(samples[i].point_m)) < config.plane_threshold_m) {
        inliers.push_back(samples[i].point_m);
        inlier_ids.push_back(i);
      }
    }
    if (static_cast<double>(inliers.size()) < config.min_plane_fraction * static_cast<double>(total) ||
        inliers.size() < 3) {
      break;
    }
    for (std::size_t i : inlier_ids) samples[i].claimed = true;
    planes.push_back(fit_plane(inliers));
  }
  if (!planes.empty()) add_raised_surfaces(depth_m, rays, config, samples, planes);
  return planes;
}

}  // namespace swoop
