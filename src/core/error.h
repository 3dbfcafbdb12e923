#pragma once
// The one error type of swoop: a code a caller can branch on, and a message a
// person can act on (it names the file or value and the problem).

#include <stdexcept>
#include <string>

#include "core/enum_names.h"

namespace swoop {

enum class ErrorCode {
  file_not_found,
  unreadable_file,
  unsupported_format,
  malformed_json,
  invalid_config,
  size_mismatch,
  empty_mask,
  no_valid_depth,
  invalid_argument,
  truncated_payload,  // a compressed payload ends before its content does
  corrupt_payload,    // a payload that its decoder cannot make sense of, or whose checksum fails
  oversized_payload,  // a payload that declares more pixels or bytes than the configured limit
  socket_error,       // a network endpoint or operation refused: ZeroMQ's, Fast DDS's, the WebSocket server's
                      // (address in use, malformed endpoint, a peer's connection that cannot be made)
  peer_timeout,       // a peer did not answer within its deadline
  stale_data,         // a frame or pose older than the configured age
  malformed_message,  // a message with the wrong number of parts, or parts that disagree
};

inline constexpr EnumNames<ErrorCode, 16> kErrorCodeNames{{{{ErrorCode::file_not_found, "file_not_found"},
                                                            {ErrorCode::unreadable_file, "unreadable_file"},
                                                            {ErrorCode::unsupported_format, "unsupported_format"},
                                                            {ErrorCode::malformed_json, "malformed_json"},
                                                            {ErrorCode::invalid_config, "invalid_config"},
                                                            {ErrorCode::size_mismatch, "size_mismatch"},
                                                            {ErrorCode::empty_mask, "empty_mask"},
                                                            {ErrorCode::no_valid_depth, "no_valid_depth"},
                                                            {ErrorCode::invalid_argument, "invalid_argument"},
                                                            {ErrorCode::truncated_payload, "truncated_payload"},
                                                            {ErrorCode::corrupt_payload, "corrupt_payload"},
                                                            {ErrorCode::oversized_payload, "oversized_payload"},
                                                            {ErrorCode::socket_error, "socket_error"},
                                                            {ErrorCode::peer_timeout, "peer_timeout"},
                                                            {ErrorCode::stale_data, "stale_data"},
                                                            {ErrorCode::malformed_message, "malformed_message"}}},
                                                          "error code"};

class Error : public std::runtime_error {
 public:
  Error(ErrorCode code, const std::string& message);
  ErrorCode code() const { return code_; }

 private:
  ErrorCode code_;
};

}  // namespace swoop
