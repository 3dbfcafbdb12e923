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
  std::uniform_real_distribution<float> chance(0.0f, 1.0f);
  cv::Mat unit_noise(depth_m.size(), CV_32FC1);  // one standard normal per pixel, drawn in bulk
  cv::RNG(seed ^ 0x5bd1e995u).fill(unit_noise, cv::RNG::NORMAL, 0.0, 1.0);
  SensedFrame out;
  out.depth = cv::Mat::zeros(depth_m.size(), CV_16UC1);
  const double max_units = std::numeric_limits<std::uint16_t>::max();
  const double sigma_per_z2 = depth_sigma_m(m, 1.0, k.fx_px);
  const auto missing = static_cast<float>(m.edge_missing * m.noise_scale);
  const auto flying = static_cast<float>((m.edge_missing + m.edge_flying) * m.noise_scale);
  for (int v = 0; v < depth_m.rows; ++v) {
    const float* row = depth_m.ptr<float>(v);
    const float* noise = unit_noise.ptr<float>(v);
    auto* sensed = out.depth.ptr<std::uint16_t>(v);
    for (int u = 0; u < depth_m.cols; ++u) {
      double z = row[u];
      if (z <= 0.0) continue;
      const float partner = edge_partner(depth_m, u, v, row[u], m.edge_step_m);
      if (partner > 0.0f) {
        const float roll = chance(rng);
        if (roll < missing) continue;
        if (roll < flying) z += chance(rng) * (partner - z);
      }
      z += sigma_per_z2 * z * z * noise[u];
      if (z < m.min_range_m || z > m.max_range_m) continue;
      const double units = std::floor(z / k.depth_scale_m_per_unit + 0.5);
      if (units > 0.0 && units <= max_units) sensed[u] = static_cast<std::uint16_t>(units);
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
