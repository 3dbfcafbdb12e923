#include "app/server_key_options.h"

#include "app/commands.h"

namespace swoop::app {

namespace {

LinkSecurity server_security(const LinkKeys& keys, bool plain) {
  if (keys.curve_key.empty() || plain) return PlainText{};
  return curve_server_from_files(keys.curve_key, keys.curve_clients);
}

}  // namespace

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
