#pragma once
// The camera -> vision stream, in the three protocols a receiver may speak:
//  - native (default): one multipart message per frame pair (frame_message.h) from a REQ to the vision
//    server's REP, answered "OK" or "ERROR <code>: <why>";
//  - imagezmq: the original publisher's two REQ senders (JSON + JPEG colour, then JSON + 16-bit PNG depth,
//    each answered "OK") to a hub's REP;
//  - imagezmq_pub: the same two messages from a bound PUB to the hub's SUB.
// Senders never queue: a frame that cannot be delivered in time is dropped and the link reopened.

#include <cstdint>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "core/clock.h"
#include "core/enum_names.h"
#include "transport/endpoints.h"
#include "transport/frame_message.h"
#include "transport/lazy_pirate.h"

namespace swoop {

enum class FrameProtocol { native, imagezmq, imagezmq_pub };
inline constexpr EnumNames<FrameProtocol, 3> kFrameProtocolNames{{{{FrameProtocol::native, "native"},
                                                                   {FrameProtocol::imagezmq, "imagezmq"},
                                                                   {FrameProtocol::imagezmq_pub, "imagezmq_pub"}}},
                                                                 "frame protocol"};

// 1920 x 1200 covers the colour streams of the D400 series (1920 x 1080) and Kinect-class cameras; a frame of the
// codecs' 4096 x 4096 would cost seconds of segmentation.
constexpr int kLargestReceivedWidthPx = 1920;
constexpr int kLargestReceivedHeightPx = 1200;

struct FrameLinkConfig {
  FrameProtocol protocol = FrameProtocol::native;
  // Where the REQ sender connects (REP receiver binds), or where the PUB binds (SUB connects).
  std::string endpoint = kDefaultFrameEndpoint;
  Milliseconds reply_timeout{1000};
  FrameOptions encoding;    // native: both; imagezmq: the JPEG quality (its depth is PNG level 2, as the original's)
  std::string sender_name;  // imagezmq's msg: the host name for colour, name + "_depth" for depth
  // Native receiver: the largest camera a frame header may declare (imagezmq frames are held to the configured
  // camera); payloads are then held to the declared camera before they are decoded.
  DecodeLimits limits{kLargestReceivedWidthPx, kLargestReceivedHeightPx};
  bool keep_payloads = false;           // native receiver: also return the message as received (for recording)
  LinkSecurity security = PlainText{};  // every socket of the link (link_security.h)
};

struct SendOutcome {
  bool delivered = false;
  std::string rejection;  // the receiver's "ERROR ..." reply, when it refused the frame
};

class FrameSender {
 public:
  virtual ~FrameSender() = default;
  virtual SendOutcome send(const FrameMessage& frame) = 0;  // encoded by encode_for_link
  virtual FrameMessage encode_for_link(const cv::Mat& color_bgr, const cv::Mat& depth,
                                       const CameraIntrinsics& intrinsics, std::uint64_t sequence,
                                       const FrameTimes& times) const = 0;
  virtual int reopen_count() const = 0;
  virtual std::string endpoint() const = 0;  // the PUB's bound endpoint (port resolved), or where REQs connect
};

// Throws swoop::Error(socket_error) for an endpoint that cannot be used.
std::unique_ptr<FrameSender> make_frame_sender(const FrameLinkConfig& config);

struct ReceivedFrame {
  DecodedFrame frame;
  bool has_capture_time = false;  // imagezmq carries none: capture and send times are the receipt time
  Instant received;  // on both clocks: the wall one to compare with the camera's stamps, the steady one for ages
  std::int64_t decoded_ns = 0;
  FrameMessage payloads;  // the message bytes as received, when the link keeps them
};

class FrameReceiver {
 public:
  virtual ~FrameReceiver() = default;
  // The next whole frame pair, or nothing within `timeout`. A message that is not a valid frame is refused
  // (the REP peer is answered "ERROR ...", so it is never left waiting) and thrown as swoop::Error.
  virtual std::optional<ReceivedFrame> receive(Milliseconds timeout) = 0;
  virtual std::string endpoint() const = 0;
  // A receiver that connects out (imagezmq_pub's SUB) reopens its link whenever it is lost
  // (persistent_connection.h); on TCP every receiver drops a connection over its message bounds
  // (zmtp_gate.h): one line for each, since the last call.
  virtual std::vector<std::string> take_link_resets() { return {}; }
};

// imagezmq carries no intrinsics: `intrinsics` (the receiver's configuration) are used for its frames.
std::unique_ptr<FrameReceiver> make_frame_receiver(const FrameLinkConfig& config, const CameraIntrinsics& intrinsics);

}  // namespace swoop
