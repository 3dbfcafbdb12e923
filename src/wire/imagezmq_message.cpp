#include "wire/imagezmq_message.h"

#include <nlohmann/json.hpp>

#include "core/error.h"

namespace swoop {

namespace {

constexpr std::size_t kMaxHeaderBytes = 4096;

// pyzmq's send_json uses json.dumps defaults: ", " and ": " separators.
std::string python_json(const nlohmann::ordered_json& j) {
  std::string out = j.dump();
  std::string spaced;
  bool in_string = false;
  for (std::size_t i = 0; i < out.size(); ++i) {
    const char c = out[i];
    spaced += c;
    if (c == '"' && (i == 0 || out[i - 1] != '\\')) in_string = !in_string;
    if (!in_string && (c == ':' || c == ',')) spaced += ' ';
  }
  return spaced;
}

}  // namespace

constexpr const char* kFrameKey = "swoop_frame";

std::string imagezmq_jpg_header(const std::string& msg, std::optional<std::uint64_t> frame) {
  nlohmann::ordered_json j{{"msg", msg}};
  if (frame) j[kFrameKey] = *frame;
  return python_json(j);
}

std::string imagezmq_image_header(const std::string& msg, const std::string& dtype, const std::vector<int>& shape) {
  return python_json({{"msg", msg}, {"dtype", dtype}, {"shape", shape}});
}

ImagezmqHeader parse_imagezmq_header(const std::string& frame) {
  if (frame.size() > kMaxHeaderBytes) {
    throw Error(ErrorCode::oversized_payload, "imagezmq header of " + std::to_string(frame.size()) + " bytes");
  }
  nlohmann::json j;
  try {
    j = nlohmann::json::parse(frame);
  } catch (const nlohmann::json::exception&) {  // parse_error, and out_of_range for numbers like 1e999
    throw Error(ErrorCode::corrupt_payload, "imagezmq header is not JSON");
  }
  if (!j.is_object() || !j.contains("msg")) throw Error(ErrorCode::corrupt_payload, "imagezmq header lacks \"msg\"");
  ImagezmqHeader header;
  header.msg = j["msg"].is_string() ? j["msg"].get<std::string>() : j["msg"].dump();
  if (j.contains(kFrameKey)) {
    if (!j[kFrameKey].is_number_unsigned()) throw Error(ErrorCode::corrupt_payload, "imagezmq frame number is not one");
    header.frame = j[kFrameKey].get<std::uint64_t>();
  }
  if (j.contains("dtype")) {
    if (!j["dtype"].is_string()) throw Error(ErrorCode::corrupt_payload, "imagezmq \"dtype\" is not a string");
    header.dtype = j["dtype"].get<std::string>();
    if (!j.contains("shape") || !j["shape"].is_array() || j["shape"].size() > 4) {
      throw Error(ErrorCode::corrupt_payload, "imagezmq image header lacks a \"shape\" list of at most 4 sizes");
    }
    for (const auto& d : j["shape"]) {
      if (!d.is_number_unsigned() || d.get<std::uint64_t>() > 1u << 16) {
        throw Error(ErrorCode::corrupt_payload, "imagezmq \"shape\" holds something other than a size");
      }
      header.shape.push_back(d.get<int>());
    }
  }
  return header;
}

std::size_t imagezmq_image_bytes(const ImagezmqHeader& header) {
  static const std::pair<const char*, std::size_t> kSizes[] = {
      {"uint8", 1}, {"int8", 1}, {"uint16", 2}, {"int16", 2}, {"float32", 4}, {"int32", 4}, {"float64", 8}};
  std::size_t element = 0;
  for (const auto& [name, size] : kSizes) {
    if (header.dtype && *header.dtype == name) element = size;
  }
  if (element == 0) throw Error(ErrorCode::corrupt_payload, "imagezmq dtype '" + header.dtype.value_or("") + "'");
  std::size_t bytes = element;
  for (int d : header.shape) bytes *= static_cast<std::size_t>(d);
  return bytes;
}

}  // namespace swoop
