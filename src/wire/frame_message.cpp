#include "wire/frame_message.h"

#include "codec/color_codec.h"
#include "core/clock.h"
#include "core/error.h"
#include "frame_header.pb.h"

namespace swoop {

namespace {

constexpr std::size_t kMaxHeaderBytes = 4096;

wire::DepthCodec to_wire(DepthCodec codec) {
  switch (codec) {
    case DepthCodec::png:
      return wire::DEPTH_PNG;
    case DepthCodec::rvl:
      return wire::DEPTH_RVL;
    case DepthCodec::rvl_zstd:
      return wire::DEPTH_RVL_ZSTD;
  }
  return wire::DEPTH_CODEC_UNSPECIFIED;
}

DepthCodec from_wire(wire::DepthCodec codec) {
  switch (codec) {
    case wire::DEPTH_PNG:
      return DepthCodec::png;
    case wire::DEPTH_RVL:
      return DepthCodec::rvl;
    case wire::DEPTH_RVL_ZSTD:
      return DepthCodec::rvl_zstd;
    default:
      throw Error(ErrorCode::corrupt_payload, "frame header names an unknown depth codec");
  }
}

void to_wire(const CameraIntrinsics& k, wire::Intrinsics& w) {
  w.set_width_px(static_cast<std::uint32_t>(k.width_px));
  w.set_height_px(static_cast<std::uint32_t>(k.height_px));
  w.set_fx_px(k.fx_px);
  w.set_fy_px(k.fy_px);
  w.set_cx_px(k.cx_px);
  w.set_cy_px(k.cy_px);
  w.set_depth_scale_m_per_unit(k.depth_scale_m_per_unit);
  w.set_distortion(kDistortionNames.name(k.distortion));
  for (double c : k.coeffs) w.add_coeffs(c);
}

CameraIntrinsics from_wire(const wire::Intrinsics& w, const DecodeLimits& limits) {
  if (w.width_px() > static_cast<std::uint32_t>(limits.max_width_px) ||
      w.height_px() > static_cast<std::uint32_t>(limits.max_height_px)) {
    throw Error(ErrorCode::oversized_payload, "frame header declares a camera beyond the size limit");
  }
  if (w.coeffs_size() != 5) throw Error(ErrorCode::corrupt_payload, "frame header needs 5 distortion coefficients");
  CameraIntrinsics k;
  k.width_px = static_cast<int>(w.width_px());
  k.height_px = static_cast<int>(w.height_px());
  k.fx_px = w.fx_px();
  k.fy_px = w.fy_px();
  k.cx_px = w.cx_px();
  k.cy_px = w.cy_px();
  k.depth_scale_m_per_unit = w.depth_scale_m_per_unit();
  for (int i = 0; i < 5; ++i) k.coeffs[static_cast<std::size_t>(i)] = w.coeffs(i);
  try {
    k.distortion = kDistortionNames.parse(w.distortion());
    validate(k);
  } catch (const std::invalid_argument& e) {
    throw Error(ErrorCode::corrupt_payload, std::string("frame header: ") + e.what());
  }
  return k;
}

void require_size(const cv::Mat& image, const CameraIntrinsics& k, const char* what) {
  if (image.cols != k.width_px || image.rows != k.height_px) {
    throw Error(ErrorCode::corrupt_payload, std::string(what) + " payload is " + std::to_string(image.cols) + "x" +
                                                std::to_string(image.rows) + " but the header says " +
                                                std::to_string(k.width_px) + "x" + std::to_string(k.height_px));
  }
}

wire::FrameHeader parse_header(const std::string& bytes) {
  wire::FrameHeader header;
  if (bytes.size() > kMaxHeaderBytes || !header.ParseFromString(bytes)) {
    throw Error(ErrorCode::corrupt_payload, "not a frame header");
  }
  return header;
}

}  // namespace

std::string restamp_frame_header(const std::string& bytes, const FrameTimes& times) {
  wire::FrameHeader header = parse_header(bytes);
  header.set_capture_time_ns(times.capture_ns);
  header.set_send_time_ns(times.send_ns != 0 ? times.send_ns : now_ns());  // after the codecs: they are "encode"
  return header.SerializeAsString();
}

FrameTimes frame_times_of(const std::string& bytes) {
  const wire::FrameHeader header = parse_header(bytes);
  return {header.capture_time_ns(), header.send_time_ns()};
}

FrameMessage encode_frame(const cv::Mat& color_bgr, const cv::Mat& depth, const CameraIntrinsics& intrinsics,
                          std::uint64_t sequence, const FrameTimes& times, const FrameOptions& options) {
  FrameMessage message;
  message.color = encode_color_jpeg(color_bgr, options.jpeg_quality);
  message.depth = encode_depth(depth, options.depth_codec);
  wire::FrameHeader header;
  header.set_protocol_version(kFrameProtocolVersion);
  header.set_sequence(sequence);
  header.set_capture_time_ns(times.capture_ns);
  header.set_send_time_ns(times.send_ns != 0 ? times.send_ns : now_ns());  // after the codecs: they are "encode"
  to_wire(intrinsics, *header.mutable_intrinsics());
  header.set_color_codec(wire::COLOR_JPEG);
  header.set_depth_codec(to_wire(options.depth_codec));
  header.set_color_bytes(message.color.size());
  header.set_depth_bytes(message.depth.size());
  header.SerializeToString(&message.header);
  return message;
}

DecodedFrame decode_frame(std::span<const std::uint8_t> header_bytes, std::span<const std::uint8_t> color,
                          std::span<const std::uint8_t> depth, const DecodeLimits& limits) {
  if (header_bytes.size() > kMaxHeaderBytes) throw Error(ErrorCode::oversized_payload, "frame header too large");
  wire::FrameHeader header;
  if (!header.ParseFromArray(header_bytes.data(), static_cast<int>(header_bytes.size()))) {
    throw Error(ErrorCode::corrupt_payload, "not a frame header");
  }
  if (header.protocol_version() != kFrameProtocolVersion) {
    throw Error(ErrorCode::corrupt_payload, "frame header of protocol version " +
                                                std::to_string(header.protocol_version()) + ", this side speaks " +
                                                std::to_string(kFrameProtocolVersion));
  }
  if (header.color_codec() != wire::COLOR_JPEG) {
    throw Error(ErrorCode::corrupt_payload, "frame header names an unknown colour codec");
  }
  if (header.color_bytes() != color.size() || header.depth_bytes() != depth.size()) {
    throw Error(ErrorCode::corrupt_payload, "payload sizes (" + std::to_string(color.size()) + ", " +
                                                std::to_string(depth.size()) + " bytes) disagree with the header (" +
                                                std::to_string(header.color_bytes()) + ", " +
                                                std::to_string(header.depth_bytes()) + ")");
  }
  if (!header.has_intrinsics()) throw Error(ErrorCode::corrupt_payload, "frame header lacks intrinsics");
  DecodedFrame frame;
  frame.sequence = header.sequence();
  frame.times = {header.capture_time_ns(), header.send_time_ns()};
  frame.intrinsics = from_wire(header.intrinsics(), limits);
  frame.depth_codec = from_wire(header.depth_codec());
  // Payloads may declare no more than the header's camera: a forged size is refused before it is decoded.
  const DecodeLimits own{frame.intrinsics.width_px, frame.intrinsics.height_px};
  frame.color_bgr = decode_color(color, own);
  frame.depth = decode_depth(depth, frame.depth_codec, own);
  require_size(frame.color_bgr, frame.intrinsics, "colour");
  require_size(frame.depth, frame.intrinsics, "depth");
  return frame;
}

}  // namespace swoop
