#include "app/peer_key_options.h"

#include "core/error.h"

namespace swoop::app {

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

}  // namespace swoop::app
