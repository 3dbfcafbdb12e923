#include "transport/frame_link.h"

#include "codec/color_codec.h"
#include "core/clock.h"
#include "core/error.h"
#include "wire/imagezmq_message.h"
#include "zmq/persistent_connection.h"
#include "zmq/zmtp_gate.h"

namespace swoop {

namespace {

std::string as_string(const std::vector<std::uint8_t>& bytes) { return {bytes.begin(), bytes.end()}; }

std::string error_reply(const Error& e) {
  return std::string("ERROR ") + kErrorCodeNames.name(e.code()) + ": " + e.what();
}

// A refusal from the receiver, or the silence of a receiver that is gone.
SendOutcome outcome_of(const std::optional<Multipart>& reply) {
  if (!reply) return {};
  if (reply->size() == 1 && reply->front() == "OK") return {true, {}};
  return {false, reply->empty() ? "empty reply" : reply->front()};
}

class NativeSender : public FrameSender {
 public:
  explicit NativeSender(const FrameLinkConfig& c)
      : options_(c.encoding), client_({c.endpoint, EndpointRole::connect}, c.reply_timeout, secured({}, c.security)) {}

  SendOutcome send(const FrameMessage& frame) override {
    return outcome_of(client_.request({frame.header, as_string(frame.color), as_string(frame.depth)}));
  }
  FrameMessage encode_for_link(const cv::Mat& color, const cv::Mat& depth, const CameraIntrinsics& k,
                               std::uint64_t sequence, const FrameTimes& times) const override {
    return encode_frame(color, depth, k, sequence, times, options_);
  }
  int reopen_count() const override { return client_.reopen_count(); }
  std::string endpoint() const override { return client_.endpoint(); }

 private:
  FrameOptions options_;
  LazyPirateClient client_;
};

// The original publisher's messages: JPEG colour (quality 95 there; the camera's setting here), PNG level 2
// depth (what the original hub decodes), no header of ours.
FrameMessage encode_imagezmq(const cv::Mat& color, const cv::Mat& depth, int jpeg_quality) {
  return {{}, encode_color_jpeg(color, jpeg_quality), encode_depth(depth, DepthCodec::png)};
}

class ImagezmqReqSender : public FrameSender {
 public:
  explicit ImagezmqReqSender(const FrameLinkConfig& c)
      : name_(c.sender_name),
        jpeg_quality_(c.encoding.jpeg_quality),
        color_({c.endpoint, EndpointRole::connect}, c.reply_timeout, secured({}, c.security)),
        depth_({c.endpoint, EndpointRole::connect}, c.reply_timeout, secured({}, c.security)) {}

  SendOutcome send(const FrameMessage& frame) override {
    ++frames_;
    const SendOutcome color = outcome_of(color_.request({imagezmq_jpg_header(name_, frames_), as_string(frame.color)}));
    if (!color.delivered) return color;
    return outcome_of(depth_.request({imagezmq_jpg_header(name_ + "_depth", frames_), as_string(frame.depth)}));
  }
  FrameMessage encode_for_link(const cv::Mat& color, const cv::Mat& depth, const CameraIntrinsics&, std::uint64_t,
                               const FrameTimes&) const override {
    return encode_imagezmq(color, depth, jpeg_quality_);
  }
  int reopen_count() const override { return color_.reopen_count() + depth_.reopen_count(); }
  std::string endpoint() const override { return color_.endpoint(); }

 private:
  std::string name_;
  int jpeg_quality_;
  std::uint64_t frames_ = 0;  // tags both halves of a frame
  LazyPirateClient color_, depth_;
};

class ImagezmqPubSender : public FrameSender {
 public:
  explicit ImagezmqPubSender(const FrameLinkConfig& c)
      : name_(c.sender_name),
        jpeg_quality_(c.encoding.jpeg_quality),
        socket_(SocketType::pub, secured({}, c.security)) {
    socket_.bind(c.endpoint);
  }
  SendOutcome send(const FrameMessage& frame) override {
    ++frames_;
    socket_.send({imagezmq_jpg_header(name_, frames_), as_string(frame.color)});
    socket_.send({imagezmq_jpg_header(name_ + "_depth", frames_), as_string(frame.depth)});
    return {true, {}};  // PUB cannot know; the original neither
  }
  FrameMessage encode_for_link(const cv::Mat& color, const cv::Mat& depth, const CameraIntrinsics&, std::uint64_t,
                               const FrameTimes&) const override {
    return encode_imagezmq(color, depth, jpeg_quality_);
  }
  int reopen_count() const override { return 0; }
  std::string endpoint() const override { return socket_.last_endpoint(); }

 private:
  std::string name_;
  int jpeg_quality_;
  std::uint64_t frames_ = 0;  // tags both halves of a frame
  ZmqSocket socket_;
};

// Header, colour and depth, within three raw images of the largest camera a header may declare.
GateConfig native_gate(const DecodeLimits& limits) {
  return {frame_message_bounds(3 + kReqEnvelopeParts, limits.max_width_px, limits.max_height_px)};
}

// imagezmq's JSON and one image (after a REQ's envelope, when a REQ sends), within three raw images of the
// configured camera.
GateConfig imagezmq_gate(const CameraIntrinsics& k, std::size_t envelope_parts) {
  return {frame_message_bounds(2 + envelope_parts, k.width_px, k.height_px)};
}

class NativeReceiver : public FrameReceiver {
 public:
  explicit NativeReceiver(const FrameLinkConfig& c)
      : limits_(c.limits),
        keep_payloads_(c.keep_payloads),
        listener_(SocketType::rep, c.endpoint, native_gate(c.limits), secured({}, c.security)) {}

  std::optional<ReceivedFrame> receive(Milliseconds timeout) override {
    auto message = listener_.socket().receive(timeout);
    if (!message) return std::nullopt;
    ReceivedFrame received;
    received.received = Instant::now();
    try {
      if (message->size() != 3) {
        throw Error(ErrorCode::malformed_message,
                    "frame message has " + std::to_string(message->size()) + " parts, expected 3");
      }
      const Multipart& m = *message;
      received.frame = decode_frame(as_bytes(m[0]), as_bytes(m[1]), as_bytes(m[2]), limits_);
    } catch (const Error& e) {
      listener_.socket().send({error_reply(e)});
      throw;
    }
    listener_.socket().send({"OK"});
    if (keep_payloads_) {
      Multipart& m = *message;
      received.payloads = {std::move(m[0]), {m[1].begin(), m[1].end()}, {m[2].begin(), m[2].end()}};
    }
    received.has_capture_time = true;
    received.decoded_ns = now_ns();
    return received;
  }
  std::string endpoint() const override { return listener_.endpoint(); }
  std::vector<std::string> take_link_resets() override { return listener_.take_drops(); }

 private:
  DecodeLimits limits_;
  bool keep_payloads_;
  GuardedListener listener_;
};

// The hub's socket: a bound REP (imagezmq), or a SUB connected to the publisher and kept connected.
class HubSocket {
 public:
  HubSocket(const FrameLinkConfig& c, const CameraIntrinsics& k) {
    if (c.protocol == FrameProtocol::imagezmq) {
      rep_.emplace(SocketType::rep, c.endpoint, imagezmq_gate(k, kReqEnvelopeParts), secured({}, c.security));
    } else {
      sub_.emplace(SocketType::sub, c.endpoint, secured({}, c.security), imagezmq_gate(k, 0));
    }
  }
  std::optional<Multipart> receive(Milliseconds timeout) {
    return rep_ ? rep_->socket().receive(timeout) : sub_->receive(timeout);
  }
  void reply(const std::string& text) {
    if (rep_) rep_->socket().send({text});
  }
  std::string endpoint() const { return rep_ ? rep_->endpoint() : sub_->endpoint(); }
  std::vector<std::string> take_resets() { return sub_ ? sub_->take_reopens() : rep_->take_drops(); }

 private:
  std::optional<GuardedListener> rep_;
  std::optional<PersistentConnection> sub_;
};

// Pairs colour and depth by arrival order, as the original hub, and checks the names where it can:
// a depth message must follow a colour message of the same sender.
class ImagezmqReceiver : public FrameReceiver {
 public:
  ImagezmqReceiver(const FrameLinkConfig& c, const CameraIntrinsics& k) : intrinsics_(k), socket_(c, k) {}

  std::optional<ReceivedFrame> receive(Milliseconds timeout) override {
    auto message = socket_.receive(timeout);
    if (!message) return std::nullopt;
    const Instant received = Instant::now();
    try {
      return take(*message, received);
    } catch (const Error& e) {
      socket_.reply(error_reply(e));
      pending_color_.clear();
      throw;
    }
  }
  std::string endpoint() const override { return socket_.endpoint(); }
  std::vector<std::string> take_link_resets() override { return socket_.take_resets(); }

 private:
  std::optional<ReceivedFrame> take(const Multipart& m, const Instant& received) {
    if (m.size() != 2) {
      throw Error(ErrorCode::malformed_message,
                  "imagezmq message has " + std::to_string(m.size()) + " parts, expected 2");
    }
    const ImagezmqHeader header = parse_imagezmq_header(m[0]);
    if (header.is_raw_image()) throw Error(ErrorCode::unsupported_format, "imagezmq send_image (raw arrays)");
    // By content, not by name: the version that sent a timestamp as msg sent no "_depth" suffix.
    const bool is_depth = m[1].starts_with("\x89PNG");
    if (!is_depth) {
      pending_color_ = m[1];
      pending_name_ = header.msg;
      pending_frame_ = header.frame;
      color_received_ns_ = received.wall_ns;
      socket_.reply("OK");
      return std::nullopt;
    }
    const bool named_apart = header.msg.ends_with("_depth") && header.msg != pending_name_ + "_depth";
    if (pending_color_.empty() || named_apart) {
      throw Error(ErrorCode::malformed_message, "imagezmq depth '" + header.msg + "' without its colour message");
    }
    // A message lost on PUB/SUB would otherwise pair one frame's colour with the next one's depth.
    if (header.frame != pending_frame_) {
      throw Error(ErrorCode::malformed_message, "imagezmq depth of frame " + frame_name(header.frame) +
                                                    " after the colour of frame " + frame_name(pending_frame_) +
                                                    ": not one frame");
    }
    ReceivedFrame r;
    r.frame.sequence = ++sequence_;
    r.frame.intrinsics = intrinsics_;
    r.frame.depth_codec = DepthCodec::png;
    // No more than the configured camera is decoded: a larger declaration is refused first.
    const DecodeLimits camera{intrinsics_.width_px, intrinsics_.height_px};
    r.frame.color_bgr = decode_color(as_bytes(pending_color_), camera);
    r.frame.depth = decode_depth(as_bytes(m[1]), DepthCodec::png, camera);
    check_size(r.frame);
    r.frame.times = {color_received_ns_, color_received_ns_};
    r.received = received;
    pending_color_.clear();
    socket_.reply("OK");
    r.decoded_ns = now_ns();
    return r;
  }

  void check_size(const DecodedFrame& f) const {
    const auto fits = [&](const cv::Mat& m) {
      return m.cols == intrinsics_.width_px && m.rows == intrinsics_.height_px;
    };
    if (!fits(f.color_bgr) || !fits(f.depth)) {
      throw Error(ErrorCode::size_mismatch, "imagezmq frame is not " + std::to_string(intrinsics_.width_px) + "x" +
                                                std::to_string(intrinsics_.height_px) + " as the intrinsics");
    }
  }

  static std::string frame_name(std::optional<std::uint64_t> frame) {
    return frame ? std::to_string(*frame) : "(untagged)";
  }

  CameraIntrinsics intrinsics_;
  HubSocket socket_;
  std::string pending_color_, pending_name_;
  std::optional<std::uint64_t> pending_frame_;
  std::int64_t color_received_ns_ = 0;
  std::uint64_t sequence_ = 0;
};

}  // namespace

std::unique_ptr<FrameSender> make_frame_sender(const FrameLinkConfig& config) {
  switch (config.protocol) {
    case FrameProtocol::native:
      return std::make_unique<NativeSender>(config);
    case FrameProtocol::imagezmq:
      return std::make_unique<ImagezmqReqSender>(config);
    case FrameProtocol::imagezmq_pub:
      return std::make_unique<ImagezmqPubSender>(config);
  }
  throw Error(ErrorCode::invalid_argument, "unknown frame protocol");
}

std::unique_ptr<FrameReceiver> make_frame_receiver(const FrameLinkConfig& config, const CameraIntrinsics& intrinsics) {
  if (config.protocol == FrameProtocol::native) return std::make_unique<NativeReceiver>(config);
  return std::make_unique<ImagezmqReceiver>(config, intrinsics);
}

}  // namespace swoop
