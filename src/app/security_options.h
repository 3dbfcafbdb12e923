#pragma once
// The CurveZMQ flags of swoop's three processes (README, "Keys"). The vision
// server is the CURVE server on both its links (it holds one secret key and
// admits the camera's and the bridge's keys); the camera and the bridge are its
// clients, and know it by its public key.

#include <CLI/CLI.hpp>
#include <string>

#include "transport/link_security.h"

namespace swoop::app {

// `swoop camera`, `swoop bridge`: --curve-key and --curve-server, both or neither (plain text).
struct PeerKeyOptions {
  std::string own_certificate, server_certificate;
  // Throws swoop::Error(invalid_argument) for one of the two alone, and the certificate readers' errors.
  LinkSecurity security() const;
};
void add_peer_key_options(CLI::App* cmd, PeerKeyOptions& options);

// `swoop record`: --curve-key, --curve-clients, both or neither (`swoop vision` has them as settings of
// vision.security). `checked` throws swoop::Error(invalid_argument) for one alone.
void add_server_key_options(CLI::App* cmd, LinkKeys& given);
LinkKeys checked(const LinkKeys& given);
// One allow-list per link, so each refusal is said on its own link. Throws the certificate readers' errors.
LinkSecurity frame_link_security(const LinkKeys& keys);
LinkSecurity bridge_link_security(const LinkKeys& keys);

}  // namespace swoop::app
