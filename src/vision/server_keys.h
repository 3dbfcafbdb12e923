#pragma once
// The vision server's CurveZMQ keys as its configuration names them; app/server_key_options.h turns them into
// each link's security (curve/link_security.h).

#include <string>

#include "core/config_table.h"

namespace swoop {

// Where a CURVE server's keys are, as a configuration names them (the vision server's "security" section,
// docs/security.md "Keys"). Without curve_key every link is plain text.
struct LinkKeys {
  std::string curve_key;      // this server's secret certificate (swoop keys: NAME.key_secret)
  std::string curve_clients;  // a folder of the public certificates (NAME.key) of the camera and the bridge
  bool plain_frames = false;  // the frame link stays plain text: the original publisher cannot do CURVE
  bool plain_bridge = false;  // the bridge link stays plain text: the original bridge cannot do CURVE
};

// The "vision.security" section of the configuration.
const ConfigTable<LinkKeys>& link_keys_fields();
// Throws std::invalid_argument for a key without its clients' folder, or the folder without a key.
void require_key_and_clients(const LinkKeys& keys);

}  // namespace swoop
