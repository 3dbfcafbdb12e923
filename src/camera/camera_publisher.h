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

#include "camera/source_frame.h"
#include "transport/frame_link.h"
#include "transport/frame_recording.h"

namespace swoop {

struct CameraConfig {
  FrameLinkConfig link;
  double fps = 15.0;             // 0: as fast as the link allows
  std::uint64_t max_frames = 0;  // stop after this many sent; 0: until stopped
  bool loop = true;              // start the source over at its end
  bool recorded_rate = false;    // replay: pace as recorded (else by fps)
  bool print_frames = false;
};

struct CameraCounters {
  std::uint64_t sent = 0, delivered = 0, refused = 0, unanswered = 0, skipped_ticks = 0;
};

class CameraPublisher {
 public:
  CameraPublisher(const CameraConfig& config, std::ostream& log);  // throws socket_error

  // Live frames: stamped, encoded and sent one per tick.
  void run(const std::vector<SourceFrame>& frames, const std::atomic<bool>& stop);
  // A recording: the same payload bytes, restamped as captured now (native protocol only).
  void replay(FrameRecordingReader& recording, const std::atomic<bool>& stop);

  const CameraCounters& counters() const { return counters_; }

 private:
  void deliver(const FrameMessage& message, std::uint64_t sequence);
  bool done(const std::atomic<bool>& stop) const;

  CameraConfig config_;
  std::ostream& log_;
  std::unique_ptr<FrameSender> sender_;
  CameraCounters counters_;
};

}  // namespace swoop
