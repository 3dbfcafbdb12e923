#include "vision/frame_intake.h"

namespace swoop {

std::int64_t reference_wall_ns(const ReceivedFrame& f, const ServingConfig& serving) {
  return serving.age_from_receipt ? f.received.wall_ns : f.frame.times.capture_ns;
}

std::int64_t reference_steady_ns(const ReceivedFrame& f, const ServingConfig& serving) {
  return f.received.steady_of(reference_wall_ns(f, serving));
}

FrameIntake::FrameIntake(FrameReceiver& receiver, const ServingConfig& serving,
                         std::function<std::vector<std::string>()> refusals, LatestSlot<ReceivedFrame>& frames,
                         ServerLog& log)
    : receiver_(receiver),
      serving_(serving),
      freshness_(freshness_of(serving)),
      refusals_(std::move(refusals)),
      frames_(frames),
      log_(log) {}

bool FrameIntake::stamped_ahead(const ReceivedFrame& f) {
  const std::int64_t reference = reference_steady_ns(f, serving_), now = steady_ns();
  if (!freshness_.stamped_ahead(reference, now)) return false;
  std::uint64_t n = 0;
  log_.count([&](VisionCounters& c) { n = ++c.frames_from_future; });
  if (n == 1) {
    log_.say("vision: refused frame ", f.frame.sequence, ": stamped ", milliseconds(-freshness_.age_s(reference, now)),
             " ms ahead of this clock (more than ", milliseconds(serving_.max_capture_lead_s),
             " ms); such frames are counted in the summary\n");
  }
  return true;
}

void FrameIntake::step(Milliseconds poll) {
  log_.note_link_events("frame", receiver_.endpoint(), receiver_.take_link_resets(),
                        &VisionCounters::frame_link_resets);
  log_.note_link_events("frame", receiver_.endpoint(), refusals_(), &VisionCounters::clients_refused);
  try {
    if (auto frame = receiver_.receive(poll)) {
      if (stamped_ahead(*frame)) return;
      const bool replaced = frames_.put(std::move(*frame));
      log_.count([&](VisionCounters& c) {
        ++c.frames_received;
        c.frames_overwritten += replaced;
      });
    }
  } catch (const Error& e) {
    log_.count([](VisionCounters& c) { ++c.frames_refused; });
    log_.say("vision: refused a frame (", kErrorCodeNames.name(e.code()), "): ", e.what(), "\n");
  }
}

}  // namespace swoop
