#include "cloud/rgbd_to_cloud.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstring>
#include <sstream>

#include "core/cpu_dispatch.h"
#include "core/error.h"

namespace swoop {

namespace {

using MaskSpan = MaskedCloudBuilder::MaskSpan;
constexpr int kMaskWord = 8;
constexpr int kMaskBlock = 4 * kMaskWord;

std::uint64_t bytes_at(const std::uint8_t* bytes) {
  std::uint64_t word;
  std::memcpy(&word, bytes, sizeof word);
  return word;
}

// Pixels [u_begin, u_end) of row v join the last span when they follow it.
void add_pixels(std::vector<MaskSpan>& spans, int v, int u_begin, int u_end) {
  if (!spans.empty() && spans.back().v == v && spans.back().u_end == u_begin) {
    spans.back().u_end = u_end;
  } else {
    spans.push_back({v, u_begin, u_end});
  }
}

// Runs of a row's pixels that cover every object pixel, in image order: the
// 8-pixel words of the mask that hold one. Most of a frame is background, so
// the mask is read 32 bytes at a time with one test for them.
std::vector<MaskSpan> object_spans(const cv::Mat& mask) {
  std::vector<MaskSpan> spans;
  for (int v = 0; v < mask.rows; ++v) {
    const auto* row = mask.ptr<std::uint8_t>(v);
    int u = 0;
    for (; u + kMaskBlock <= mask.cols; u += kMaskBlock) {
      const std::uint64_t w[4] = {bytes_at(row + u), bytes_at(row + u + 8), bytes_at(row + u + 16),
                                  bytes_at(row + u + 24)};
      if ((w[0] | w[1] | w[2] | w[3]) == 0) continue;
      for (int j = 0; j < 4; ++j) {
        if (w[j] != 0) add_pixels(spans, v, u + j * kMaskWord, u + (j + 1) * kMaskWord);
      }
    }
    for (; u < mask.cols; u += kMaskWord) {
      const int end = std::min(u + kMaskWord, mask.cols);
      if (std::any_of(row + u, row + end, [](std::uint8_t m) { return m != 0; })) add_pixels(spans, v, u, end);
    }
  }
  return spans;
}

// c / 255.0f for every byte value: the same floats as the division, without
// three divisions per point.
const std::array<float, 256>& unit_channel() {
  static const std::array<float, 256> table = [] {
    std::array<float, 256> t{};
    for (int c = 0; c < 256; ++c) t[static_cast<std::size_t>(c)] = static_cast<float>(c) / 255.0f;
    return t;
  }();
  return table;
}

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
SWOOP_AVX2_CLONE void MaskedCloudBuilder::collect(const RayTable& rays, const cv::Mat& depth, const cv::Mat& mask,
                                                  const cv::Mat& color, const std::vector<MaskSpan>& spans,
                                                  PointCloud& out) const {
  const double scale = std::is_floating_point_v<DepthT> ? 1.0 : intrinsics().depth_scale_m_per_unit;
  const int width = intrinsics().width_px;
  const std::array<float, 256>& unit = unit_channel();
  // Raw pointers: through the vectors, every store would make the compiler reload their data pointers.
  Eigen::Vector3d* points = out.points_m.data();
  std::int32_t* pixels = out.pixel_index.data();
  Eigen::Vector3f* colors = out.colors_rgb.data();
  std::size_t n = 0;
  for (const MaskSpan& span : spans) {
    const auto* mask_row = mask.ptr<std::uint8_t>(span.v);
    const auto* depth_row = depth.ptr<DepthT>(span.v);
    const auto* color_row = color.empty() ? nullptr : color.ptr<cv::Vec3b>(span.v);
    for (int u = span.u_begin; u < span.u_end; ++u) {
      const double z = static_cast<double>(depth_row[u]) * scale;
      // One branch for the four tests (& not &&: mask edges and depth holes would
      // mispredict each); written so that NaN fails.
      if (!((mask_row[u] != 0) & (depth_row[u] != 0) & (z >= range_.min_m) & (z <= range_.max_m))) continue;
      const int index = span.v * width + u;
      points[n] = rays.point_m(index, z);
      pixels[n] = index;
      if (color_row) {
        const cv::Vec3b& bgr = color_row[u];
        colors[n] = Eigen::Vector3f(unit[bgr[2]], unit[bgr[1]], unit[bgr[0]]);
      }
      ++n;
    }
  }
  out.points_m.resize(n);
  out.pixel_index.resize(n);
  if (!color.empty()) out.colors_rgb.resize(n);
}

PointCloud MaskedCloudBuilder::build(const cv::Mat& depth, const cv::Mat& mask, const cv::Mat& color_bgr) const {
  check_frame_sizes(intrinsics(), depth, mask, color_bgr);
  const std::vector<MaskSpan> spans = object_spans(mask);
  if (spans.empty()) throw Error(ErrorCode::empty_mask, "mask has no object pixels");
  // Sized for every pixel of the spans and cut to the kept ones after: no capacity check per point.
  std::size_t most = 0;
  for (const MaskSpan& span : spans) most += static_cast<std::size_t>(span.u_end - span.u_begin);
  PointCloud cloud;
  cloud.points_m.resize(most);
  cloud.pixel_index.resize(most);
  if (!color_bgr.empty()) cloud.colors_rgb.resize(most);
  const std::shared_ptr<const RayTable> rays = shared_ray_table(intrinsics_);
  if (depth.type() == CV_16UC1) {
    collect<std::uint16_t>(*rays, depth, mask, color_bgr, spans, cloud);
  } else {
    collect<float>(*rays, depth, mask, color_bgr, spans, cloud);
  }
  if (cloud.empty()) {
    throw Error(ErrorCode::no_valid_depth, "no pixel of the mask has a valid depth in [" +
                                               std::to_string(range_.min_m) + ", " + std::to_string(range_.max_m) +
                                               "] m");
  }
  return cloud;
}

}  // namespace swoop
