#include "vision/overlay.h"

#include <opencv2/imgproc.hpp>

namespace swoop {

namespace {

cv::Mat depth_picture(const cv::Mat& depth) {
  cv::Mat depth_m, scaled, picture;
  depth.convertTo(depth_m, CV_32F, depth.type() == CV_16UC1 ? 0.001 : 1.0);
  depth_m.convertTo(scaled, CV_8U, 255.0 / 3.0);  // 0 .. 3 m
  cv::applyColorMap(scaled, picture, cv::COLORMAP_TURBO);
  picture.setTo(cv::Scalar(0, 0, 0), depth == 0);
  return picture;
}

void draw_point(cv::Mat& image, const CameraIntrinsics& k, const Eigen::Vector3d& p, const cv::Scalar& colour,
                int marker) {
  if (p.z() <= 0.0) return;
  const Eigen::Vector2d px = project(k, p);
  cv::drawMarker(image, cv::Point(static_cast<int>(std::lround(px.x())), static_cast<int>(std::lround(px.y()))), colour,
                 marker, 14, 2);
}

void draw_instances(cv::Mat& image, const std::vector<Instance>& instances) {
  for (const Instance& instance : instances) {
    std::vector<std::vector<cv::Point>> outline;
    cv::findContours(instance.mask.clone(), outline, cv::RETR_EXTERNAL, cv::CHAIN_APPROX_NONE);
    cv::drawContours(image, outline, -1, cv::Scalar(255, 0, 255), 1);
    const std::string label = instance.class_name + " " + std::to_string(instance.score).substr(0, 4);
    cv::putText(image, label, instance.box_px.tl() + cv::Point(0, -4), cv::FONT_HERSHEY_SIMPLEX, 0.4,
                cv::Scalar(255, 0, 255), 1);
  }
}

}  // namespace

cv::Mat draw_overlay(const cv::Mat& color_bgr, const cv::Mat& depth, const cv::Mat& mask, const GraspPlan& plan,
                     const CameraIntrinsics& k, const std::vector<Instance>& instances) {
  cv::Mat image = color_bgr.empty() ? depth_picture(depth) : color_bgr.clone();
  draw_instances(image, instances);
  std::vector<std::vector<cv::Point>> outline;
  cv::findContours(mask.clone(), outline, cv::RETR_EXTERNAL, cv::CHAIN_APPROX_NONE);
  cv::drawContours(image, outline, -1, cv::Scalar(255, 255, 0), 1);
  draw_point(image, k, plan.target_camera.metres, cv::Scalar(0, 0, 255), cv::MARKER_CROSS);
  if (plan.contacts) {
    const auto& c = *plan.contacts;
    if (c.first_m.z() > 0.0 && c.second_m.z() > 0.0) {
      const Eigen::Vector2d a = project(k, c.first_m), b = project(k, c.second_m);
      cv::line(image, cv::Point2d(a.x(), a.y()), cv::Point2d(b.x(), b.y()), cv::Scalar(0, 255, 0), 1);
    }
    draw_point(image, k, c.first_m, cv::Scalar(0, 255, 0), cv::MARKER_DIAMOND);
    draw_point(image, k, c.second_m, cv::Scalar(0, 255, 0), cv::MARKER_DIAMOND);
  }
  const std::string label = kPlanStatusNames.name(plan.status) + "  width " +
                            std::to_string(plan.grasp_width_m * 100).substr(0, 4) + " cm  yaw " +
                            std::to_string(plan.grasp_yaw_deg).substr(0, 5) + " deg";
  cv::putText(image, label, cv::Point(8, 20), cv::FONT_HERSHEY_SIMPLEX, 0.55, cv::Scalar(0, 0, 0), 3);
  cv::putText(image, label, cv::Point(8, 20), cv::FONT_HERSHEY_SIMPLEX, 0.55, cv::Scalar(255, 255, 255), 1);
  return image;
}

PointCloud annotated_cloud(const GraspPlan& plan) {
  const PointCloud& source = plan.fused_cloud.empty() ? plan.object_cloud : plan.fused_cloud;
  PointCloud out;
  out.points_m = source.points_m;
  const std::size_t seen = plan.object_cloud.size();
  for (std::size_t i = 0; i < source.size(); ++i) {
    if (i >= seen) {
      out.colors_rgb.emplace_back(0.3f, 0.5f, 1.0f);
    } else {
      out.colors_rgb.push_back(plan.object_cloud.has_colors() ? plan.object_cloud.colors_rgb[i]
                                                              : Eigen::Vector3f(0.6f, 0.6f, 0.6f));
    }
  }
  for (std::size_t i : plan.candidates) out.colors_rgb[i] = Eigen::Vector3f(1.0f, 0.0f, 0.0f);
  if (plan.contacts) {
    out.colors_rgb[plan.contacts->first] = Eigen::Vector3f(0.0f, 1.0f, 0.0f);
    out.colors_rgb[plan.contacts->second] = Eigen::Vector3f(0.0f, 1.0f, 0.0f);
  }
  return out;
}

}  // namespace swoop
