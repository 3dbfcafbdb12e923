#include "cloud/rgbd_to_cloud.h"

#include <cmath>
#include <opencv2/imgproc.hpp>
#include <sstream>

#include "core/error.h"

namespace swoop {

namespace {

std::string size_text(const cv::Mat& m) {
  std::ostringstream s;
  s << m.cols << "x" << m.rows;
  return s.str();
}

void require_size(const cv::Mat& m, int width, int height, const char* what) {
  if (m.cols != width || m.rows != height) {
    throw Error(ErrorCode::size_mismatch, std::string(what) + " is " + size_text(m) + " but the intrinsics say " +
                                              std::to_string(width) + "x" + std::to_string(height));
  }
}

}  // namespace

void check_frame_sizes(const CameraIntrinsics& k, const cv::Mat& depth, const cv::Mat& mask, const cv::Mat& color_bgr) {
  if (depth.type() != CV_16UC1 && depth.type() != CV_32FC1) {
    throw Error(ErrorCode::invalid_argument, "depth image must be 16-bit single channel or 32-bit float metres");
  }
  if (mask.type() != CV_8UC1) throw Error(ErrorCode::invalid_argument, "mask must be 8-bit single channel");
  if (!color_bgr.empty() && color_bgr.type() != CV_8UC3) {
    throw Error(ErrorCode::invalid_argument, "colour image must be 8-bit, 3 channels");
  }
  require_size(depth, k.width_px, k.height_px, "depth image");
  require_size(mask, k.width_px, k.height_px, "mask");
  if (!color_bgr.empty()) require_size(color_bgr, k.width_px, k.height_px, "colour image");
}

MaskedCloudBuilder::MaskedCloudBuilder(const CameraIntrinsics& intrinsics, DepthRange range)
    : intrinsics_(intrinsics), range_(range) {
  validate(intrinsics_);
}

template <class DepthT>
void MaskedCloudBuilder::collect(const RayTable& rays, const cv::Mat& depth, const cv::Mat& mask, const cv::Mat& color,
                                 const cv::Rect& box, PointCloud& out) const {
  const double scale = std::is_floating_point_v<DepthT> ? 1.0 : intrinsics().depth_scale_m_per_unit;
  const int width = intrinsics().width_px;
  for (int v = box.y; v < box.y + box.height; ++v) {
    const auto* mask_row = mask.ptr<std::uint8_t>(v);
    const auto* depth_row = depth.ptr<DepthT>(v);
    const auto* color_row = color.empty() ? nullptr : color.ptr<cv::Vec3b>(v);
    for (int u = box.x; u < box.x + box.width; ++u) {
      if (mask_row[u] == 0 || depth_row[u] == 0) continue;
      const double z = static_cast<double>(depth_row[u]) * scale;
      // Written so that NaN fails the test.
      if (!(z >= range_.min_m && z <= range_.max_m)) continue;
      const int index = v * width + u;
      out.points_m.push_back(rays.point_m(index, z));
      out.pixel_index.push_back(index);
      if (color_row) {
        const cv::Vec3b& bgr = color_row[u];
        out.colors_rgb.emplace_back(bgr[2] / 255.0f, bgr[1] / 255.0f, bgr[0] / 255.0f);
      }
    }
  }
}

PointCloud MaskedCloudBuilder::build(const cv::Mat& depth, const cv::Mat& mask, const cv::Mat& color_bgr) const {
  check_frame_sizes(intrinsics(), depth, mask, color_bgr);
  const cv::Rect box = cv::boundingRect(mask);
  if (box.area() == 0) throw Error(ErrorCode::empty_mask, "mask has no object pixels");
  PointCloud cloud;
  cloud.reserve(static_cast<std::size_t>(box.area()));
  const std::shared_ptr<const RayTable> rays = shared_ray_table(intrinsics_);
  if (depth.type() == CV_16UC1) {
    collect<std::uint16_t>(*rays, depth, mask, color_bgr, box, cloud);
  } else {
    collect<float>(*rays, depth, mask, color_bgr, box, cloud);
  }
  if (cloud.empty()) {
    throw Error(ErrorCode::no_valid_depth, "no pixel of the mask has a valid depth in [" +
                                               std::to_string(range_.min_m) + ", " + std::to_string(range_.max_m) +
                                               "] m");
  }
  return cloud;
}

}  // namespace swoop
