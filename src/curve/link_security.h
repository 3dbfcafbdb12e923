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

#include "curve/client_allow_list.h"
#include "curve/curve_certificate.h"
#include "zmq/zmq_socket.h"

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
// `options` for sockets secured so: their mechanism, and apply_security as their hook.
SocketOptions secured(SocketOptions options, const LinkSecurity& security);

}  // namespace swoop
