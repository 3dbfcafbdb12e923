#pragma once
// Per-frame latency accounting along the whole path: captured -> encoded and
// sent (camera clock; one moment: the message is stamped when its encoding ends
// and goes to the socket at once, so the "encode" stage ends there) -> received -> decoded -> picked up by the planner,
// with the drone pose at capture (it may wait for the bridge's next pose) -> segmented -> planned -> placed in the
// world and replied at the bridge's next pose (vision clock). Across two machines the camera-side stages need
// synchronised clocks (chrony/PTP); on one machine they are exact.

#include <array>
#include <cstdint>
#include <deque>
#include <fstream>
#include <mutex>
#include <string>
#include <vector>

#include "core/enum_names.h"

namespace swoop {

enum class LatencyStage { encode, transit, decode, wait, segment, plan, reply, total };
inline constexpr std::size_t kLatencyStages = 8;
inline constexpr EnumNames<LatencyStage, kLatencyStages> kLatencyStageNames{{{{LatencyStage::encode, "encode"},
                                                                              {LatencyStage::transit, "transit"},
                                                                              {LatencyStage::decode, "decode"},
                                                                              {LatencyStage::wait, "wait"},
                                                                              {LatencyStage::segment, "segment"},
                                                                              {LatencyStage::plan, "plan"},
                                                                              {LatencyStage::reply, "reply"},
                                                                              {LatencyStage::total, "total"}}},
                                                                            "latency stage"};

// Timestamps of one frame on the system clock, in nanoseconds since the epoch.
struct FrameTimeline {
  std::uint64_t sequence = 0;
  std::int64_t captured_ns = 0, sent_ns = 0, received_ns = 0, decoded_ns = 0, picked_ns = 0, segmented_ns = 0,
               planned_ns = 0, replied_ns = 0;
  // The detection that labelled the frame: the detector's own time on its frame, and its age here (from that
  // frame to this one; 0 when detected on this frame). -1: no detection.
  double detect_ms = -1.0, detection_age_ms = -1.0;
  std::array<double, kLatencyStages> stage_ms() const;
  // The planner took the frame at `picked` and went no further (too old, no pose for it): segment and plan take
  // no time, so no stage up to the plan reads as less than zero.
  void stop_at_pickup(std::int64_t picked) { picked_ns = segmented_ns = planned_ns = picked; }
};

struct StageSummary {
  double p50_ms = 0.0, p95_ms = 0.0, max_ms = 0.0;
};

// The summaries cover the newest kWindow frames (about 11 minutes at 15 fps): what a long flight keeps is
// bounded, and so is the cost of a summary. Thread-safe: frames come from the reply thread, summaries are
// made on another.
class LatencyLog {
 public:
  static constexpr std::size_t kWindow = 10000;
  // With a path, every frame is also written as one CSV row (sequence, the timestamps, the stage durations).
  explicit LatencyLog(const std::string& csv_path = "");  // throws swoop::Error(unreadable_file)

  void add(const FrameTimeline& frame);
  std::size_t size() const;  // every frame added, the window's and older
  std::array<StageSummary, kLatencyStages> summary() const;
  // One line per stage, "  encode   4.10  5.00  6.20", then the detector's and the detection age's over the
  // frames a detection labelled, when any.
  std::string summary_text() const;

 private:
  std::array<StageSummary, kLatencyStages> summary_locked() const;
  std::string summary_text_locked() const;

  mutable std::mutex mutex_;
  std::deque<std::array<double, kLatencyStages>> frames_;
  std::deque<double> detect_ms_, detection_age_ms_;
  std::size_t added_ = 0;
  std::ofstream csv_;
};

}  // namespace swoop
