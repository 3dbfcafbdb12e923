#include "vision/server_keys.h"

#include <stdexcept>

namespace swoop {

void require_key_and_clients(const LinkKeys& k) {
  if (k.curve_key.empty() != k.curve_clients.empty()) {
    throw std::invalid_argument(
        "a CURVE server needs both its key and its clients (curve_key and curve_clients, or --curve-key and "
        "--curve-clients)");
  }
}

const ConfigTable<LinkKeys>& link_keys_fields() {
  static const ConfigTable<LinkKeys> table = [] {
    ConfigTable<LinkKeys> t;
    t.value("curve_key", "",
            "CurveZMQ: this server's secret certificate (swoop keys NAME: NAME.key_secret; empty: "
            "plain text)",
            &LinkKeys::curve_key)
        .value("curve_clients", "", "CurveZMQ: the folder of the admitted clients' public certificates (NAME.key)",
               &LinkKeys::curve_clients)
        .value("plain_frames", "", "the frame link in plain text (the original publisher cannot do CURVE)",
               &LinkKeys::plain_frames)
        .value("plain_bridge", "", "the bridge link in plain text (the original bridge cannot do CURVE)",
               &LinkKeys::plain_bridge)
        .check(require_key_and_clients);
    return t;
  }();
  return table;
}

}  // namespace swoop
