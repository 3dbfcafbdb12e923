// libFuzzer target: the bridge's Detection decoders, the imagezmq header and the native frame header
// on arbitrary bytes (see fuzz_depth_decoders.cpp). The first byte splits the
// input between the header and two payloads, so all three get exercised.

#include <cstdint>
#include <span>

#include "core/error.h"
#include "wire/detection_message.h"
#include "wire/frame_message.h"
#include "wire/imagezmq_message.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::span<const std::uint8_t> all(data, size);
  try {
    swoop::decode_pose(all);
  } catch (const swoop::Error&) {
  }
  try {
    swoop::decode_reply(all);
  } catch (const swoop::Error&) {
  }
  try {
    const auto header = swoop::parse_imagezmq_header(std::string(reinterpret_cast<const char*>(data), size));
    if (header.is_raw_image()) swoop::imagezmq_image_bytes(header);
  } catch (const swoop::Error&) {
  }
  if (size < 2) return 0;
  const std::size_t header_end = 1 + data[0] % (size - 1);
  const std::size_t color_end = header_end + (size - header_end) / 2;
  try {
    swoop::decode_frame(all.subspan(1, header_end - 1), all.subspan(header_end, color_end - header_end),
                        all.subspan(color_end), swoop::DecodeLimits{512, 512});
  } catch (const swoop::Error&) {
  }
  return 0;
}
