#pragma once
// The onboard publisher: grab a frame on every tick of the frame rate, encode
// it, send it, wait (bounded) for the receiver's answer. A tick that finds the
// previous frame still in flight is skipped, so a slow link or receiver drops
// frames instead of queueing them: the frame that goes out is always the
// newest. A receiver that stops answering costs one timeout, then the link is
// reopened and the next frame goes to the restarted receiver.

#include <atomic>
#include <cstdint>
#include <iosfwd>
#include <vector>

#include "camera/frame_source.h"
#include "transport/frame_link.h"

namespace swoop {

struct CameraConfig {
  FrameLinkConfig link;
  double fps = 15.0;             // 0: as fast as the link allows
  std::uint64_t max_frames = 0;  // stop after this many sent; 0: until stopped
  bool loop = true;              // start the source over at its end
  bool recorded_rate = false;    // frames as recorded: paced by their recorded capture times instead of fps
  bool print_frames = false;
};

struct CameraCounters {
  std::uint64_t sent = 0, delivered = 0, refused = 0, unanswered = 0, skipped_ticks = 0;
};

class CameraPublisher {
 public:
  CameraPublisher(const CameraConfig& config, std::ostream& log);  // throws socket_error

  // Sends the source's frames until it ends (or, looping, until stopped or max_frames): frames to encode are
  // stamped as captured now and encoded; recorded ones keep their payload bytes and are restamped (native
  // protocol only). Throws swoop::Error(invalid_argument) for an empty source, and for a recorded frame on
  // another protocol.
  void run(FrameSource& source, const std::atomic<bool>& stop);

  const CameraCounters& counters() const { return counters_; }

 private:
  void deliver(const FrameMessage& message, std::uint64_t sequence);
  FrameMessage stamped(SourcedFrame frame, std::uint64_t sequence) const;
  bool done(const std::atomic<bool>& stop) const;

  CameraConfig config_;
  std::ostream& log_;
  std::unique_ptr<FrameSender> sender_;
  CameraCounters counters_;
};

}  // namespace swoop
