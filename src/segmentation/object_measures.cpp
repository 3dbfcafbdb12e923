#include "segmentation/object_measures.h"

#include <Eigen/Eigenvalues>
#include <opencv2/imgproc.hpp>

#include "segmentation/cluster_scoring.h"

namespace swoop {

namespace {

// The points' coordinates along their principal axes.
std::vector<Eigen::Vector3f> in_principal_axes(const std::vector<Eigen::Vector3d>& points) {
  Eigen::Vector3d mean = Eigen::Vector3d::Zero();
  for (const Eigen::Vector3d& p : points) mean += p;
  mean /= static_cast<double>(points.size());
  Eigen::Matrix3d covariance = Eigen::Matrix3d::Zero();
  for (const Eigen::Vector3d& p : points) covariance += (p - mean) * (p - mean).transpose();
  const Eigen::Matrix3d axes = Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d>(covariance).eigenvectors();
  std::vector<Eigen::Vector3f> out;
  out.reserve(points.size());
  for (const Eigen::Vector3d& p : points) out.push_back((axes.transpose() * (p - mean)).cast<float>());
  return out;
}

}  // namespace

ObjectMeasures measure_object(const cv::Mat& mask, const FrameGeometry& frame, const RayTable& rays, int max_points) {
  const cv::Rect box = cv::boundingRect(mask);
  const int pixels = cv::countNonZero(mask(box));
  const int stride = std::max(1, pixels / std::max(1, max_points));
  std::vector<Eigen::Vector3d> points;
  int valid = 0, on_support = 0, seen = 0;
  for (int v = box.y; v < box.br().y; ++v) {
    const auto* in = mask.ptr<std::uint8_t>(v);
    const float* z = frame.depth_m.ptr<float>(v);
    const auto* by = frame.supported_by.ptr<std::int8_t>(v);
    for (int u = box.x; u < box.br().x; ++u) {
      if (!in[u] || !(z[u] > 0.0f) || seen++ % stride) continue;
      ++valid;
      on_support += by[u] >= 0;
      if (by[u] < 0) points.push_back(rays.point_m(v * mask.cols + u, z[u]));
    }
  }
  ObjectMeasures m;
  if (valid == 0) return m;
  m.measured = true;
  m.support_share = static_cast<double>(on_support) / valid;
  if (points.size() >= 3) m.extent_m = robust_extents(in_principal_axes(points))[2];
  return m;
}

void measure_objects(std::vector<Instance>& instances, const FrameGeometry& frame, const RayTable& rays) {
  for (Instance& i : instances) i.measures = measure_object(i.mask, frame, rays);
}

}  // namespace swoop
