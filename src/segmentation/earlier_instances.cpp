#include "segmentation/earlier_instances.h"

#include <opencv2/imgproc.hpp>

#include "segmentation/object_measures.h"

namespace swoop {

namespace {

// Each of the cluster's pixels to the earlier mask it lies in, or else the nearest one.
std::vector<cv::Mat> split_along(const cv::Mat& cluster, const std::vector<const Instance*>& by) {
  std::vector<cv::Mat> distance(by.size());
  for (std::size_t i = 0; i < by.size(); ++i) {
    cv::Mat outside = by[i]->mask == 0;
    cv::distanceTransform(outside, distance[i], cv::DIST_L2, 3);
  }
  std::vector<cv::Mat> parts(by.size());
  for (cv::Mat& p : parts) p = cv::Mat::zeros(cluster.size(), CV_8UC1);
  const cv::Rect box = cv::boundingRect(cluster);
  for (int v = box.y; v < box.br().y; ++v) {
    const auto* in = cluster.ptr<std::uint8_t>(v);
    for (int u = box.x; u < box.br().x; ++u) {
      if (!in[u]) continue;
      std::size_t nearest = 0;
      for (std::size_t i = 1; i < by.size(); ++i) {
        if (distance[i].at<float>(v, u) < distance[nearest].at<float>(v, u)) nearest = i;
      }
      parts[nearest].at<std::uint8_t>(v, u) = 255;
    }
  }
  return parts;
}

Instance named(const Instance& cluster, const Instance& earlier, cv::Mat mask, const FrameGeometry& frame) {
  Instance inst = cluster;
  inst.class_name = earlier.class_name;
  inst.class_id = earlier.class_id;
  inst.score = earlier.score;
  inst.detection_box_px = earlier.detection_box_px;
  inst.detection_on_this_frame = false;
  inst.box_px = cv::boundingRect(mask);
  inst.median_depth_m = mask_median_depth_m(mask, frame.depth_m);
  inst.mask = std::move(mask);
  return inst;
}

}  // namespace

std::vector<Instance> label_from_earlier(const std::vector<Instance>& clusters, const std::vector<Instance>& earlier,
                                         const FrameGeometry& frame, const GeometricSegmenter& geometry,
                                         double min_share) {
  std::vector<Instance> out;
  for (const Instance& cluster : clusters) {
    const int pixels = cv::countNonZero(cluster.mask);
    std::vector<const Instance*> over;
    for (const Instance& e : earlier) {
      if (!e.plannable()) continue;
      const int shared = cv::countNonZero(cluster.mask & e.mask);
      if (shared >= min_share * pixels || shared >= min_share * cv::countNonZero(e.mask)) over.push_back(&e);
    }
    if (over.empty()) {
      out.push_back(cluster);
    } else if (over.size() == 1) {
      out.push_back(named(cluster, *over[0], cluster.mask.clone(), frame));
    } else {
      std::vector<cv::Mat> parts = split_along(cluster.mask, over);
      for (std::size_t i = 0; i < over.size(); ++i) {
        if (cv::countNonZero(parts[i]) >= geometry.config().min_pixels) {
          out.push_back(named(cluster, *over[i], std::move(parts[i]), frame));
        }
      }
    }
  }
  measure_objects(out, frame, geometry.rays());
  std::stable_sort(out.begin(), out.end(), [](const Instance& a, const Instance& b) { return a.score > b.score; });
  return out;
}

}  // namespace swoop
