#pragma once
// CurveZMQ key pairs in ZeroMQ's certificate files (czmq's zcert format, which
// pyzmq's zmq.auth and zauth read too): NAME.key holds the public key, to hand
// to peers; NAME.key_secret holds both keys, readable by its owner only. Keys
// are Z85 text, 40 characters for 32 bytes.

#include <optional>
#include <string>

namespace swoop {

struct CurveKeys {
  std::string public_key;  // Z85
  std::string secret_key;  // Z85; empty in a public certificate
};

// The 32 bytes of a Z85 CURVE key (40 characters); nothing for text that is not one.
std::optional<std::string> curve_key_bytes(const std::string& z85);

// A fresh key pair from libzmq (libsodium). Throws swoop::Error(socket_error) when libzmq has no CURVE.
CurveKeys generate_curve_keys();

// Writes DIR/NAME.key and DIR/NAME.key_secret (mode 0600); returns the two paths written.
// Throws swoop::Error(unreadable_file) when either cannot be written.
std::pair<std::string, std::string> write_curve_certificates(const std::string& dir, const std::string& name,
                                                             const CurveKeys& keys);

// The keys of a certificate file, public or secret. Throws swoop::Error: file_not_found, corrupt_payload for a
// file without a valid "public-key" (or with a "secret-key" that is not one).
CurveKeys read_curve_certificate(const std::string& path);

}  // namespace swoop
