#include "segmentation/colour_split.h"

#include <algorithm>
#include <cmath>
#include <opencv2/imgproc.hpp>

#include "core/label_sets.h"
#include "segmentation/cluster_scoring.h"
#include "segmentation/object_measures.h"

namespace swoop {

namespace {

// The region's colour edges as thin lines (Canny on the lightly blurred image, hysteresis between half the
// threshold and the threshold): a thin 8-connected line parts 4-connected regions.
cv::Mat colour_edges(const cv::Mat& color_bgr, double threshold) {
  cv::Mat smooth, edges;
  cv::GaussianBlur(color_bgr, smooth, cv::Size(5, 5), 1.5);
  cv::Canny(smooth, edges, threshold / 2, threshold, 3, true);
  return edges;
}

enum class Seam { none, smooth, break_in_surface };

// The depth profile across a seam, from a pixel of one region to the nearest pixel of the other: each side's
// depth as a line in the pixel distance along the profile, extrapolated to the middle. One smooth surface meets
// itself there (a label's edge on its bottle: no step, the same slope), and an object's own edges are ridges (a
// lid's top meeting its side); two objects meet at a step or fold into a valley.
struct Crossing {
  double step_m = 0.0;
  double fold_rad = 0.0;
  bool valid = false;
};

// z = a + b t through (t, z) by least squares; false with fewer than three points.
bool fit_line(const std::vector<std::pair<double, double>>& tz, double& a, double& b) {
  if (tz.size() < 3) return false;
  double st = 0, sz = 0, stt = 0, stz = 0;
  for (const auto& [t, z] : tz) st += t, sz += z, stt += t * t, stz += t * z;
  const double n = static_cast<double>(tz.size()), det = n * stt - st * st;
  if (std::abs(det) < 1e-12) return false;
  b = (n * stz - st * sz) / det;
  a = (sz - b * st) / n;
  return true;
}

Crossing cross(const cv::Point& p, const cv::Point& q, const cv::Mat& a, const cv::Mat& b, const cv::Mat& depth_m,
               double fx_px, int reach_px) {
  const cv::Point2d d = cv::Point2d(q - p) / std::max(1.0, cv::norm(q - p));
  const double gap = cv::norm(q - p);
  std::vector<std::pair<double, double>> side_a, side_b;
  const cv::Rect frame(0, 0, depth_m.cols, depth_m.rows);
  for (int k = 1; k <= reach_px; ++k) {  // from the second pixel: the first straddles the edge
    const cv::Point pa(cvRound(p.x - k * d.x), cvRound(p.y - k * d.y)),
        pb(cvRound(q.x + k * d.x), cvRound(q.y + k * d.y));
    if (frame.contains(pa) && a.at<std::uint8_t>(pa) && depth_m.at<float>(pa) > 0.0f) {
      side_a.push_back({-static_cast<double>(k), depth_m.at<float>(pa)});
    }
    if (frame.contains(pb) && b.at<std::uint8_t>(pb) && depth_m.at<float>(pb) > 0.0f) {
      side_b.push_back({gap + k, depth_m.at<float>(pb)});
    }
  }
  Crossing c;
  double a0, a1, b0, b1;
  if (!fit_line(side_a, a0, a1) || !fit_line(side_b, b0, b1)) return c;
  const double middle = gap / 2, z = a0 + a1 * middle, metres_per_px = z / fx_px;
  c.step_m = std::abs((a0 + a1 * middle) - (b0 + b1 * middle));
  // Positive where the sides fold away from the camera (a valley: touching objects meet so), negative at a ridge
  // (an object's own edge: a lid's top meeting its side).
  c.fold_rad = std::atan(a1 / metres_per_px) - std::atan(b1 / metres_per_px);
  c.valid = true;
  return c;
}

double median_of(std::vector<double> v) {
  std::nth_element(v.begin(), v.begin() + static_cast<std::ptrdiff_t>(v.size() / 2), v.end());
  return v[v.size() / 2];
}

// What lies between two colour regions: nothing (they do not border each other within the band), one surface
// (one object), or a step or a valley (two objects): the medians over the crossings from each pixel of the first
// near the second to the second's nearest pixel.
Seam seam_between(const cv::Mat& a, const cv::Mat& b, const FrameGeometry& frame, const RayTable& rays,
                  const ColourSplitConfig& config) {
  const int r = config.seam_px;
  const cv::Mat near_b = [&] {
    cv::Mat out;
    cv::dilate(b, out, cv::getStructuringElement(cv::MORPH_ELLIPSE, {2 * r + 1, 2 * r + 1}));
    return out & a;
  }();
  std::vector<cv::Point> seam;
  cv::findNonZero(near_b, seam);
  if (seam.size() < 10) return Seam::none;
  const std::size_t stride = std::max<std::size_t>(1, seam.size() / 200);
  std::vector<double> steps, folds, depths;
  for (std::size_t i = 0; i < seam.size(); i += stride) {
    const cv::Point p = seam[i];
    cv::Point nearest(-1, -1);
    double best = 1e9;
    for (int dv = -r; dv <= r; ++dv) {
      for (int du = -r; du <= r; ++du) {
        const cv::Point q(p.x + du, p.y + dv);
        if (q.x < 0 || q.y < 0 || q.x >= b.cols || q.y >= b.rows || !b.at<std::uint8_t>(q)) continue;
        if (du * du + dv * dv < best) best = du * du + dv * dv, nearest = q;
      }
    }
    if (nearest.x < 0) continue;
    const Crossing c = cross(p, nearest, a, b, frame.depth_m, rays.intrinsics().fx_px, 2 * r);
    if (!c.valid) continue;
    steps.push_back(c.step_m);
    folds.push_back(c.fold_rad);
    depths.push_back(frame.depth_m.at<float>(p));
  }
  if (steps.size() < 10) return Seam::none;
  const double z = median_of(depths);
  const double min_step_m = std::max(config.min_seam_step_m, 1.5 * config.sigma_per_z2 * z * z);
  const double step = median_of(steps), fold = median_of(folds);
  return step > min_step_m || fold > config.min_seam_fold_rad ? Seam::break_in_surface : Seam::smooth;
}

}  // namespace

std::vector<cv::Mat> colour_parts(const cv::Mat& cluster, const cv::Mat& color_bgr, const FrameGeometry& frame,
                                  const RayTable& rays, const ColourSplitConfig& config) {
  const int total = cv::countNonZero(cluster);
  if (!config.enabled || total == 0) return {cluster};
  const cv::Rect roi =
      (cv::boundingRect(cluster) + cv::Size(2, 2) - cv::Point(1, 1)) & cv::Rect({0, 0}, cluster.size());
  const cv::Mat inside = cluster(roi) & ~colour_edges(color_bgr(roi), config.edge_threshold);
  cv::Mat labels;
  const int n = cv::connectedComponents(inside, labels, 4, CV_32S);
  std::vector<cv::Mat> regions;
  for (int l = 1; l < n; ++l) {
    cv::Mat region = labels == l;
    if (cv::countNonZero(region) >= config.min_part_share * total) regions.push_back(region);
  }
  if (regions.size() < 2) return {cluster};
  // Regions on one smooth surface are one object's.
  const auto to_frame = [&](const cv::Mat& region) {
    cv::Mat full = cv::Mat::zeros(cluster.size(), CV_8UC1);
    region.copyTo(full(roi));
    return full;
  };
  LabelSets sets;
  std::vector<bool> bordered(regions.size(), false);
  for (std::size_t i = 0; i < regions.size(); ++i) {
    sets.add();
    regions[i] = to_frame(regions[i]);
  }
  for (std::size_t i = 0; i < regions.size(); ++i) {
    for (std::size_t j = i + 1; j < regions.size(); ++j) {
      const Seam seam = seam_between(regions[i], regions[j], frame, rays, config);
      if (seam == Seam::none) continue;
      bordered[i] = bordered[j] = true;
      if (seam == Seam::smooth) sets.join(static_cast<std::int32_t>(i), static_cast<std::int32_t>(j));
    }
  }
  // A region that borders none gives no evidence of a second object: it stays with the first.
  for (std::size_t i = 1; i < regions.size(); ++i) {
    if (!bordered[i]) sets.join(0, static_cast<std::int32_t>(i));
  }
  // The objects as watershed markers; the edges and the small regions go to the object they flow into.
  cv::Mat markers(roi.size(), CV_32S, cv::Scalar(0));
  markers.setTo(1, ~cluster(roi));
  std::vector<std::int32_t> object_of(regions.size());
  std::vector<std::int32_t> roots;
  for (std::size_t i = 0; i < regions.size(); ++i) {
    const std::int32_t root = sets.find(static_cast<std::int32_t>(i));
    auto at = std::find(roots.begin(), roots.end(), root);
    if (at == roots.end()) at = roots.insert(roots.end(), root);
    object_of[i] = 2 + static_cast<std::int32_t>(at - roots.begin());
    markers.setTo(object_of[i], regions[i](roi));
  }
  if (roots.size() < 2) return {cluster};
  cv::Mat image = color_bgr(roi).clone();
  cv::watershed(image, markers);
  std::vector<cv::Mat> parts;
  for (std::size_t k = 0; k < roots.size(); ++k) {
    cv::Mat part = cv::Mat::zeros(cluster.size(), CV_8UC1);
    part(roi).setTo(255, (markers == static_cast<int>(2 + k)) & cluster(roi));
    parts.push_back(part);
  }
  return parts;
}

std::vector<Instance> split_by_colour(const std::vector<Instance>& clusters, const cv::Mat& color_bgr,
                                      const FrameGeometry& frame, const GeometricSegmenter& geometry,
                                      const ColourSplitConfig& config) {
  std::vector<Instance> out;
  for (const Instance& cluster : clusters) {
    std::vector<cv::Mat> parts = colour_parts(cluster.mask, color_bgr, frame, geometry.rays(), config);
    if (parts.size() == 1) {
      out.push_back(cluster);
      continue;
    }
    for (cv::Mat& part : parts) {
      Instance inst = cluster;
      inst.box_px = cv::boundingRect(part);
      inst.median_depth_m = mask_median_depth_m(part, frame.depth_m);
      inst.measures = measure_object(part, frame, geometry.rays());
      inst.class_name = size_class(inst.measures.extent_m);
      inst.mask = std::move(part);
      out.push_back(std::move(inst));
    }
  }
  return out;
}

const ConfigTable<ColourSplitConfig>& colour_split_fields() {
  using C = ColourSplitConfig;
  static const ConfigTable<C> table = [] {
    ConfigTable<C> t;
    t.value("enabled", "", "cut depth clusters along colour edges where two surfaces meet (without prompted masks)",
            &C::enabled)
        .value("edge_threshold", "", "CIELAB gradient that is a colour edge", &C::edge_threshold, Bound::positive)
        .value("min_part_share", "", "of a cluster: smaller colour regions are texture", &C::min_part_share,
               Bound::fraction)
        .value("seam_px", "px", "band either side of a cut whose surfaces are compared", &C::seam_px,
               Bound::at_least_one)
        .value("min_seam_step_m", "m", "a step between the two sides' surfaces: two objects", &C::min_seam_step_m,
               Bound::positive)
        .value("sigma_per_z2", "1/m", "depth noise sigma_z / z^2; a step must also exceed 1.5 sigma", &C::sigma_per_z2,
               Bound::non_negative)
        .value("min_seam_fold_rad", "rad", "or a fold away from the camera above this (0.44: 25 degrees)",
               &C::min_seam_fold_rad, Bound::positive);
    return t;
  }();
  return table;
}

}  // namespace swoop
