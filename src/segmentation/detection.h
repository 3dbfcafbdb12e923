#pragma once
// What a detector sees in a colour frame: a class and a box, no mask yet.

#include <opencv2/core.hpp>
#include <string>

namespace swoop {

struct Detection {
  std::string class_name;
  int class_id = -1;
  float score = 0.0f;  // in [0, 1]
  cv::Rect box_px;     // frame pixels, inside the frame
};

}  // namespace swoop
