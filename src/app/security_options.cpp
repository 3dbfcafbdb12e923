#include "app/security_options.h"

#include "app/commands.h"
#include "core/error.h"

namespace swoop::app {

namespace {

LinkSecurity server_security(const LinkKeys& keys, bool plain) {
  if (keys.curve_key.empty() || plain) return PlainText{};
  return curve_server_from_files(keys.curve_key, keys.curve_clients);
}

}  // namespace

LinkSecurity PeerKeyOptions::security() const {
  if (own_certificate.empty() && server_certificate.empty()) return PlainText{};
  if (own_certificate.empty() || server_certificate.empty()) {
    throw Error(ErrorCode::invalid_argument, "--curve-key and --curve-server go together");
  }
  return curve_client_from_files(own_certificate, server_certificate);
}

void add_peer_key_options(CLI::App* cmd, PeerKeyOptions& o) {
  cmd->add_option("--curve-key", o.own_certificate,
                  "CurveZMQ: this end's secret certificate (swoop keys NAME: NAME.key_secret); its NAME.key goes "
                  "into the vision server's --curve-clients folder");
  cmd->add_option("--curve-server", o.server_certificate,
                  "CurveZMQ: the vision server's public certificate (NAME.key); without both flags, plain text");
}

void add_server_key_options(CLI::App* cmd, LinkKeys& k) {
  cmd->add_option("--curve-key", k.curve_key,
                  "CurveZMQ: this server's secret certificate (swoop keys NAME: NAME.key_secret; none: plain text)");
  cmd->add_option("--curve-clients", k.curve_clients,
                  "CurveZMQ: the folder of the public certificates (NAME.key) of the clients admitted");
}

LinkKeys checked(const LinkKeys& given) {
  return parse_or_fail([&] {
    require_key_and_clients(given);
    return given;
  });
}

LinkSecurity frame_link_security(const LinkKeys& keys) { return server_security(keys, keys.plain_frames); }
LinkSecurity bridge_link_security(const LinkKeys& keys) { return server_security(keys, keys.plain_bridge); }

}  // namespace swoop::app
