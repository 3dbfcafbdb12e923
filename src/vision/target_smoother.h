#pragma once
// Output smoothing of the world-frame target across frames. The original sent
// the mean of its last 10 estimates: one bad mask drags the mean for 10 frames.
// The robust default keeps a window of accepted estimates and answers their
// component-wise median; an estimate farther than a gate from that median is
// held back as an outlier, unless several in a row agree with each other (the
// object moved, or the first lock was wrong): then the window restarts from
// them. Estimates older than a maximum age drop out in every mode, so the
// smoothed target never rests on stale frames.

#include <cstdint>
#include <deque>
#include <optional>

#include "core/config_table.h"
#include "core/enum_names.h"
#include "geometry/frames.h"

namespace swoop {

enum class SmoothingMode { none, mean_of_last, robust };
inline constexpr EnumNames<SmoothingMode, 3> kSmoothingNames{
    {{{SmoothingMode::none, "none"}, {SmoothingMode::mean_of_last, "mean_of_last"}, {SmoothingMode::robust, "robust"}}},
    "smoothing mode"};

struct SmoothingConfig {
  SmoothingMode mode = SmoothingMode::robust;
  std::size_t window = 10;       // the original's 10
  double gate_m = 0.10;          // robust: farther from the window's median is an outlier
  std::size_t relock_after = 3;  // robust: this many agreeing outliers in a row restart the window
  double max_age_s = 2.0;        // estimates older than this are forgotten
};

// The "vision.smoothing" section of the configuration.
const ConfigTable<SmoothingConfig>& smoothing_fields();

struct TimedTarget {
  Position<WorldFrame> target;
  std::int64_t time_ns = 0;  // capture time of the frame it came from
};

class TargetSmoother {
 public:
  explicit TargetSmoother(const SmoothingConfig& config = {});

  // False when the robust mode held the estimate back as an outlier.
  bool add(const TimedTarget& estimate);
  // The smoothed target over the estimates still young enough at `now_ns`; nothing when none is.
  std::optional<Position<WorldFrame>> current(std::int64_t now_ns);

  std::size_t size() const { return window_.size(); }

 private:
  void forget_outside(std::int64_t oldest_ns, std::int64_t newest_ns);
  bool add_robust(const TimedTarget& estimate);

  SmoothingConfig config_;
  std::deque<TimedTarget> window_;
  std::deque<TimedTarget> outliers_;
};

}  // namespace swoop
