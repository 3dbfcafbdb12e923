#pragma once
// How one link is secured. CurveZMQ (RFC 26) authenticates both ends and
// encrypts every byte after the handshake: the server proves it holds the
// secret key the client was given the public half of; the client's key is
// checked against the server's allow-list (client_allow_list.h). The CURVE
// roles are independent of which end binds. Plain text stays for the
// original bridge and publisher, which cannot do CURVE: anyone on the network
// can then send, read and answer in their place, and swoop says so at start.

#include <memory>
#include <string>
#include <variant>

#include "core/config_table.h"
#include "transport/client_allow_list.h"
#include "transport/curve_certificate.h"
#include "transport/zmtp_inspector.h"

namespace swoop {

struct PlainText {};

struct CurveServer {
  CurveKeys keys;                            // this end's pair (the secret is what proves it is this end)
  std::shared_ptr<ClientAllowList> clients;  // who may connect
};

struct CurveClient {
  CurveKeys keys;                 // this end's pair (its public half is on the server's allow-list)
  std::string server_public_key;  // Z85: a server without the matching secret is never talked to
};

using LinkSecurity = std::variant<PlainText, CurveServer, CurveClient>;

ZmtpMechanism mechanism_of(const LinkSecurity& security);
// "plain text", "CURVE server (3 allowed clients)", "CURVE client of server key rq:A...".
std::string describe(const LinkSecurity& security);

// Where a CURVE server's keys are, as a configuration names them (the vision server's "security" section, README
// "Keys"). Without curve_key every link is plain text.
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

// What a process says at start about a link in plain text on TCP ("WARNING: the frame link tcp://... is PLAIN
// TEXT ...: <risk>. ..."); empty for CURVE and for links that stay on this machine (ipc, inproc).
std::string plain_text_warning(const std::string& link, const std::string& endpoint, const LinkSecurity& security,
                               const std::string& risk);

// From certificate files (swoop keys): own_certificate must be NAME.key_secret. Throws swoop::Error:
// invalid_config for a certificate without its secret key, and the readers' errors.
CurveServer curve_server_from_files(const std::string& own_certificate, const std::string& clients_dir);
CurveClient curve_client_from_files(const std::string& own_certificate, const std::string& server_certificate);

// Sets the socket's ZMQ_CURVE_* options (and its ZAP domain on a server). Throws swoop::Error(socket_error).
void apply_security(void* zmq_socket, const LinkSecurity& security);

}  // namespace swoop
