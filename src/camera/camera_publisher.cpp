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

// Waits for the next tick of `period` after `start`; returns how many ticks were missed.
std::uint64_t wait_for_tick(Clock::time_point& next, Clock::duration period, const std::atomic<bool>& stop) {
  std::uint64_t missed = 0;
  const auto now = Clock::now();
  while (next + period <= now) {
    next += period;
    ++missed;
  }
  sleep_until_or_stopped(next, stop);
  next += period;
  return missed;
}

Clock::duration period_of(double fps) {
  if (fps <= 0.0) return Clock::duration::zero();
  return std::chrono::duration_cast<Clock::duration>(std::chrono::duration<double>(1.0 / fps));
}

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

void CameraPublisher::run(const std::vector<SourceFrame>& frames, const std::atomic<bool>& stop) {
  if (frames.empty()) throw Error(ErrorCode::invalid_argument, "the frame source is empty");
  const Clock::duration period = period_of(config_.fps);
  auto next = Clock::now();
  for (std::uint64_t sequence = 1; !done(stop); ++sequence) {
    const std::size_t index = (sequence - 1) % frames.size();
    if (!config_.loop && sequence > frames.size()) break;
    if (period != Clock::duration::zero()) counters_.skipped_ticks += wait_for_tick(next, period, stop);
    if (done(stop)) break;
    const SourceFrame& f = frames[index];
    const std::int64_t captured = now_ns();
    deliver(sender_->encode_for_link(f.color_bgr, f.depth, f.intrinsics, sequence, {captured, 0}), sequence);
  }
}

void CameraPublisher::replay(FrameRecordingReader& recording, const std::atomic<bool>& stop) {
  if (config_.link.protocol != FrameProtocol::native) {
    throw Error(ErrorCode::invalid_argument, "a recording replays over the native protocol only");
  }
  const Clock::duration period = period_of(config_.fps);
  auto next = Clock::now();
  std::optional<std::int64_t> previous_capture;
  for (std::uint64_t sequence = 1; !done(stop); ++sequence) {
    std::optional<FrameMessage> message = recording.next();
    if (!message && config_.loop && sequence > 1) {
      recording.rewind();
      previous_capture.reset();
      message = recording.next();
    }
    if (!message) break;
    const std::int64_t recorded = frame_times_of(message->header).capture_ns;
    if (config_.recorded_rate && previous_capture) {
      const auto gap = std::chrono::nanoseconds(std::max<std::int64_t>(0, recorded - *previous_capture));
      sleep_until_or_stopped(Clock::now() + gap, stop);
    } else if (!config_.recorded_rate && period != Clock::duration::zero()) {
      counters_.skipped_ticks += wait_for_tick(next, period, stop);
    }
    if (done(stop)) break;
    previous_capture = recorded;
    const std::int64_t captured = now_ns();
    message->header = restamp_frame_header(message->header, {captured, captured});
    deliver(*message, sequence);
  }
}

}  // namespace swoop
