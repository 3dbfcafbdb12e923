#pragma once
// Imperfect instance masks in the manner of Mask R-CNN's: the boundary moved
// in or out by a few pixels, made ragged, a leak into the background next to
// the object, a chunk missing. Seeded; each effect can be switched off.

#include <cstdint>
#include <opencv2/core.hpp>

namespace swoop {

struct MaskDegradation {
  int max_shift_px = 2;              // the boundary moves by a uniform whole number in [-max, +max]
  double ragged_amplitude_px = 1.5;  // smooth random in/out wobble of the boundary
  double ragged_scale_px = 6.0;      // its correlation length
  double leak_probability = 0.3;     // a blob grown out of the boundary into the background
  double leak_size = 0.25;           // its radius as a share of the mask's smaller bounding-box side
  double chunk_probability = 0.2;    // a blob cut out of the mask
  double chunk_size = 0.2;
};

// mask: CV_8UC1 (non-zero on the object). Returns a CV_8UC1 0/255 mask; an empty mask stays empty.
cv::Mat degrade_mask(const cv::Mat& mask, const MaskDegradation& model, std::uint32_t seed);

}  // namespace swoop
