#include "codec/decode_limits.h"

#include <string>

#include "core/error.h"

namespace swoop {

void require_within(int width, int height, const DecodeLimits& limits, const char* what) {
  if (width <= 0 || height <= 0) {
    throw Error(ErrorCode::corrupt_payload, std::string(what) + " declares an empty image");
  }
  if (width > limits.max_width_px || height > limits.max_height_px) {
    throw Error(ErrorCode::oversized_payload, std::string(what) + " declares " + std::to_string(width) + "x" +
                                                  std::to_string(height) + " pixels, beyond the limit of " +
                                                  std::to_string(limits.max_width_px) + "x" +
                                                  std::to_string(limits.max_height_px));
  }
}

}  // namespace swoop
