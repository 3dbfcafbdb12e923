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
#include "core/endpoints.h"
#include "core/enum_names.h"
#include "curve/link_security.h"
#include "wire/frame_message.h"
#include "wire/frame_receiver.h"
#include "zmq/lazy_pirate.h"

namespace swoop {

enum class FrameProtocol { native, imagezmq, imagezmq_pub };
inline constexpr EnumNames<FrameProtocol, 3> kFrameProtocolNames{{{{FrameProtocol::native, "native"},
                                                                   {FrameProtocol::imagezmq, "imagezmq"},
                                                                   {FrameProtocol::imagezmq_pub, "imagezmq_pub"}}},
                                                                 "frame protocol"};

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

// imagezmq carries no intrinsics: `intrinsics` (the receiver's configuration) are used for its frames.
std::unique_ptr<FrameReceiver> make_frame_receiver(const FrameLinkConfig& config, const CameraIntrinsics& intrinsics);

}  // namespace swoop
