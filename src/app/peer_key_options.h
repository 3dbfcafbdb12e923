#pragma once
// The CurveZMQ flags of swoop's three processes (docs/security.md, "Keys"). The vision
// server is the CURVE server on both its links (it holds one secret key and
// admits the camera's and the bridge's keys); the camera and the bridge are its
// clients, and know it by its public key.
// The clients' flags here; the servers' in app/server_key_options.h.

#include <CLI/CLI.hpp>
#include <string>

#include "curve/link_security.h"

namespace swoop::app {

// `swoop camera`, `swoop bridge`: --curve-key and --curve-server, both or neither (plain text).
struct PeerKeyOptions {
  std::string own_certificate, server_certificate;
  // Throws swoop::Error(invalid_argument) for one of the two alone, and the certificate readers' errors.
  LinkSecurity security() const;
};
void add_peer_key_options(CLI::App* cmd, PeerKeyOptions& options);

}  // namespace swoop::app
