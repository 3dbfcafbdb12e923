#pragma once
// imagezmq's two-frame messages (REFERENCE.md, wire protocol 2): frame 1 is a JSON
// header, frame 2 the bytes. send_jpg: {"msg": msg} and encoded bytes (JPEG colour,
// 16-bit PNG depth); send_image: {"msg": msg, "dtype": "uint8", "shape": [480, 640, 3]}
// and the raw C-order array.

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

namespace swoop {

struct ImagezmqHeader {
  std::string msg;  // a non-string msg (one version sent a float timestamp) is kept as its JSON text
  // swoop's senders tag a colour message and its depth message with the same number, so that a receiver pairs
  // them by content; the original hub ignores the key.
  std::optional<std::uint64_t> frame;
  std::optional<std::string> dtype;  // send_image only
  std::vector<int> shape;            // send_image only
  bool is_raw_image() const { return dtype.has_value(); }
};

// The header frame exactly as imagezmq (pyzmq's json dump, spaces after : and ,) writes it, with swoop's
// "swoop_frame" key when a frame number is given.
std::string imagezmq_jpg_header(const std::string& msg, std::optional<std::uint64_t> frame = std::nullopt);
std::string imagezmq_image_header(const std::string& msg, const std::string& dtype, const std::vector<int>& shape);

// Accepts any JSON spacing. Throws swoop::Error(corrupt_payload) for malformed JSON, a missing "msg",
// a dtype that is not a string or a shape that is not a list of non-negative integers;
// oversized_payload for a header over 4 KiB.
ImagezmqHeader parse_imagezmq_header(const std::string& frame);

// Bytes a raw send_image array must have: the product of the shape times the dtype's size.
// Throws swoop::Error(corrupt_payload) for unknown dtypes.
std::size_t imagezmq_image_bytes(const ImagezmqHeader& header);

}  // namespace swoop
