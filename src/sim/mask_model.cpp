#include "sim/mask_model.h"

#include <opencv2/imgproc.hpp>
#include <random>

namespace swoop {

namespace {

cv::Mat shifted(const cv::Mat& mask, int shift_px) {
  if (shift_px == 0) return mask.clone();
  const cv::Mat kernel =
      cv::getStructuringElement(cv::MORPH_ELLIPSE, {2 * std::abs(shift_px) + 1, 2 * std::abs(shift_px) + 1});
  cv::Mat out;
  if (shift_px > 0) {
    cv::dilate(mask, out, kernel);
  } else {
    cv::erode(mask, out, kernel);
  }
  return out;
}

// Inside where the signed distance to the boundary plus a smooth noise field is positive.
cv::Mat ragged(const cv::Mat& mask, double amplitude_px, double scale_px, std::mt19937& rng) {
  if (amplitude_px <= 0.0) return mask;
  cv::Mat inside, outside;
  cv::distanceTransform(mask, inside, cv::DIST_L2, 3);
  cv::distanceTransform(255 - mask, outside, cv::DIST_L2, 3);
  cv::Mat field(mask.size(), CV_32FC1);
  cv::RNG noise(rng());
  noise.fill(field, cv::RNG::NORMAL, 0.0, 1.0);
  cv::GaussianBlur(field, field, {0, 0}, scale_px);
  double lo = 0, hi = 0;
  cv::minMaxLoc(field, &lo, &hi);
  const double spread = std::max(std::abs(lo), std::abs(hi));
  if (spread > 0) field *= amplitude_px / spread;
  const cv::Mat signed_distance = inside - outside;
  return (signed_distance + field) > 0.5;
}

// A filled ellipse centred on a random pixel of `where`, of radius `share` of the mask's smaller side.
cv::Mat blob(const cv::Mat& where, const cv::Rect& box, double share, std::mt19937& rng) {
  std::vector<cv::Point> pixels;
  cv::findNonZero(where, pixels);
  cv::Mat out = cv::Mat::zeros(where.size(), CV_8UC1);
  if (pixels.empty()) return out;
  const cv::Point centre = pixels[std::uniform_int_distribution<std::size_t>(0, pixels.size() - 1)(rng)];
  const double radius = std::max(2.0, share * std::min(box.width, box.height));
  std::uniform_real_distribution<double> aspect(0.5, 1.5), angle(0.0, 180.0);
  cv::ellipse(out, centre, cv::Size(static_cast<int>(radius * aspect(rng)), static_cast<int>(radius * aspect(rng))),
              angle(rng), 0, 360, cv::Scalar(255), cv::FILLED);
  return out;
}

cv::Mat degrade_within(const cv::Mat& mask, const MaskDegradation& m, std::uint32_t seed) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> chance(0.0, 1.0);
  const cv::Rect box = cv::boundingRect(mask);
  const int shift = std::uniform_int_distribution<int>(-m.max_shift_px, m.max_shift_px)(rng);
  cv::Mat out = ragged(shifted(mask, shift), m.ragged_amplitude_px, m.ragged_scale_px, rng);
  if (chance(rng) < m.leak_probability) {
    cv::Mat boundary;
    cv::morphologyEx(mask, boundary, cv::MORPH_GRADIENT, cv::Mat());
    out |= blob(boundary, box, m.leak_size, rng);
  }
  if (chance(rng) < m.chunk_probability) out &= ~blob(mask, box, m.chunk_size, rng);
  return out;
}

}  // namespace

cv::Mat degrade_mask(const cv::Mat& mask_in, const MaskDegradation& m, std::uint32_t seed) {
  cv::Mat full = mask_in != 0;
  if (cv::countNonZero(full) == 0) return full;
  // Work on the mask's neighbourhood only: every effect stays within a leak's reach of the object.
  const cv::Rect object = cv::boundingRect(full);
  const int reach = static_cast<int>(m.max_shift_px + 3 * m.ragged_amplitude_px +
                                     2.0 * (m.leak_size + 0.5) * std::min(object.width, object.height)) +
                    4;
  const cv::Rect roi =
      cv::Rect(object.x - reach, object.y - reach, object.width + 2 * reach, object.height + 2 * reach) &
      cv::Rect(0, 0, full.cols, full.rows);
  cv::Mat result = cv::Mat::zeros(full.size(), CV_8UC1);
  degrade_within(full(roi).clone(), m, seed).copyTo(result(roi));
  return result;
}

}  // namespace swoop
