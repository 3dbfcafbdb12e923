// The links over real ZeroMQ sockets on loopback: the bridge link's bytes and the three frame protocols, good and
// bad messages.

#include <gtest/gtest.h>
#include <pthread.h>

#include <algorithm>
#include <csignal>
#include <opencv2/imgproc.hpp>
#include <thread>

#include "codec/color_codec.h"
#include "sim/synthetic_scene.h"
#include "support/not_zeromq.h"
#include "support/process.h"
#include "support/test_data.h"
#include "support/zmtp_flood.h"
#include "transport/bridge_link.h"
#include "transport/frame_link.h"
#include "wire/imagezmq_message.h"
#include "zmq/zmtp_gate.h"

namespace swoop {
namespace {

using namespace std::chrono_literals;

const SyntheticFrame& scene() {
  static const SyntheticFrame frame = render_bottle_scene();
  return frame;
}

// The bridge stand-in binds, the vision side connects: the original topology.
struct BridgePair {
  BridgeClient bridge{{"tcp://127.0.0.1:*", EndpointRole::bind}, 2000ms};
  BridgeServer vision{bridge.endpoint()};
};

TEST(BridgeLink, PoseInTargetOutAndTheExactNothingBytes) {
  BridgePair link;
  const DronePose pose{{1.0, -0.5, 0.8}, {0.01, -0.02, 1.5}};
  std::optional<BridgeReply> reply;
  std::thread bridge([&] { reply = link.bridge.exchange(pose); });
  const auto request = link.vision.wait_for_pose(2000ms);
  ASSERT_TRUE(request.has_value());
  EXPECT_NEAR(request->pose.position_m.x(), 1.0, 1e-6);
  EXPECT_NEAR(request->pose.attitude.yaw_rad, 1.5, 1e-6);
  EXPECT_GT(request->received.wall_ns, 0);
  EXPECT_GT(request->received.steady_ns, 0);
  link.vision.reply(encode_target(Position<WorldFrame>{{2.0, 0.1, 0.3}}, 12.5, "bottle", 0.9f));
  bridge.join();
  ASSERT_TRUE(reply.has_value());
  EXPECT_EQ(reply->label, "bottle");
  EXPECT_NEAR(reply->target.metres.x(), 2.0, 1e-6);
  EXPECT_NEAR(reply->yaw_deg, 12.5, 1e-5);

  const std::string nothing = encode_nothing();
  EXPECT_EQ(nothing.size(), 29u);
}

TEST(BridgeLink, MalformedPoseIsAnsweredNothingAndReportedAsError) {
  LazyPirateClient bridge({"tcp://127.0.0.1:*", EndpointRole::bind}, 2000ms);
  BridgeServer vision(bridge.endpoint());
  for (const Multipart& bad : {Multipart{"\xff\xff not a protobuf"}, Multipart{"two", "parts"}}) {
    std::optional<Multipart> reply;
    std::thread sender([&] { reply = bridge.request(bad); });
    const ErrorCode code = test::error_code_of([&] { vision.wait_for_pose(2000ms); });
    sender.join();
    EXPECT_TRUE(code == ErrorCode::corrupt_payload || code == ErrorCode::malformed_message)
        << kErrorCodeNames.name(code);
    ASSERT_TRUE(reply.has_value());
    EXPECT_EQ(reply->front(), encode_nothing());  // the bridge is answered, never left waiting
  }
}

// The vision side on its own thread, answering every pose "Nothing" as the server does, until destroyed.
class ServingVisionSide {
 public:
  explicit ServingVisionSide(const std::string& bridge_endpoint)
      : vision_(bridge_endpoint), thread_([this] { serve(); }) {}
  ~ServingVisionSide() {
    stop_ = true;
    thread_.join();
  }
  int oversized() const { return oversized_; }
  int resets() const { return resets_; }

 private:
  void serve() {
    while (!stop_) {
      resets_ += static_cast<int>(vision_.take_link_resets().size());
      try {
        if (vision_.wait_for_pose(20ms)) vision_.reply(encode_nothing());
      } catch (const Error& e) {
        oversized_ += e.code() == ErrorCode::oversized_payload;
      }
    }
  }
  BridgeServer vision_;
  std::atomic<bool> stop_{false};
  std::atomic<int> oversized_{0}, resets_{0};
  std::thread thread_;
};

// A pose through a bound bridge REQ, retried while the vision side is reconnecting.
std::optional<Multipart> pose_answered(LazyPirateClient& bridge, int tries = 6) {
  for (int i = 0; i < tries; ++i) {
    if (auto reply = bridge.request({encode_pose(DronePose{})})) return reply;
  }
  return std::nullopt;
}

TEST(BridgeLink, RequestLargerThanADetectionIsAnsweredNothing) {
  LazyPirateClient bridge({"tcp://127.0.0.1:*", EndpointRole::bind}, 2000ms);
  const ServingVisionSide vision(bridge.endpoint());
  const auto reply = bridge.request({std::string(1025, 'x')});
  ASSERT_TRUE(reply.has_value());
  EXPECT_EQ(reply->front(), encode_nothing());
  EXPECT_TRUE(test::eventually([&] { return vision.oversized() == 1; }, 2.0));  // counted after answering
  EXPECT_TRUE(pose_answered(bridge, 1).has_value());
  EXPECT_EQ(vision.resets(), 0);
}

// libzmq drops a connection that sends a frame over the cap and, on a socket that connected out, never
// reconnects it: without the reopen, no request would be answered again.
TEST(BridgeLink, RequestOverTheSocketCapLosesTheConnectionWhichIsReopened) {
  LazyPirateClient bridge({"tcp://127.0.0.1:*", EndpointRole::bind}, 1000ms);
  const ServingVisionSide vision(bridge.endpoint());
  ASSERT_TRUE(pose_answered(bridge, 2).has_value());
  EXPECT_FALSE(bridge.request({std::string(kMaxBridgeRequestBytes + 1, 'x')}).has_value());
  const auto reply = pose_answered(bridge);
  ASSERT_TRUE(reply.has_value());
  EXPECT_EQ(reply->front(), encode_nothing());
  EXPECT_GE(vision.resets(), 1);
}

// While the bridge is down its port is lent: first to a web server, then to a ZeroMQ socket of the wrong type
// (libzmq refuses the handshake as a protocol error and, on a socket that connected out, gives the endpoint up).
TEST(BridgeLink, WrongPeersOnTheBridgePortThenTheRealBridgeIsServed) {
  const int port = test::free_port();
  const std::string endpoint = test::loopback(port);
  const ServingVisionSide vision(endpoint);
  {
    const test::NotZeroMqListener web(port);
    ASSERT_TRUE(web.bound());
    EXPECT_TRUE(test::eventually([&] { return web.connections() >= 1; }, 5.0));
  }
  {
    ZmqSocket wrong_type(SocketType::pub);
    wrong_type.bind(endpoint);
    EXPECT_TRUE(test::eventually([&] { return vision.resets() >= 1; }, 8.0));
  }
  // libzmq closes a socket's listener on its own thread, a moment after zmq_close: the port frees shortly.
  std::optional<LazyPirateClient> bridge;
  ASSERT_TRUE(test::eventually(
      [&] {
        try {
          bridge.emplace(PeerEndpoint{endpoint, EndpointRole::bind}, 1000ms);
        } catch (const Error&) {
        }
        return bridge.has_value();
      },
      2.0));
  EXPECT_TRUE(pose_answered(*bridge).has_value());
}

// A "bridge" that answers the vision side's connection with one endless message: the vision side's gate drops the
// connection at the message bound (8 parts + a REQ's envelope), and the vision side goes on trying.
TEST(BridgeLink, AnEndlessMessageFromTheBridgesPortIsDroppedAtItsBound) {
  const int port = test::free_port();
  const int listener = ::socket(AF_INET, SOCK_STREAM, 0);
  ASSERT_TRUE(test::bind_loopback(listener, port) && ::listen(listener, 4) == 0);
  BridgeServer vision(test::loopback(port));
  std::uint64_t taken = 0;
  std::thread hostile([&] {
    const int fd = ::accept(listener, nullptr, nullptr);
    taken = test::flood_one_message(fd, 1u << 10, 64u << 20);
    ::close(fd);
  });
  std::vector<std::string> lines;
  EXPECT_TRUE(test::eventually(
      [&] {
        vision.wait_for_pose(20ms);
        for (std::string& l : vision.take_link_resets()) lines.push_back(std::move(l));
        return !lines.empty();
      },
      10.0));
  hostile.join();
  ::close(listener);
  EXPECT_LT(taken, 8u << 20);  // of the 64 MiB it would send: what the socket buffers took before the drop
  ASSERT_FALSE(lines.empty());
  EXPECT_NE(lines.front().find("dropped: message of more than 10 parts"), std::string::npos) << lines.front();
}

TEST(BridgeLink, NoBridgeMeansNoPoseNotAHang) {
  BridgeServer vision("tcp://127.0.0.1:1");  // nothing listens there
  EXPECT_FALSE(vision.wait_for_pose(50ms).has_value());
}

TEST(BridgeLink, SilentVisionSideTimesOutTheBridge) {
  BridgeClient bridge({"tcp://127.0.0.1:*", EndpointRole::bind}, 50ms);
  EXPECT_FALSE(bridge.exchange(DronePose{}).has_value());
  EXPECT_EQ(bridge.reopen_count(), 1);
}

// A sender and a receiver of one protocol on a free loopback port.
struct FrameLink {
  std::unique_ptr<FrameSender> sender;
  std::unique_ptr<FrameReceiver> receiver;

  explicit FrameLink(FrameProtocol protocol) {
    FrameLinkConfig config;
    config.protocol = protocol;
    config.sender_name = "jetson";
    config.endpoint = "tcp://127.0.0.1:*";
    config.reply_timeout = 2000ms;
    if (protocol == FrameProtocol::imagezmq_pub) {
      sender = make_frame_sender(config);
      config.endpoint = sender->endpoint();
      receiver = make_frame_receiver(config, scene().intrinsics);
      std::this_thread::sleep_for(200ms);  // PUB/SUB: a subscriber misses what was sent before it joined
    } else {
      receiver = make_frame_receiver(config, scene().intrinsics);
      config.endpoint = receiver->endpoint();
      sender = make_frame_sender(config);
    }
  }

  FrameMessage encode(std::uint64_t sequence) const {
    return sender->encode_for_link(scene().color_bgr, scene().depth, scene().intrinsics, sequence,
                                   {now_ns(), now_ns()});
  }
};

// Runs the receiver until it has a frame pair (imagezmq needs two messages).
std::optional<ReceivedFrame> receive_pair(FrameReceiver& receiver) {
  for (int i = 0; i < 4; ++i) {
    if (auto frame = receiver.receive(2000ms)) return frame;
  }
  return std::nullopt;
}

class FrameProtocols : public ::testing::TestWithParam<FrameProtocol> {};

TEST_P(FrameProtocols, FramePairArrivesWithLosslessDepth) {
  FrameLink link(GetParam());
  SendOutcome outcome;
  std::thread sender([&] { outcome = link.sender->send(link.encode(7)); });
  const auto received = receive_pair(*link.receiver);
  sender.join();
  EXPECT_TRUE(outcome.delivered) << outcome.rejection;
  ASSERT_TRUE(received.has_value());
  EXPECT_EQ(cv::countNonZero(received->frame.depth != scene().depth), 0);
  EXPECT_GT(cv::PSNR(received->frame.color_bgr, scene().color_bgr), 35.0);
  EXPECT_EQ(received->has_capture_time, GetParam() == FrameProtocol::native);
  if (GetParam() == FrameProtocol::native) {
    EXPECT_EQ(received->frame.sequence, 7u);
  }
  EXPECT_GE(received->decoded_ns, received->received.wall_ns);
}

INSTANTIATE_TEST_SUITE_P(AllProtocols, FrameProtocols,
                         ::testing::Values(FrameProtocol::native, FrameProtocol::imagezmq, FrameProtocol::imagezmq_pub),
                         [](const ::testing::TestParamInfo<FrameProtocol>& p) {
                           return kFrameProtocolNames.name(p.param);
                         });

TEST(FrameLink, CorruptNativeFrameIsRefusedWithItsReasonAndTheReceiverGoesOn) {
  FrameLink link(FrameProtocol::native);
  FrameMessage bad = link.encode(1);
  bad.depth.resize(bad.depth.size() / 2);
  SendOutcome outcome;
  std::thread sender([&] { outcome = link.sender->send(bad); });
  EXPECT_EQ(test::error_code_of([&] { link.receiver->receive(2000ms); }), ErrorCode::corrupt_payload);
  sender.join();
  EXPECT_FALSE(outcome.delivered);
  EXPECT_NE(outcome.rejection.find("ERROR corrupt_payload"), std::string::npos) << outcome.rejection;

  std::thread good([&] { outcome = link.sender->send(link.encode(2)); });
  const auto received = link.receiver->receive(2000ms);
  good.join();
  ASSERT_TRUE(received.has_value());
  EXPECT_EQ(received->frame.sequence, 2u);
}

// An imagezmq hub, and a hand-driven REQ standing in for an original publisher.
struct ImagezmqHub {
  std::unique_ptr<FrameReceiver> receiver;
  std::unique_ptr<LazyPirateClient> original;
  FrameMessage frame = FrameLink(FrameProtocol::imagezmq).encode(1);  // JPEG colour, PNG depth
  ImagezmqHub() {
    FrameLinkConfig config;
    config.protocol = FrameProtocol::imagezmq;
    config.endpoint = "tcp://127.0.0.1:*";
    receiver = make_frame_receiver(config, scene().intrinsics);
    original = std::make_unique<LazyPirateClient>(PeerEndpoint{receiver->endpoint(), EndpointRole::connect}, 2000ms);
  }
  std::string color() const { return {frame.color.begin(), frame.color.end()}; }
  std::string depth() const { return {frame.depth.begin(), frame.depth.end()}; }
};

TEST(FrameLink, ImagezmqDepthWithoutColourIsRefused) {
  ImagezmqHub hub;
  std::optional<Multipart> reply;
  std::thread sender([&] { reply = hub.original->request({imagezmq_jpg_header("jetson_depth"), hub.depth()}); });
  EXPECT_EQ(test::error_code_of([&] { hub.receiver->receive(2000ms); }), ErrorCode::malformed_message);
  sender.join();
  ASSERT_TRUE(reply.has_value());
  EXPECT_TRUE(reply->front().starts_with("ERROR malformed_message")) << reply->front();
}

// Frames larger than the camera are refused before they are decoded: imagezmq's against the configured camera,
// native ones against the largest camera a header may declare.
TEST(FrameLink, FramesLargerThanTheCameraAreRefusedBeforeDecoding) {
  ImagezmqHub hub;
  cv::Mat big_color, big_depth;
  cv::resize(scene().color_bgr, big_color, {1280, 960});
  cv::resize(scene().depth, big_depth, {1280, 960}, 0, 0, cv::INTER_NEAREST);
  const std::vector<std::uint8_t> color = encode_color_jpeg(big_color, 95),
                                  depth = encode_depth(big_depth, DepthCodec::png);
  std::optional<Multipart> reply;
  std::thread sender([&] {
    hub.original->request({imagezmq_jpg_header("jetson"), std::string(color.begin(), color.end())});
    reply = hub.original->request({imagezmq_jpg_header("jetson_depth"), std::string(depth.begin(), depth.end())});
  });
  EXPECT_FALSE(hub.receiver->receive(2000ms).has_value());  // the colour half
  std::string message;
  EXPECT_EQ(test::error_code_of([&] { hub.receiver->receive(2000ms); }, &message), ErrorCode::oversized_payload);
  EXPECT_NE(message.find("declares 1280x960 pixels, beyond the limit of 640x480"), std::string::npos) << message;
  sender.join();
  ASSERT_TRUE(reply.has_value());
  EXPECT_TRUE(reply->front().starts_with("ERROR oversized_payload")) << reply->front();

  CameraIntrinsics huge = scene().intrinsics;
  huge.width_px = huge.height_px = 4096;
  const cv::Mat tiny_color(8, 8, CV_8UC3, cv::Scalar::all(0)), tiny_depth(8, 8, CV_16UC1, cv::Scalar(0));
  const FrameMessage forged = encode_frame(tiny_color, tiny_depth, huge, 1, {});
  EXPECT_EQ(test::error_code_of(
                [&] { decode_frame(as_bytes(forged.header), forged.color, forged.depth, FrameLinkConfig{}.limits); }),
            ErrorCode::oversized_payload);
}

// After a lost message on PUB/SUB the next depth would follow an earlier frame's colour: swoop's senders tag
// both halves, and halves of two frames are refused; an original publisher's untagged halves pair by order.
TEST(FrameLink, ImagezmqHalvesOfTwoFramesAreRefused) {
  ImagezmqHub hub;
  const auto exchange = [&](const std::string& header, const std::string& payload) {
    std::optional<Multipart> reply;
    std::thread sender([&] { reply = hub.original->request({header, payload}); });
    std::string refusal;
    std::optional<ReceivedFrame> frame;
    try {
      frame = hub.receiver->receive(2000ms);
    } catch (const Error& e) {
      refusal = e.what();
    }
    sender.join();
    return std::pair{refusal, frame.has_value()};
  };
  exchange(imagezmq_jpg_header("jetson", 1), hub.color());
  const auto [refusal, paired] = exchange(imagezmq_jpg_header("jetson_depth", 2), hub.depth());
  EXPECT_FALSE(paired);
  EXPECT_NE(refusal.find("imagezmq depth of frame 2 after the colour of frame 1"), std::string::npos) << refusal;
  exchange(imagezmq_jpg_header("jetson", 3), hub.color());
  EXPECT_TRUE(exchange(imagezmq_jpg_header("jetson_depth", 3), hub.depth()).second);
  exchange(imagezmq_jpg_header("jetson"), hub.color());
  EXPECT_TRUE(exchange(imagezmq_jpg_header("jetson_depth"), hub.depth()).second);
  EXPECT_EQ(imagezmq_jpg_header("jetson", 7), R"({"msg": "jetson", "swoop_frame": 7})");
}

TEST(FrameLink, ImagezmqAcceptsATimestampMsgAndCompactJson) {
  ImagezmqHub hub;
  std::thread sender([&] {
    hub.original->request({"{\"msg\":1702456789.25}", hub.color()});
    hub.original->request({"{\"msg\":1702456789.25}", hub.depth()});
  });
  const auto received = receive_pair(*hub.receiver);
  sender.join();
  ASSERT_TRUE(received.has_value());
  EXPECT_EQ(cv::countNonZero(received->frame.depth != scene().depth), 0);
}

// A part over the 64 MiB cap from the publisher's endpoint: libzmq drops the subscription and would never
// make it again; the receiver reopens it, and the real publisher's frames arrive.
TEST(FrameLink, SubscriptionOutlivesAMessageOverItsBounds) {
  const std::string endpoint = test::loopback(test::free_port());
  FrameLinkConfig config;
  config.protocol = FrameProtocol::imagezmq_pub;
  config.endpoint = endpoint;
  config.sender_name = "jetson";
  auto receiver = make_frame_receiver(config, scene().intrinsics);
  {
    ZmqSocket rogue(SocketType::pub);
    rogue.bind(endpoint);
    const std::string huge(4u << 20, 'x');  // over three raw 640x480 images, under libzmq's 64 MiB part cap
    // On a loaded machine a heartbeat can time out first: that reopening is said too, and the drop after it.
    std::vector<std::string> lines;
    const auto dropped = [&] {
      return std::any_of(lines.begin(), lines.end(), [](const std::string& l) {
        return l.find("dropped: message of more than 2830336 bytes") != std::string::npos;
      });
    };
    EXPECT_TRUE(test::eventually(
        [&] {
          rogue.send({huge});
          EXPECT_FALSE(receiver->receive(100ms).has_value());
          for (std::string& l : receiver->take_link_resets()) lines.push_back(std::move(l));
          return dropped();
        },
        10.0));
    EXPECT_TRUE(dropped()) << ::testing::PrintToString(lines);
  }
  std::unique_ptr<FrameSender> sender;
  ASSERT_TRUE(test::eventually(
      [&] {
        try {
          sender = make_frame_sender(config);  // the rogue's port frees a moment after it closes
        } catch (const Error&) {
        }
        return sender != nullptr;
      },
      2.0));
  const FrameMessage m = sender->encode_for_link(scene().color_bgr, scene().depth, scene().intrinsics, 1, {});
  EXPECT_TRUE(test::eventually(
      [&] {
        sender->send(m);
        for (int part = 0; part < 2; ++part) {
          if (receiver->receive(100ms)) return true;
        }
        return false;
      },
      10.0));
}

// The camera chooses the colour quality for every protocol (imagezmq's depth stays the original's PNG).
TEST(FrameLink, ImagezmqSendersUseTheCamerasJpegQuality) {
  for (const FrameProtocol protocol : {FrameProtocol::imagezmq, FrameProtocol::imagezmq_pub}) {
    FrameLinkConfig config;
    config.protocol = protocol;
    config.endpoint = protocol == FrameProtocol::imagezmq ? "tcp://127.0.0.1:1" : "tcp://127.0.0.1:*";
    config.encoding.jpeg_quality = 50;
    const auto sender = make_frame_sender(config);
    const FrameMessage m = sender->encode_for_link(scene().color_bgr, scene().depth, scene().intrinsics, 1, {});
    EXPECT_EQ(m.color, encode_color_jpeg(scene().color_bgr, 50)) << kFrameProtocolNames.name(protocol);
    EXPECT_EQ(m.depth, encode_depth(scene().depth, DepthCodec::png)) << kFrameProtocolNames.name(protocol);
  }
}

TEST(FrameLink, SenderWithoutReceiverDropsTheFrameAndReopens) {
  FrameLinkConfig config;
  config.endpoint = "tcp://127.0.0.1:1";
  config.reply_timeout = 50ms;
  auto sender = make_frame_sender(config);
  const FrameMessage m = sender->encode_for_link(scene().color_bgr, scene().depth, scene().intrinsics, 1, {});
  EXPECT_FALSE(sender->send(m).delivered);
  EXPECT_EQ(sender->reopen_count(), 1);
}

}  // namespace
}  // namespace swoop
