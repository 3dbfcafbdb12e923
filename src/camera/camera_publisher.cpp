#include "camera/camera_publisher.h"

#include <chrono>
#include <ostream>
#include <thread>

#include "core/clock.h"
#include "core/error.h"

namespace swoop {

namespace {

using Clock = std::chrono::steady_clock;

// Sleeps until `when` in short slices, so that a stop ends a long wait (a gap in a recording) at once.
void sleep_until_or_stopped(Clock::time_point when, const std::atomic<bool>& stop) {
  constexpr auto kSlice = std::chrono::milliseconds(50);
  while (!stop && Clock::now() < when) std::this_thread::sleep_until(std::min(when, Clock::now() + kSlice));
}

// When each frame goes out: on the ticks of the frame rate (a tick already
// past is skipped and counted, so a slow link drops frames instead of queueing
// them), or, for recorded frames at their recorded rate, after the gap between
// their capture times.
class Pacer {
 public:
  Pacer(double fps, bool recorded_rate) : period_(period_of(fps)), recorded_rate_(recorded_rate) {}

  // Waits for the turn of a frame (recorded at `recorded_ns`, if it was); returns the ticks skipped.
  std::uint64_t wait(std::optional<std::int64_t> recorded_ns, const std::atomic<bool>& stop) {
    if (recorded_rate_ && recorded_ns) {
      if (has_previous_) {
        sleep_until_or_stopped(
            Clock::now() + std::chrono::nanoseconds(std::max<std::int64_t>(0, *recorded_ns - previous_ns_)), stop);
      }
      previous_ns_ = *recorded_ns;
      has_previous_ = true;
      return 0;
    }
    return period_ == Clock::duration::zero() ? 0 : wait_for_tick(stop);
  }
  // The source started over: its first frame has no gap to the one before.
  void restart() { has_previous_ = false; }

 private:
  static Clock::duration period_of(double fps) {
    if (fps <= 0.0) return Clock::duration::zero();
    return std::chrono::duration_cast<Clock::duration>(std::chrono::duration<double>(1.0 / fps));
  }
  std::uint64_t wait_for_tick(const std::atomic<bool>& stop) {
    std::uint64_t missed = 0;
    const auto now = Clock::now();
    while (next_ + period_ <= now) {
      next_ += period_;
      ++missed;
    }
    sleep_until_or_stopped(next_, stop);
    next_ += period_;
    return missed;
  }

  Clock::duration period_;
  bool recorded_rate_;
  Clock::time_point next_ = Clock::now();
  std::int64_t previous_ns_ = 0;
  bool has_previous_ = false;
};

}  // namespace

CameraPublisher::CameraPublisher(const CameraConfig& config, std::ostream& log)
    : config_(config), log_(log), sender_(make_frame_sender(config.link)) {}

bool CameraPublisher::done(const std::atomic<bool>& stop) const {
  return stop || (config_.max_frames != 0 && counters_.sent >= config_.max_frames);
}

void CameraPublisher::deliver(const FrameMessage& message, std::uint64_t sequence) {
  ++counters_.sent;
  const SendOutcome outcome = sender_->send(message);
  if (outcome.delivered) {
    ++counters_.delivered;
  } else if (!outcome.rejection.empty()) {
    ++counters_.refused;
    log_ << "camera: frame " << sequence << " refused: " << outcome.rejection << std::endl;
  } else {
    ++counters_.unanswered;
    log_ << "camera: frame " << sequence << " unanswered within " << config_.link.reply_timeout.count()
         << " ms; link reopened" << std::endl;
  }
  if (config_.print_frames && outcome.delivered) log_ << "camera: frame " << sequence << " delivered" << std::endl;
}

FrameMessage CameraPublisher::stamped(SourcedFrame frame, std::uint64_t sequence) const {
  const std::int64_t captured = now_ns();
  if (const auto* f = std::get_if<SourceFrame>(&frame)) {
    return sender_->encode_for_link(f->color_bgr, f->depth, f->intrinsics, sequence, {captured, 0});
  }
  if (config_.link.protocol != FrameProtocol::native) {
    throw Error(ErrorCode::invalid_argument, "recorded frames replay over the native protocol only");
  }
  FrameMessage message = std::move(std::get<FrameMessage>(frame));
  message.header = restamp_frame_header(message.header, {captured, captured});
  return message;
}

void CameraPublisher::run(FrameSource& source, const std::atomic<bool>& stop) {
  Pacer pacer(config_.fps, config_.recorded_rate);
  std::uint64_t since_start = 0;  // frames taken since the source last started
  for (std::uint64_t sequence = 1; !done(stop); ++sequence) {
    std::optional<SourcedFrame> frame = source.next();
    if (!frame && !source.end_note().empty()) log_ << "camera: " << source.end_note() << std::endl;
    if (!frame && config_.loop && since_start > 0) {
      source.rewind();
      pacer.restart();
      since_start = 0;
      frame = source.next();
    }
    if (!frame && sequence == 1) throw Error(ErrorCode::invalid_argument, "the frame source is empty");
    if (!frame) break;
    ++since_start;
    const auto* recorded = std::get_if<FrameMessage>(&*frame);
    counters_.skipped_ticks +=
        pacer.wait(recorded ? std::optional(frame_times_of(recorded->header).capture_ns) : std::nullopt, stop);
    if (done(stop)) break;
    deliver(stamped(std::move(*frame), sequence), sequence);
  }
}

}  // namespace swoop
