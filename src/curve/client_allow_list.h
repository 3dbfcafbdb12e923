#pragma once
// Which CURVE clients a server socket admits. libzmq asks a ZAP handler (RFC 27)
// on inproc://zeromq.zap.01 about every CURVE handshake, and admits every
// client when no handler is bound: so the process runs one handler from the
// first allow-list on, and a server socket takes its allow-list's domain
// (ZMQ_ZAP_DOMAIN). Lists live side by side, one domain each; a client whose
// key is not on its socket's list, or a domain no list owns, is refused
// (status 400) and the refusal noted.

#include <memory>
#include <set>
#include <string>
#include <vector>

namespace swoop {

class ClientAllowList {
 public:
  // public_keys: Z85. Throws swoop::Error(invalid_config) for an empty list or a key that is not Z85 CURVE.
  explicit ClientAllowList(const std::vector<std::string>& public_keys);
  ~ClientAllowList();
  ClientAllowList(const ClientAllowList&) = delete;
  ClientAllowList& operator=(const ClientAllowList&) = delete;

  const std::string& domain() const { return domain_; }  // what the server socket sets as ZMQ_ZAP_DOMAIN
  std::size_t size() const { return size_; }
  // Whether a client's permanent public key (32 bytes) is on the list; a refusal is noted, as one libzmq asks
  // about. For a gate that ends CURVE itself (zmq/curve_server_session.h).
  bool admits(const std::string& client_key) const;
  // One line per client refused since the last call (at most kMaxPendingRefusals between calls).
  std::vector<std::string> take_refusals();
  static constexpr std::size_t kMaxPendingRefusals = 64;

 private:
  std::string domain_;
  std::size_t size_ = 0;
};

// The public keys of every certificate DIR/*.key (swoop keys, czmq's zcert). Throws swoop::Error:
// file_not_found for a folder that is not there, invalid_config for one without a certificate, and
// read_curve_certificate's errors.
std::shared_ptr<ClientAllowList> load_client_allow_list(const std::string& dir);

}  // namespace swoop
