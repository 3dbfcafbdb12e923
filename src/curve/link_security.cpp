#include "curve/link_security.h"

#include <zmq.h>

#include <algorithm>

#include "core/error.h"
#include "zmq/curve_server_session.h"

namespace swoop {

namespace {

void set_text(void* socket, int option, const std::string& value) {
  if (zmq_setsockopt(socket, option, value.data(), value.size()) != 0) {
    throw Error(ErrorCode::socket_error, std::string("CURVE socket option: ") + zmq_strerror(zmq_errno()));
  }
}

CurveKeys own_keys(const std::string& certificate) {
  CurveKeys keys = read_curve_certificate(certificate);
  if (keys.secret_key.empty()) {
    throw Error(ErrorCode::invalid_config,
                certificate + ": a public certificate; this end needs its secret one (NAME.key_secret)");
  }
  return keys;
}

CurveKey key_of(const std::string& z85) {
  const std::optional<std::string> bytes = curve_key_bytes(z85);
  if (!bytes) throw Error(ErrorCode::invalid_config, "not a Z85 CURVE key");
  CurveKey key{};
  std::copy(bytes->begin(), bytes->end(), key.begin());
  return key;
}

// What a gate needs to be this server: its keys, and the allow-list to ask.
std::shared_ptr<const CurveServerEnd> server_end(const CurveServer& server) {
  if (!server.clients) return nullptr;  // the socket refuses it when made (apply_security)
  auto end = std::make_shared<CurveServerEnd>();
  end->public_key = key_of(server.keys.public_key);
  end->secret_key = key_of(server.keys.secret_key);
  end->admits = [clients = server.clients](const CurveKey& key) {
    return clients->admits(std::string(key.begin(), key.end()));
  };
  return end;
}

}  // namespace

ZmtpMechanism mechanism_of(const LinkSecurity& security) {
  return std::holds_alternative<PlainText>(security) ? ZmtpMechanism::null : ZmtpMechanism::curve;
}

std::string describe(const LinkSecurity& security) {
  if (const auto* server = std::get_if<CurveServer>(&security)) {
    return "CURVE server (" + std::to_string(server->clients ? server->clients->size() : 0) + " allowed clients)";
  }
  if (const auto* client = std::get_if<CurveClient>(&security)) {
    return "CURVE client of server key " + client->server_public_key.substr(0, 8) + "...";
  }
  return "plain text";
}

std::string plain_text_warning(const std::string& link, const std::string& endpoint, const LinkSecurity& security,
                               const std::string& risk) {
  if (!std::holds_alternative<PlainText>(security) || !endpoint.starts_with("tcp://")) return {};
  return "WARNING: the " + link + " link " + endpoint + " is PLAIN TEXT, neither authenticated nor encrypted: " + risk +
         ". Only the original peers need it; swoop's own speak CURVE (docs/security.md, \"Keys\").";
}

CurveServer curve_server_from_files(const std::string& own_certificate, const std::string& clients_dir) {
  return {own_keys(own_certificate), load_client_allow_list(clients_dir)};
}

CurveClient curve_client_from_files(const std::string& own_certificate, const std::string& server_certificate) {
  return {own_keys(own_certificate), read_curve_certificate(server_certificate).public_key};
}

void apply_security(void* zmq_socket, const LinkSecurity& security) {
  if (const auto* server = std::get_if<CurveServer>(&security)) {
    // The allow-list is what starts the process's ZAP handler: with none bound, libzmq admits every client.
    if (!server->clients) throw Error(ErrorCode::socket_error, "a CURVE server socket needs its allowed clients");
    const int yes = 1;
    if (zmq_setsockopt(zmq_socket, ZMQ_CURVE_SERVER, &yes, sizeof yes) != 0) {
      throw Error(ErrorCode::socket_error, std::string("ZMQ_CURVE_SERVER: ") + zmq_strerror(zmq_errno()));
    }
    set_text(zmq_socket, ZMQ_CURVE_SECRETKEY, server->keys.secret_key);
    set_text(zmq_socket, ZMQ_ZAP_DOMAIN, server->clients->domain());
  } else if (const auto* client = std::get_if<CurveClient>(&security)) {
    set_text(zmq_socket, ZMQ_CURVE_SERVERKEY, client->server_public_key);
    set_text(zmq_socket, ZMQ_CURVE_PUBLICKEY, client->keys.public_key);
    set_text(zmq_socket, ZMQ_CURVE_SECRETKEY, client->keys.secret_key);
  }
}

SocketOptions secured(SocketOptions options, const LinkSecurity& security) {
  options.mechanism = mechanism_of(security);
  options.apply_security = [security](void* zmq_socket) { apply_security(zmq_socket, security); };
  if (const auto* server = std::get_if<CurveServer>(&security)) options.curve_server = server_end(*server);
  return options;
}

}  // namespace swoop
