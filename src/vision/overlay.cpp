#include "vision/overlay.h"

#include <cmath>
#include <opencv2/imgproc.hpp>
#include <optional>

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

constexpr SceneColor kInstanceColor{1, 0, 1, 1}, kTargetOutlineColor{0, 1, 1, 1}, kTargetColor{1, 0, 0, 1},
    kContactColor{0, 1, 0, 1}, kTextColor{1, 1, 1, 1}, kTextBackground{0, 0, 0, 0.6};

// OpenCV's pixel (centre at the integer) -> the annotations' (origin at the first pixel's corner), and back.
ImagePoint image_point(double x, double y) { return {x + 0.5, y + 0.5}; }
cv::Point cv_point(const ImagePoint& p) {
  return {static_cast<int>(std::lround(p.x_px - 0.5)), static_cast<int>(std::lround(p.y_px - 0.5))};
}
cv::Scalar bgr(const SceneColor& c) { return {c.b * 255.0, c.g * 255.0, c.r * 255.0}; }

std::optional<ImagePoint> projected(const CameraIntrinsics& k, const Eigen::Vector3d& p) {
  if (p.z() <= 0.0) return std::nullopt;
  const Eigen::Vector2d px = project(k, p);
  return image_point(px.x(), px.y());
}

void add_outlines(ImageMarks& marks, const cv::Mat& mask, const SceneColor& color) {
  if (mask.empty()) return;
  std::vector<std::vector<cv::Point>> outlines;
  cv::findContours(mask.clone(), outlines, cv::RETR_EXTERNAL, cv::CHAIN_APPROX_SIMPLE);
  for (const auto& outline : outlines) {
    ImagePolyline line{{}, true, 1.0, color};
    for (const cv::Point& p : outline) line.points.push_back(image_point(p.x, p.y));
    marks.lines.push_back(std::move(line));
  }
}

void add_plan(ImageMarks& marks, const GraspPlan& plan, const CameraIntrinsics& k) {
  if (auto target = projected(k, plan.target_camera.metres))
    marks.circles.push_back({*target, 12.0, 2.0, kTargetColor});
  if (!plan.contacts) return;
  const auto a = projected(k, plan.contacts->first_m), b = projected(k, plan.contacts->second_m);
  if (a && b) marks.lines.push_back({{*a, *b}, false, 1.0, kContactColor});
  for (const auto& c : {a, b}) {
    if (c) marks.circles.push_back({*c, 10.0, 2.0, kContactColor});
  }
}

double font_scale(double font_size_px) { return font_size_px / 22.0; }  // FONT_HERSHEY_SIMPLEX's cap height

void draw(cv::Mat& image, const ImageMarks& marks) {
  for (const ImagePolyline& l : marks.lines) {
    std::vector<cv::Point> points;
    for (const ImagePoint& p : l.points) points.push_back(cv_point(p));
    cv::polylines(image, points, l.closed, bgr(l.color), static_cast<int>(l.thickness_px));
  }
  for (const ImageCircle& c : marks.circles) {
    cv::circle(image, cv_point(c.centre), static_cast<int>(c.diameter_px / 2), bgr(c.color),
               static_cast<int>(c.thickness_px));
  }
  for (const ImageText& t : marks.texts) {
    const cv::Point at = cv_point(t.position) + cv::Point(0, static_cast<int>(t.font_size_px));
    if (t.background.a > 0.0) {
      cv::putText(image, t.text, at, cv::FONT_HERSHEY_SIMPLEX, font_scale(t.font_size_px), bgr(t.background), 3);
    }
    cv::putText(image, t.text, at, cv::FONT_HERSHEY_SIMPLEX, font_scale(t.font_size_px), bgr(t.color), 1);
  }
}

}  // namespace

ImageMarks overlay_marks(const cv::Mat& mask, const GraspPlan& plan, const CameraIntrinsics& k,
                         const std::vector<Instance>& instances) {
  ImageMarks marks;
  for (const Instance& instance : instances) {
    add_outlines(marks, instance.mask, kInstanceColor);
    const std::string label = instance.class_name + " " + std::to_string(instance.score).substr(0, 4);
    const cv::Point corner = instance.box_px.tl();
    marks.texts.push_back({image_point(corner.x, corner.y - 13), label, 9.0, kInstanceColor});
  }
  add_outlines(marks, mask, kTargetOutlineColor);
  add_plan(marks, plan, k);
  const std::string status = kPlanStatusNames.name(plan.status) + "  width " +
                             std::to_string(plan.grasp_width_m * 100).substr(0, 4) + " cm  yaw " +
                             std::to_string(plan.grasp_yaw_deg).substr(0, 5) + " deg";
  marks.texts.push_back({image_point(8, 8), status, 12.0, kTextColor, kTextBackground});
  return marks;
}

cv::Mat draw_overlay(const cv::Mat& color_bgr, const cv::Mat& depth, const ImageMarks& marks) {
  cv::Mat image = color_bgr.empty() ? depth_picture(depth) : color_bgr.clone();
  draw(image, marks);
  return image;
}

cv::Mat draw_overlay(const cv::Mat& color_bgr, const cv::Mat& depth, const cv::Mat& mask, const GraspPlan& plan,
                     const CameraIntrinsics& k, const std::vector<Instance>& instances) {
  return draw_overlay(color_bgr, depth, overlay_marks(mask, plan, k, instances));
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
