#pragma once
// The one error type of swoop: a code a caller can branch on, and a message a
// person can act on (it names the file or value and the problem).

#include <stdexcept>
#include <string>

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
  socket_error,       // ZeroMQ refused an endpoint or an operation (address in use, malformed endpoint)
  peer_timeout,       // a peer did not answer within its deadline
  stale_data,         // a frame or pose older than the configured age
  malformed_message,  // a message with the wrong number of parts, or parts that disagree
};

const char* to_string(ErrorCode code);

class Error : public std::runtime_error {
 public:
  Error(ErrorCode code, const std::string& message);
  ErrorCode code() const { return code_; }

 private:
  ErrorCode code_;
};

}  // namespace swoop
