#pragma once
// The CurveZMQ flags and settings of swoop's servers (`swoop vision`, `swoop record`): one secret key, the folder of
// the admitted clients' keys (docs/security.md, "Keys"); the clients' in app/peer_key_options.h.

#include <CLI/CLI.hpp>

#include "curve/link_security.h"
#include "vision/server_keys.h"

namespace swoop::app {

// `swoop record`: --curve-key, --curve-clients, both or neither (`swoop vision` has them as settings of
// vision.security). `checked` throws swoop::Error(invalid_argument) for one alone.
void add_server_key_options(CLI::App* cmd, LinkKeys& given);
LinkKeys checked(const LinkKeys& given);
// One allow-list per link, so each refusal is said on its own link. Throws the certificate readers' errors.
LinkSecurity frame_link_security(const LinkKeys& keys);
LinkSecurity bridge_link_security(const LinkKeys& keys);

}  // namespace swoop::app
