#include "segmentation/depth_mask.h"

#include <algorithm>
#include <cstdint>
#include <opencv2/imgproc.hpp>

#include "core/statistics.h"

namespace swoop {

namespace {

struct Part {
  int pixels = 0;
  int inside_box = 0;
  std::vector<double> depths_m;
};

cv::Rect grown(const cv::Rect& box, double margin, const cv::Size& frame) {
  const int dx = cvCeil(box.width * margin), dy = cvCeil(box.height * margin);
  return cv::Rect(box.x - dx, box.y - dy, box.width + 2 * dx, box.height + 2 * dy) & cv::Rect(cv::Point(0, 0), frame);
}

std::vector<Part> measure_parts(const DepthComponents& components, const cv::Mat& depth_m, const cv::Rect& region,
                                const cv::Rect& box) {
  std::vector<Part> parts(static_cast<std::size_t>(components.count));
  for (int v = region.y; v < region.br().y; ++v) {
    const auto* label = components.labels.ptr<std::int32_t>(v);
    const float* z = depth_m.ptr<float>(v);
    for (int u = region.x; u < region.br().x; ++u) {
      if (label[u] < 0) continue;
      Part& part = parts[static_cast<std::size_t>(label[u])];
      ++part.pixels;
      part.inside_box += box.contains({u, v});
      part.depths_m.push_back(z[u]);
    }
  }
  return parts;
}

// Pixels of the region off the floor and off the raised surfaces that lie mostly outside it (a stand or table
// wider than the object); a raised surface mostly inside the region is the object's own flat top. The frame's
// further planes are left: the box's depth window and framing keep walls out.
cv::Mat off_support(const FrameGeometry& frame, const cv::Rect& region) {
  std::vector<int> inside(frame.planes.size(), 0);
  for (int v = region.y; v < region.br().y; ++v) {
    const auto* by = frame.supported_by.ptr<std::int8_t>(v);
    for (int u = region.x; u < region.br().x; ++u) {
      if (by[u] >= 0) ++inside[static_cast<std::size_t>(by[u])];
    }
  }
  std::vector<bool> support(frame.planes.size());
  for (std::size_t i = 0; i < frame.planes.size(); ++i) {
    support[i] = i == 0 || (frame.planes[i].raised && 2 * inside[i] < frame.supported_pixels[i]);
  }
  cv::Mat free(frame.depth_m.size(), CV_8UC1, cv::Scalar(0));
  for (int v = region.y; v < region.br().y; ++v) {
    const auto* by = frame.supported_by.ptr<std::int8_t>(v);
    const float* z = frame.depth_m.ptr<float>(v);
    auto* out = free.ptr<std::uint8_t>(v);
    for (int u = region.x; u < region.br().x; ++u) {
      out[u] = z[u] > 0.0f && (by[u] < 0 || !support[static_cast<std::size_t>(by[u])]) ? 255 : 0;
    }
  }
  return free;
}

}  // namespace

Instance mask_from_depth(const Detection& detection, const FrameGeometry& frame, const GeometricSegmenter& geometry,
                         const DepthMaskConfig& config, const cv::Mat& within) {
  Instance inst = instance_of(detection, frame.depth_m.size());
  const cv::Rect box = detection.box_px & cv::Rect(cv::Point(0, 0), frame.depth_m.size());
  const cv::Rect region = grown(box, config.box_margin, frame.depth_m.size());
  cv::Mat eligible = off_support(frame, region);
  if (!within.empty()) eligible &= within;
  const DepthComponents components = depth_components(frame.depth_m, eligible, region, geometry.continuity());
  std::vector<Part> parts = measure_parts(components, frame.depth_m, region, box);

  // The object: the part with most pixels in the box among those the box frames; else (the object joined in
  // depth to what it touches: its stand, a neighbour) the part with most pixels in the box, cut at the box.
  std::vector<bool> framed(parts.size());
  std::vector<double> median_m(parts.size(), 0.0);
  for (std::size_t i = 0; i < parts.size(); ++i) {
    if (parts[i].pixels < config.min_part_pixels) continue;
    framed[i] = parts[i].inside_box >= config.min_framed_fraction * parts[i].pixels;
    median_m[i] = median(std::move(parts[i].depths_m));
  }
  const auto most_in_box = [&](bool framed_only) {
    int best = -1;
    for (std::size_t i = 0; i < parts.size(); ++i) {
      if (parts[i].pixels < config.min_part_pixels || (framed_only && !framed[i])) continue;
      if (best < 0 || parts[i].inside_box > parts[static_cast<std::size_t>(best)].inside_box)
        best = static_cast<int>(i);
    }
    return best;
  };
  int object = most_in_box(true);
  const bool cut_at_box = object < 0;
  if (cut_at_box) object = most_in_box(false);
  if (object >= 0) {
    // Its other parts lie within its own size of it in depth: as deep as the box is wide, at most.
    const double object_m = median_m[static_cast<std::size_t>(object)];
    const double reach_m = std::max(box.width, box.height) * object_m / geometry.rays().intrinsics().fx_px;
    std::vector<bool> keep(parts.size());
    for (std::size_t i = 0; i < parts.size(); ++i) {
      keep[i] = framed[i] && median_m[i] > object_m - reach_m && median_m[i] < object_m + reach_m;
    }
    keep[static_cast<std::size_t>(object)] = true;
    for (int v = region.y; v < region.br().y; ++v) {
      const auto* label = components.labels.ptr<std::int32_t>(v);
      auto* out = inst.mask.ptr<std::uint8_t>(v);
      for (int u = region.x; u < region.br().x; ++u) {
        if (label[u] < 0 || !keep[static_cast<std::size_t>(label[u])]) continue;
        if (!cut_at_box || label[u] != object || box.contains({u, v})) out[u] = 255;
      }
    }
  }
  const int pixels = cv::countNonZero(inst.mask);
  if (pixels < config.min_mask_pixels || pixels < config.min_box_fill * box.area()) {
    inst.mask.setTo(0);
    inst.mask_problem = pixels < config.min_mask_pixels
                            ? "no object in the depth of its box (" + std::to_string(pixels) +
                                  " pixels of valid depth off the support that the box frames)"
                            : "its box's depth is mostly support (an object standing on it fills " +
                                  std::to_string(100 * pixels / box.area()) + " % of the box)";
    return inst;
  }
  inst.box_px = cv::boundingRect(inst.mask);
  inst.median_depth_m = mask_median_depth_m(inst.mask, frame.depth_m);
  return inst;
}

const ConfigTable<DepthMaskConfig>& depth_mask_fields() {
  static const ConfigTable<DepthMaskConfig> table = [] {
    ConfigTable<DepthMaskConfig> t;
    t.value("box_margin", "", "share of the box's width and height added on each side (boxes clip edges)",
            &DepthMaskConfig::box_margin, Bound::non_negative)
        .value("min_framed_fraction", "", "a depth part is the box's when this share of it lies inside",
               &DepthMaskConfig::min_framed_fraction, Bound::fraction)
        .value("min_part_pixels", "px", "smaller depth parts are noise", &DepthMaskConfig::min_part_pixels,
               Bound::non_negative)
        .value("min_mask_pixels", "px", "fewer: no mask", &DepthMaskConfig::min_mask_pixels, Bound::at_least_one)
        .value("min_box_fill", "", "a mask filling less of its box is not the detection's object",
               &DepthMaskConfig::min_box_fill, Bound::fraction);
    return t;
  }();
  return table;
}

}  // namespace swoop
