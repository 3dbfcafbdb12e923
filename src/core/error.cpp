#include "core/error.h"

namespace swoop {

const char* to_string(ErrorCode code) {
  switch (code) {
    case ErrorCode::file_not_found:
      return "file_not_found";
    case ErrorCode::unreadable_file:
      return "unreadable_file";
    case ErrorCode::unsupported_format:
      return "unsupported_format";
    case ErrorCode::malformed_json:
      return "malformed_json";
    case ErrorCode::invalid_config:
      return "invalid_config";
    case ErrorCode::size_mismatch:
      return "size_mismatch";
    case ErrorCode::empty_mask:
      return "empty_mask";
    case ErrorCode::no_valid_depth:
      return "no_valid_depth";
    case ErrorCode::invalid_argument:
      return "invalid_argument";
    case ErrorCode::truncated_payload:
      return "truncated_payload";
    case ErrorCode::corrupt_payload:
      return "corrupt_payload";
    case ErrorCode::oversized_payload:
      return "oversized_payload";
    case ErrorCode::socket_error:
      return "socket_error";
    case ErrorCode::peer_timeout:
      return "peer_timeout";
    case ErrorCode::stale_data:
      return "stale_data";
    case ErrorCode::malformed_message:
      return "malformed_message";
  }
  return "unknown";
}

Error::Error(ErrorCode code, const std::string& message) : std::runtime_error(message), code_(code) {}

}  // namespace swoop
