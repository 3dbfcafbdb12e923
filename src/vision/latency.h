#pragma once
// Per-frame latency accounting along the whole path: captured -> encoded and
// sent (camera clock; one moment: the message is stamped when its encoding ends
// and goes to the socket at once, so the "encode" stage ends there) -> received -> decoded -> picked up by the planner,
// with the drone pose at capture (it may wait for the bridge's next pose) -> segmented -> planned -> placed in the
// world and replied at the bridge's next pose (vision clock). Across two machines the camera-side stages need
// synchronised clocks (chrony/PTP); on one machine they are exact.

#include <array>
#include <cstdint>
#include <fstream>
#include <string>
#include <vector>

namespace swoop {

enum class LatencyStage { encode, transit, decode, wait, segment, plan, reply, total };
inline constexpr std::size_t kLatencyStages = 8;
const char* to_string(LatencyStage stage);

// Timestamps of one frame on the system clock, in nanoseconds since the epoch.
struct FrameTimeline {
  std::uint64_t sequence = 0;
  std::int64_t captured_ns = 0, sent_ns = 0, received_ns = 0, decoded_ns = 0, picked_ns = 0, segmented_ns = 0,
               planned_ns = 0, replied_ns = 0;
  // The detection that labelled the frame: the detector's own time on its frame, and its age here (from that
  // frame to this one; 0 when detected on this frame). -1: no detection.
  double detect_ms = -1.0, detection_age_ms = -1.0;
  std::array<double, kLatencyStages> stage_ms() const;
};

struct StageSummary {
  double p50_ms = 0.0, p95_ms = 0.0, max_ms = 0.0;
};

class LatencyLog {
 public:
  // With a path, every frame is also written as one CSV row (sequence, the timestamps, the stage durations).
  explicit LatencyLog(const std::string& csv_path = "");  // throws swoop::Error(unreadable_file)

  void add(const FrameTimeline& frame);
  std::size_t size() const { return frames_.size(); }
  std::array<StageSummary, kLatencyStages> summary() const;
  // Over the frames a detection labelled; zeros when none was.
  StageSummary detector_summary() const;
  StageSummary detection_age_summary() const;
  // One line per stage, "  encode   4.10  5.00  6.20", then the detector's and the detection age's when any.
  std::string summary_text() const;

 private:
  std::vector<std::array<double, kLatencyStages>> frames_;
  std::vector<double> detect_ms_, detection_age_ms_;
  std::ofstream csv_;
};

}  // namespace swoop
