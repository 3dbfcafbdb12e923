#include "zmq/lazy_pirate.h"

#include "core/error.h"

namespace swoop {

LazyPirateClient::LazyPirateClient(PeerEndpoint peer, Milliseconds reply_timeout, const SocketOptions& options)
    : peer_(std::move(peer)), reply_timeout_(reply_timeout), options_(options) {
  options_.send_timeout = reply_timeout;  // a bound REQ without a peer blocks in send, not in receive
  socket_ = ZmqSocket(SocketType::req, options_);
  open();
}

void LazyPirateClient::open() {
  if (peer_.role == EndpointRole::connect) {
    socket_.connect(peer_.address);
  } else {
    socket_.bind(peer_.address);
    socket_.allow_new_request_before_reply();
  }
}

void LazyPirateClient::reset() {
  ++reopen_count_;
  if (peer_.role == EndpointRole::bind) return;
  socket_ = ZmqSocket(SocketType::req, options_);
  open();
}

std::optional<Multipart> LazyPirateClient::request(const Multipart& parts) {
  try {
    socket_.send(parts);
  } catch (const Error& e) {
    if (e.code() != ErrorCode::peer_timeout) throw;
    reset();
    return std::nullopt;
  }
  auto reply = socket_.receive(reply_timeout_);
  if (!reply) reset();
  return reply;
}

}  // namespace swoop
