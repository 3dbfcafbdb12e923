#include "vision/target_smoother.h"

#include <stdexcept>

#include "core/statistics.h"

namespace swoop {

namespace {

Eigen::Vector3d componentwise_median(const std::deque<TimedTarget>& targets) {
  Eigen::Vector3d m;
  for (int axis = 0; axis < 3; ++axis) {
    std::vector<double> values;
    for (const TimedTarget& t : targets) values.push_back(t.target.metres[axis]);
    m[axis] = median(std::move(values));
  }
  return m;
}

Eigen::Vector3d mean(const std::deque<TimedTarget>& targets) {
  Eigen::Vector3d sum = Eigen::Vector3d::Zero();
  for (const TimedTarget& t : targets) sum += t.target.metres;
  return sum / static_cast<double>(targets.size());
}

bool all_within(const std::deque<TimedTarget>& targets, const Eigen::Vector3d& centre, double gate_m) {
  for (const TimedTarget& t : targets) {
    if ((t.target.metres - centre).norm() > gate_m) return false;
  }
  return true;
}

}  // namespace

TargetSmoother::TargetSmoother(const SmoothingConfig& config) : config_(config) {
  if (config.window == 0) throw std::invalid_argument("smoothing window must hold at least one estimate");
  if (!(config.gate_m > 0.0) || !(config.max_age_s > 0.0) || config.relock_after == 0) {
    throw std::invalid_argument("smoothing gate, maximum age and relock count must be positive");
  }
}

bool TargetSmoother::add(const TimedTarget& estimate) {
  if (config_.mode == SmoothingMode::robust) return add_robust(estimate);
  window_.push_back(estimate);
  const std::size_t keep = config_.mode == SmoothingMode::none ? 1 : config_.window;
  while (window_.size() > keep) window_.pop_front();
  return true;
}

bool TargetSmoother::add_robust(const TimedTarget& estimate) {
  constexpr std::size_t kMinForGate = 3;  // a median of fewer is no reference
  if (window_.size() < kMinForGate ||
      (estimate.target.metres - componentwise_median(window_)).norm() <= config_.gate_m) {
    window_.push_back(estimate);
    if (window_.size() > config_.window) window_.pop_front();
    outliers_.clear();
    return true;
  }
  outliers_.push_back(estimate);
  if (outliers_.size() > config_.relock_after) outliers_.pop_front();
  if (outliers_.size() == config_.relock_after &&
      all_within(outliers_, componentwise_median(outliers_), config_.gate_m)) {
    window_ = std::move(outliers_);
    outliers_.clear();
    return true;
  }
  return false;
}

// Estimates stamped further ahead than their age limit were made before this machine's clock stepped back
// (they come first: the window is in arrival order): as stale as the old ones.
void TargetSmoother::forget_outside(std::int64_t oldest_ns, std::int64_t newest_ns) {
  const auto outside = [&](const TimedTarget& e) { return e.time_ns < oldest_ns || e.time_ns > newest_ns; };
  while (!window_.empty() && outside(window_.front())) window_.pop_front();
  while (!outliers_.empty() && outside(outliers_.front())) outliers_.pop_front();
}

std::optional<Position<WorldFrame>> TargetSmoother::current(std::int64_t now_ns) {
  const auto max_age_ns = static_cast<std::int64_t>(config_.max_age_s * 1e9);
  forget_outside(now_ns - max_age_ns, now_ns + max_age_ns);
  if (window_.empty()) return std::nullopt;
  if (config_.mode == SmoothingMode::robust) return Position<WorldFrame>{componentwise_median(window_)};
  return Position<WorldFrame>{mean(window_)};
}

const ConfigTable<SmoothingConfig>& smoothing_fields() {
  static const ConfigTable<SmoothingConfig> table = [] {
    ConfigTable<SmoothingConfig> t;
    t.choice("mode", kSmoothingNames,
             "what is sent: the window's robust mean, its plain mean (the original's) or "
             "the latest",
             &SmoothingConfig::mode)
        .value("window", "", "estimates in the window (the original's 10)", &SmoothingConfig::window,
               Bound::at_least_one)
        .value("gate_m", "m", "robust: farther from the window's median is an outlier", &SmoothingConfig::gate_m,
               Bound::positive)
        .value("relock_after", "", "robust: this many agreeing outliers in a row restart the window",
               &SmoothingConfig::relock_after, Bound::at_least_one)
        .value("max_age_s", "s", "estimates older than this are forgotten", &SmoothingConfig::max_age_s,
               Bound::positive);
    return t;
  }();
  return table;
}

}  // namespace swoop
