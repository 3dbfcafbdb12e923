#pragma once
// The one check of the size an image payload declares, before any decoder allocates for it: every decoder
// (colour, PNG and RVL depth, zstd's declared size, image files) asks it.

namespace swoop {

struct DecodeLimits {
  int max_width_px = 4096;
  int max_height_px = 4096;
};

// Throws swoop::Error: corrupt_payload for an empty declared size, oversized_payload beyond the limits; `what`
// names the payload in the message.
void require_within(int width_px, int height_px, const DecodeLimits& limits, const char* what);

}  // namespace swoop
