#include "segmentation/geometric_segmenter.h"

#include <Eigen/Eigenvalues>
#include <Eigen/Geometry>
#include <algorithm>
#include <map>
#include <numeric>
#include <opencv2/imgproc.hpp>
#include <random>
#include <set>

#include "core/error.h"
#include "core/label_sets.h"
#include "segmentation/depth_components.h"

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

struct Cluster {
  int pixels = 0;
  int min_u = 1 << 30, min_v = 1 << 30, max_u = -1, max_v = -1;
  Eigen::Vector3d lo = Eigen::Vector3d::Constant(1e9), hi = Eigen::Vector3d::Constant(-1e9);
  std::vector<float> depth_samples;
  std::vector<Eigen::Vector3f> point_samples;  // in the floor's frame, the same pixels, for a size prior only
  int merged_into = -1;

  cv::Rect box() const { return {min_u, min_v, max_u - min_u + 1, max_v - min_v + 1}; }
  void absorb(Cluster& other) {
    pixels += other.pixels;
    min_u = std::min(min_u, other.min_u), max_u = std::max(max_u, other.max_u);
    min_v = std::min(min_v, other.min_v), max_v = std::max(max_v, other.max_v);
    lo = lo.cwiseMin(other.lo), hi = hi.cwiseMax(other.hi);
    depth_samples.insert(depth_samples.end(), other.depth_samples.begin(), other.depth_samples.end());
    point_samples.insert(point_samples.end(), other.point_samples.begin(), other.point_samples.end());
  }
};

constexpr double kMinSharedColumns = 0.5;
constexpr int kTouchGapPx = 6;

// For each cluster, the clusters with a pixel at most kTouchGapPx to its right or below.
std::vector<std::set<std::int32_t>> touching_clusters(const cv::Mat& labels, std::size_t count) {
  if (count < 2) return std::vector<std::set<std::int32_t>>(count);
  std::vector<std::uint64_t> pairs;  // (a << 32 | b), a < b; neighbouring pixels repeat a pair: skip repeats
  std::uint64_t last = ~std::uint64_t{0};
  const auto add = [&](std::int32_t a, std::int32_t b) {
    if (b < 0 || a == b) return;
    const std::uint64_t pair =
        static_cast<std::uint64_t>(std::min(a, b)) << 32 | static_cast<std::uint32_t>(std::max(a, b));
    if (pair != last) pairs.push_back(last = pair);
  };
  // A pixel whose right (lower) neighbour has its label finds nothing that neighbour does not find going right
  // (down): only the last pixel of each run looks.
  for (int v = 0; v < labels.rows; ++v) {
    const auto* row = labels.ptr<std::int32_t>(v);
    const auto* below = v + 1 < labels.rows ? labels.ptr<std::int32_t>(v + 1) : nullptr;
    for (int u = 0; u < labels.cols; ++u) {
      if (row[u] < 0) continue;
      if (u + 1 < labels.cols && row[u + 1] != row[u]) {
        for (int d = 1; d <= kTouchGapPx && u + d < labels.cols; ++d) add(row[u], row[u + d]);
      }
      if (below && below[u] != row[u]) {
        for (int d = 1; d <= kTouchGapPx && v + d < labels.rows; ++d) add(row[u], labels.ptr<std::int32_t>(v + d)[u]);
      }
    }
  }
  std::sort(pairs.begin(), pairs.end());
  pairs.erase(std::unique(pairs.begin(), pairs.end()), pairs.end());
  std::vector<std::set<std::int32_t>> touching(count);
  for (const std::uint64_t pair : pairs) {
    const auto a = static_cast<std::int32_t>(pair >> 32), b = static_cast<std::int32_t>(pair & 0xFFFFFFFFu);
    touching[static_cast<std::size_t>(a)].insert(b);
    touching[static_cast<std::size_t>(b)].insert(a);
  }
  return touching;
}

// Parts of one object that a depth step splits apart (a mug's inside and its
// wall) overlap in the image and in space, and side by side: over most of the
// shorter one's height (z, up from the floor). An object and the stand it stands
// on, once the stand's top is removed, touch at one height only.
bool same_object(const Cluster& a, const Cluster& b, double margin_m, double support_gap_m) {
  if ((a.box() & b.box()).area() == 0) return false;
  const Eigen::Array3d overlap = a.hi.cwiseMin(b.hi).array() - a.lo.cwiseMax(b.lo).array();
  if (!(overlap.head<2>() >= -margin_m).all()) return false;
  // One object's parts lie one behind the other or one on the other in the image (a mug's inside above its
  // front wall, a handle against it): they share most of the narrower one's columns. Two objects side by side
  // only touch, column to column.
  const int shared_columns = std::min(a.max_u, b.max_u) - std::max(a.min_u, b.min_u) + 1;
  const int narrower = std::min(a.max_u - a.min_u, b.max_u - b.min_u) + 1;
  if (shared_columns < kMinSharedColumns * narrower) return false;
  const double shorter_m = std::min(a.hi.z() - a.lo.z(), b.hi.z() - b.lo.z());
  // Heights that overlap, or a part on top of another where a crease was cut (a bottle's neck on its shoulder,
  // seen from above), meeting within less than the removed band of a support surface: an object on a stand is
  // further from the stand.
  return overlap.z() >= 0.25 * shorter_m || overlap.z() > -support_gap_m;
}

// The body of a stand or table: its top at a raised surface's height, as wide as that surface. Support, never an
// object to grasp. Heights are the floor frame's z (up the floor's normal) plus the floor's offset.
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

// Extents per axis of the floor's frame, smallest first, from the 5th to the 95th percentile divided by 0.9
// (the whole extent of evenly spread points): what the size prior judges, unmoved by the few flying pixels at
// an object's edge that min and max follow.
Eigen::Vector3d robust_extents(std::vector<Eigen::Vector3f> points) {  // by value: reordered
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

// How well a measured extent matches the expected one: a Gaussian in the log of their ratio, sigma 0.2 (a 20 %
// misfit costs 40 %): sharp enough that a box 18 % shorter than the bottle it stands beside loses to the bottle,
// whose own extents at 2 m are read within a few percent.
double size_match(double measured_m, double expected_m) {
  const double misfit = std::log(measured_m / expected_m) / 0.2;
  return std::exp(-0.5 * misfit * misfit);
}

std::string size_class(double extent_m) {
  if (extent_m < 0.12) return "small_object";
  if (extent_m < 0.3) return "object";
  return "large_object";
}

// The 8-connected components of the crease pixels, labelled as the pixels are found row by row (they are few,
// so nothing scans the whole image again); each component's bounding box tells a line from a blob.
class CreaseComponents {
 public:
  explicit CreaseComponents(int width) : above_(static_cast<std::size_t>(width) + 2, -1), here_(above_) {}

  void start_row(int v) {
    for (std::size_t i = row_above_; i < row_here_; ++i) above_[pixels_[i].column()] = -1;
    std::swap(above_, here_);
    row_above_ = row_here_, row_here_ = pixels_.size(), v_ = v;
  }
  // Pixels of a row from left to right.
  void add(int u) {
    const auto c = static_cast<std::size_t>(u) + 1;  // columns shifted by one: u - 1 exists at the border
    std::int32_t label = -1;
    for (const std::int32_t n : {here_[c - 1], above_[c - 1], above_[c], above_[c + 1]}) {
      if (n < 0) continue;
      if (label < 0) {
        label = n;
      } else {
        sets_.join(label, n);
      }
    }
    if (label < 0) label = sets_.add();
    here_[c] = label;
    pixels_.push_back({u, v_, label});
  }
  // Clears in `free` the pixels of components at least min_length_px tall and three times taller than wide.
  void cut_lines(cv::Mat& free, int min_length_px) {
    std::vector<cv::Rect> box(sets_.size());
    for (const Pixel& p : pixels_) box[static_cast<std::size_t>(sets_.find(p.label))] |= cv::Rect(p.u, p.v, 1, 1);
    for (const Pixel& p : pixels_) {
      const cv::Rect& b = box[static_cast<std::size_t>(sets_.find(p.label))];
      if (b.height >= min_length_px && b.height >= 3 * b.width) free.at<std::uint8_t>(p.v, p.u) = 0;
    }
  }

 private:
  struct Pixel {
    int u, v;
    std::int32_t label;
    std::size_t column() const { return static_cast<std::size_t>(u) + 1; }
  };
  std::vector<std::int32_t> above_, here_;  // labels of the row above and of this one, -1 where no crease
  std::vector<Pixel> pixels_;
  std::size_t row_above_ = 0, row_here_ = 0;  // where each row's pixels begin
  int v_ = 0;
  LabelSets sets_;
};

}  // namespace

struct GeometricSegmenter::Sample {
  Eigen::Vector3d point_m;
  int u = 0, v = 0;
  bool claimed = false;  // by an earlier plane
};

GeometricSegmenter::GeometricSegmenter(const CameraIntrinsics& intrinsics, GeometricSegmenterConfig config)
    : rays_(shared_ray_table(intrinsics)), config_(config) {}

cv::Mat GeometricSegmenter::depth_in_metres(const cv::Mat& depth) const {
  const CameraIntrinsics& k = rays_->intrinsics();
  if (depth.cols != k.width_px || depth.rows != k.height_px) {
    throw Error(ErrorCode::size_mismatch, "depth image is " + std::to_string(depth.cols) + "x" +
                                              std::to_string(depth.rows) + " but the intrinsics say " +
                                              std::to_string(k.width_px) + "x" + std::to_string(k.height_px));
  }
  cv::Mat metres;
  if (depth.type() == CV_16UC1) {
    depth.convertTo(metres, CV_32F, k.depth_scale_m_per_unit);
  } else if (depth.type() == CV_32FC1) {
    metres = depth.clone();
  } else {
    throw Error(ErrorCode::invalid_argument, "depth image must be 16-bit single channel or 32-bit float metres");
  }
  // Out-of-range and NaN readings become 0, "no reading", so later passes test one thing.
  const auto lo = static_cast<float>(config_.depth_range.min_m), hi = static_cast<float>(config_.depth_range.max_m);
  for (int v = 0; v < metres.rows; ++v) {
    float* row = metres.ptr<float>(v);
    for (int u = 0; u < metres.cols; ++u) {
      if (!(row[u] >= lo && row[u] <= hi)) row[u] = 0.0f;
    }
  }
  return metres;
}

std::vector<Plane> GeometricSegmenter::find_planes(const cv::Mat& depth_m) const {
  const int width = depth_m.cols;
  std::vector<Sample> samples;
  for (int v = 0; v < depth_m.rows; v += config_.sample_stride_px) {
    for (int u = 0; u < width; u += config_.sample_stride_px) {
      const float z = depth_m.at<float>(v, u);
      if (z > 0.0f) samples.push_back({rays_->point_m(v * width + u, z), u, v});
    }
  }
  std::vector<Plane> planes;
  std::mt19937 rng(config_.seed);
  const std::size_t total = samples.size();
  for (int p = 0; p < config_.max_planes && total >= 3; ++p) {
    std::vector<std::size_t> free;
    for (std::size_t i = 0; i < total; ++i) {
      if (!samples[i].claimed) free.push_back(i);
    }
    if (free.size() < 3) break;
    std::uniform_int_distribution<std::size_t> pick(0, free.size() - 1);
    // Every hypothesis is scored on the same random subset: cheap, and fair between hypotheses.
    std::vector<Eigen::Vector3d> subset;
    for (int s = 0; s < config_.ransac_subset; ++s) subset.push_back(samples[free[pick(rng)]].point_m);
    std::optional<Plane> best;
    std::size_t best_count = 0;
    for (int it = 0; it < config_.ransac_iterations; ++it) {
      const auto hypothesis = plane_through(samples[free[pick(rng)]].point_m, samples[free[pick(rng)]].point_m,
                                            samples[free[pick(rng)]].point_m);
      if (!hypothesis) continue;
      std::size_t count = 0;
      for (const Eigen::Vector3d& q : subset) {
        count += std::abs(hypothesis->signed_distance_m(q)) < config_.plane_threshold_m;
      }
      if (count > best_count) best_count = count, best = hypothesis;
    }
    if (!best) break;
    std::vector<Eigen::Vector3d> inliers;
    std::vector<std::size_t> inlier_ids;
    for (std::size_t i : free) {
      if (std::abs(best->signed_distance_m(samples[i].point_m)) < config_.plane_threshold_m) {
        inliers.push_back(samples[i].point_m);
        inlier_ids.push_back(i);
      }
    }
    if (static_cast<double>(inliers.size()) < config_.min_plane_fraction * static_cast<double>(total) ||
        inliers.size() < 3) {
      break;
    }
    for (std::size_t i : inlier_ids) samples[i].claimed = true;
    planes.push_back(fit_plane(inliers));
  }
  if (!planes.empty()) add_raised_surfaces(depth_m, samples, planes);
  return planes;
}

// From the neighbours one sampling step away on each side; none where one of them has no reading.
std::optional<Eigen::Vector3d> GeometricSegmenter::normal_at(const cv::Mat& depth_m, int u, int v) const {
  const int step = config_.sample_stride_px;
  if (u < step || v < step || u + step >= depth_m.cols || v + step >= depth_m.rows) return std::nullopt;
  const auto point = [&](int du, int dv) -> std::optional<Eigen::Vector3d> {
    const float z = depth_m.at<float>(v + dv, u + du);
    if (z <= 0.0f) return std::nullopt;
    return rays_->point_m((v + dv) * depth_m.cols + u + du, z);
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
void GeometricSegmenter::add_raised_surfaces(const cv::Mat& depth_m, const std::vector<Sample>& samples,
                                             std::vector<Plane>& planes) const {
  const Plane floor = planes.front();
  const int step = config_.sample_stride_px;
  const double min_alignment = std::cos(config_.max_raised_tilt_rad);
  const double min_height_m = 2 * config_.plane_threshold_m, max_height_step_m = 3 * config_.plane_threshold_m;
  cv::Mat lattice((depth_m.rows + step - 1) / step, (depth_m.cols + step - 1) / step, CV_32SC1, cv::Scalar(-1));
  std::vector<double> height_of(samples.size(), 0.0);
  LabelSets sets;
  std::vector<std::size_t> sample_of_label;
  for (std::size_t i = 0; i < samples.size(); ++i) {
    const Sample& s = samples[i];
    height_of[i] = floor.signed_distance_m(s.point_m);
    if (s.claimed || height_of[i] < min_height_m) continue;
    const auto n = normal_at(depth_m, s.u, s.v);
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
    if (static_cast<int>(patch.points_m.size()) < config_.min_raised_samples) continue;
    if (auto surface = raised_surface(floor, std::move(patch), config_.min_raised_span_m)) planes.push_back(*surface);
  }
}

FrameGeometry GeometricSegmenter::analyse(const cv::Mat& depth) const {
  FrameGeometry frame;
  frame.depth_m = depth_in_metres(depth);
  frame.planes = find_planes(frame.depth_m);
  const cv::Mat& z = frame.depth_m;
  frame.supported_by = cv::Mat(z.size(), CV_8SC1, cv::Scalar(-1));
  frame.supported_pixels.assign(frame.planes.size(), 0);
  frame.off_support = cv::Mat(z.size(), CV_8UC1, cv::Scalar(0));
  for (int v = 0; v < z.rows; ++v) {
    const float* row = z.ptr<float>(v);
    auto* by = frame.supported_by.ptr<std::int8_t>(v);
    auto* free = frame.off_support.ptr<std::uint8_t>(v);
    for (int u = 0; u < z.cols; ++u) {
      if (row[u] <= 0.0f) continue;
      const Eigen::Vector3d p = rays_->point_m(v * z.cols + u, row[u]);
      const auto plane = std::find_if(frame.planes.begin(), frame.planes.end(),
                                      [&](const Plane& s) { return s.supports(p, config_.plane_threshold_m); });
      if (plane == frame.planes.end()) {
        free[u] = 255;
      } else {
        by[u] = static_cast<std::int8_t>(plane - frame.planes.begin());
        ++frame.supported_pixels[static_cast<std::size_t>(by[u])];
      }
    }
  }
  cut_creases(z, frame.off_support);
  return frame;
}

// Objects standing side by side meet in a concave crease, a line up the image: there the depth lies behind the
// mean of the depths a few pixels to either side (a convex surface is nearer, a plane level with it). Such
// lines, tall and thin (not the blob of a mug's or bowl's inside, concave all over), and the one-pixel bridges of
// noise that remain on a removed support (a bin's floor), are taken out of what may be labelled, so touching
// objects come apart.
void GeometricSegmenter::cut_creases(const cv::Mat& z, cv::Mat& free) const {
  const int s = config_.crease_step_px;
  CreaseComponents creases(z.cols);
  for (int v = 0; v < z.rows; ++v) {
    const float* row = z.ptr<float>(v);
    const auto* ok = free.ptr<std::uint8_t>(v);
    creases.start_row(v);
    for (int u = s; u < z.cols - s; ++u) {
      if (!ok[u] || !ok[u - s] || !ok[u + s]) continue;
      const float limit = std::max(config_.crease_min_depth_m, config_.crease_per_z2 * row[u] * row[u]);
      if (row[u] - 0.5f * (row[u - s] + row[u + s]) > limit) creases.add(u);
    }
  }
  creases.cut_lines(free, config_.crease_min_length_px);
  cv::morphologyEx(free, free, cv::MORPH_OPEN, cv::getStructuringElement(cv::MORPH_CROSS, cv::Size(3, 3)));
}

DepthContinuity GeometricSegmenter::continuity() const {
  return {config_.continuity_ratio, config_.continuity_min_step_m};
}

std::vector<Instance> GeometricSegmenter::segment(const cv::Mat& depth) const { return segment(analyse(depth)); }

std::vector<Instance> GeometricSegmenter::segment(const FrameGeometry& frame) const {
  const cv::Mat& z = frame.depth_m;
  const std::vector<Plane>& planes = frame.planes;
  const int width = z.cols, height = z.rows;
  const DepthComponents components =
      depth_components(z, frame.off_support, cv::Rect(0, 0, width, height), continuity());
  const cv::Mat& labels = components.labels;

  // Per-cluster statistics. Extents are taken in the floor's frame (up = its normal),
  // where an object and the stand under it are stacked, not overlapping as their boxes in the tilted camera frame do.
  const Eigen::Matrix3d floor_from_camera =
      planes.empty() ? Eigen::Matrix3d::Identity()
                     : Eigen::Quaterniond::FromTwoVectors(planes.front().normal, Eigen::Vector3d::UnitZ()).matrix();
  const bool has_size_prior = config_.expected_length_m > 0.0 || config_.expected_width_m > 0.0;
  std::vector<Cluster> clusters(static_cast<std::size_t>(components.count));
  for (int v = 0; v < height; ++v) {
    const float* row = z.ptr<float>(v);
    const auto* label = labels.ptr<std::int32_t>(v);
    for (int u = 0; u < width; ++u) {
      if (label[u] < 0) continue;
      Cluster& cl = clusters[static_cast<std::size_t>(label[u])];
      ++cl.pixels;
      cl.min_u = std::min(cl.min_u, u), cl.max_u = std::max(cl.max_u, u);
      cl.min_v = std::min(cl.min_v, v), cl.max_v = std::max(cl.max_v, v);
      const Eigen::Vector3d p = floor_from_camera * rays_->point_m(v * width + u, row[u]);
      cl.lo = cl.lo.cwiseMin(p), cl.hi = cl.hi.cwiseMax(p);
      if ((u + v) % 4 == 0) {
        cl.depth_samples.push_back(row[u]);
        if (has_size_prior) cl.point_samples.push_back(p.cast<float>());
      }
    }
  }

  // Merge the parts of one object, larger clusters absorbing smaller ones they touch in the image (within the
  // width of a cut crease): not the objects standing inside a bin's walls.
  std::vector<std::set<std::int32_t>> touching = touching_clusters(labels, clusters.size());
  std::vector<std::size_t> order(clusters.size());
  std::iota(order.begin(), order.end(), 0);
  std::sort(order.begin(), order.end(), [&](auto a, auto b) { return clusters[a].pixels > clusters[b].pixels; });
  for (std::size_t i = 0; i < order.size(); ++i) {
    Cluster& big = clusters[order[i]];
    if (big.merged_into >= 0 || big.pixels < config_.min_pixels) continue;
    for (std::size_t j = i + 1; j < order.size(); ++j) {
      Cluster& small = clusters[order[j]];
      const auto b = static_cast<std::int32_t>(order[i]), s = static_cast<std::int32_t>(order[j]);
      if (small.merged_into < 0 && touching[order[i]].count(s) &&
          same_object(big, small, config_.continuity_min_step_m, config_.plane_threshold_m)) {
        big.absorb(small);
        small.merged_into = b;
        for (std::int32_t n : touching[order[j]]) {
          if (n != b) touching[order[i]].insert(n);
        }
      }
    }
  }
  std::vector<std::int32_t> final_cluster(clusters.size());
  for (std::size_t c = 0; c < clusters.size(); ++c) {
    final_cluster[c] = clusters[c].merged_into >= 0 ? clusters[c].merged_into : static_cast<std::int32_t>(c);
  }

  std::vector<Instance> instances;
  for (std::size_t c = 0; c < clusters.size(); ++c) {
    Cluster& cl = clusters[c];
    if (cl.merged_into >= 0 || cl.pixels < config_.min_pixels) continue;
    const bool on_border = cl.min_u == 0 || cl.min_v == 0 || cl.max_u == width - 1 || cl.max_v == height - 1;
    if (config_.drop_border_clusters && on_border) continue;
    if (holds_up_a_surface(cl, planes, config_.plane_threshold_m)) continue;
    Eigen::Vector3d extent = cl.hi - cl.lo;
    std::sort(extent.data(), extent.data() + 3);
    if (extent[2] < config_.min_extent_m || extent[2] > config_.max_extent_m) continue;
    Instance inst;
    inst.class_name = size_class(extent[2]);
    inst.class_id = 0;
    inst.box_px = cl.box();
    const double fill = static_cast<double>(cl.pixels) / inst.box_px.area();
    double prior = 1.0;
    if (has_size_prior) {
      const Eigen::Vector3d robust = robust_extents(std::move(cl.point_samples));
      if (config_.expected_length_m > 0.0) prior *= size_match(robust[2], config_.expected_length_m);
      if (config_.expected_width_m > 0.0) prior *= size_match(robust[1], config_.expected_width_m);
    }
    inst.score = static_cast<float>(std::min(1.0, fill * prior));
    if (!cl.depth_samples.empty()) {
      auto mid = cl.depth_samples.begin() + static_cast<std::ptrdiff_t>(cl.depth_samples.size() / 2);
      std::nth_element(cl.depth_samples.begin(), mid, cl.depth_samples.end());
      inst.median_depth_m = *mid;
    }
    inst.mask = cv::Mat::zeros(height, width, CV_8UC1);
    for (int v = inst.box_px.y; v < inst.box_px.y + inst.box_px.height; ++v) {
      const auto* label = labels.ptr<std::int32_t>(v);
      auto* out = inst.mask.ptr<std::uint8_t>(v);
      for (int u = inst.box_px.x; u < inst.box_px.x + inst.box_px.width; ++u) {
        if (label[u] >= 0 && final_cluster[static_cast<std::size_t>(label[u])] == static_cast<std::int32_t>(c)) {
          out[u] = 255;
        }
      }
    }
    if (!planes.empty()) inst.support_up_camera = planes.front().normal;
    instances.push_back(std::move(inst));
  }
  return instances;
}

const ConfigTable<GeometricSegmenterConfig>& geometric_segmenter_fields() {
  using C = GeometricSegmenterConfig;
  static const ConfigTable<C> table = [] {
    ConfigTable<C> t;
    t.value("max_planes", "", "support planes (floor, table) sought", &C::max_planes, Bound::non_negative)
        .value("plane_threshold_m", "m", "closer to a plane than this, or behind it: support, not object",
               &C::plane_threshold_m, Bound::positive)
        .value("min_plane_fraction", "", "a plane holds at least this share of the sampled depth",
               &C::min_plane_fraction, Bound::fraction)
        .value("min_raised_samples", "", "a raised surface (a table top): at least this many upward-facing samples",
               &C::min_raised_samples, Bound::at_least_one)
        .value("max_raised_tilt_rad", "rad", "a raised surface's normals within this of the floor's",
               &C::max_raised_tilt_rad, Bound::positive)
        .value("min_raised_span_m", "m", "a raised surface is at least this wide (wider than what is grasped)",
               &C::min_raised_span_m, Bound::positive)
        .value("ransac_iterations", "", "plane hypotheses tried", &C::ransac_iterations, Bound::at_least_one)
        .value("ransac_subset", "", "points each hypothesis is scored on", &C::ransac_subset, Bound::at_least_one)
        .value("sample_stride_px", "px", "depth sampling for plane fitting", &C::sample_stride_px, Bound::at_least_one)
        .value("continuity_ratio", "", "neighbours join when |dz| < max(continuity_min_step_m, ratio * z)",
               &C::continuity_ratio, Bound::non_negative)
        .value("continuity_min_step_m", "m", "see continuity_ratio", &C::continuity_min_step_m, Bound::non_negative)
        .value("crease_step_px", "px", "a crease between touching objects: depth compared this far to either side",
               &C::crease_step_px, Bound::at_least_one)
        .value("crease_min_length_px", "px", "a crease line at least this tall, and three times taller than wide",
               &C::crease_min_length_px, Bound::at_least_one)
        .value("crease_min_depth_m", "m", "a crease lies this far behind its neighbours' mean, at least",
               &C::crease_min_depth_m, Bound::non_negative)
        .value("crease_per_z2", "1/m", "... or crease_per_z2 * z^2 when more (4 sigma of a D455's noise)",
               &C::crease_per_z2, Bound::non_negative)
        .value("min_pixels", "px", "smaller clusters are dropped", &C::min_pixels, Bound::at_least_one)
        .value("min_extent_m", "m", "a kept cluster's largest 3-D extent, at least", &C::min_extent_m,
               Bound::non_negative)
        .value("max_extent_m", "m", "... and at most", &C::max_extent_m, Bound::positive)
        .value("drop_border_clusters", "", "clusters touching the image border are cut off: dropped",
               &C::drop_border_clusters)
        .value("expected_length_m", "m", "size prior: the target's expected largest extent (0: none)",
               &C::expected_length_m, Bound::non_negative)
        .value("expected_width_m", "m", "size prior: the target's expected smallest extent (0: none)",
               &C::expected_width_m, Bound::non_negative)
        .value("seed", "", "RANSAC's random seed (the same frame gives the same planes)", &C::seed)
        .check([](const C& c) {
          if (!(c.min_extent_m < c.max_extent_m)) throw std::invalid_argument("need min_extent_m < max_extent_m");
        });
    return t;
  }();
  return table;
}

}  // namespace swoop
