#include "sim/sensor_model.h"

#include <cmath>
#include <limits>
#include <random>

namespace swoop {

namespace {

// The farthest depth among the 4-neighbours when it differs from `z` by more than the edge step, else 0.
float edge_partner(const cv::Mat& depth_m, int u, int v, float z, double step_m) {
  float partner = 0.0f;
  const int du[] = {1, -1, 0, 0}, dv[] = {0, 0, 1, -1};
  for (int i = 0; i < 4; ++i) {
    const int x = u + du[i], y = v + dv[i];
    if (x < 0 || y < 0 || x >= depth_m.cols || y >= depth_m.rows) continue;
    const float n = depth_m.at<float>(y, x);
    if (n > 0.0f && std::abs(n - z) > step_m && n > partner) partner = n;
  }
  return partner;
}

}  // namespace

double depth_sigma_m(const DepthSensorModel& m, double z, double focal_px) {
  return z * z * m.subpixel_sigma_px * m.noise_scale / (focal_px * m.baseline_m);
}

SensedFrame sense(const cv::Mat& color_bgr, const cv::Mat& depth_m, const CameraIntrinsics& k,
                  const DepthSensorModel& m, std::uint32_t seed) {
  std::mt19937 rng(seed);
  std::normal_distribution<double> unit(0.0, 1.0);
  std::uniform_real_distribution<double> chance(0.0, 1.0);
  SensedFrame out;
  out.depth = cv::Mat::zeros(depth_m.size(), CV_16UC1);
  const double max_units = std::numeric_limits<std::uint16_t>::max();
  for (int v = 0; v < depth_m.rows; ++v) {
    for (int u = 0; u < depth_m.cols; ++u) {
      double z = depth_m.at<float>(v, u);
      if (z <= 0.0) continue;
      const float partner = edge_partner(depth_m, u, v, static_cast<float>(z), m.edge_step_m);
      if (partner > 0.0f) {
        const double roll = chance(rng);
        if (roll < m.edge_missing * m.noise_scale) continue;
        if (roll < (m.edge_missing + m.edge_flying) * m.noise_scale) z += chance(rng) * (partner - z);
      }
      z += depth_sigma_m(m, z, k.fx_px) * unit(rng);
      if (z < m.min_range_m || z > m.max_range_m) continue;
      const double units = std::round(z / k.depth_scale_m_per_unit);
      if (units > 0.0 && units <= max_units) out.depth.at<std::uint16_t>(v, u) = static_cast<std::uint16_t>(units);
    }
  }
  cv::Mat noise(color_bgr.size(), CV_32FC3);
  cv::RNG colour_rng(seed);
  colour_rng.fill(noise, cv::RNG::NORMAL, 0.0, m.color_sigma * m.noise_scale);
  cv::Mat colour;
  color_bgr.convertTo(colour, CV_32FC3);
  colour += noise;
  colour.convertTo(out.color_bgr, CV_8UC3);
  return out;
}

}  // namespace swoop
