#include "vision/latency.h"

#include <iomanip>
#include <sstream>

#include "core/error.h"
#include "core/statistics.h"

namespace swoop {

namespace {

double ms_between(std::int64_t from_ns, std::int64_t to_ns) { return static_cast<double>(to_ns - from_ns) * 1e-6; }

StageSummary summarise(const std::vector<double>& values) {
  return {quantile(values, 0.5), quantile(values, 0.95), quantile(values, 1.0)};
}

StageSummary summarise(const std::deque<double>& window) {
  return summarise(std::vector<double>(window.begin(), window.end()));
}

template <class T>
void keep_window(std::deque<T>& values) {
  if (values.size() > LatencyLog::kWindow) values.pop_front();
}

void print_row(std::ostream& text, const std::string& name, const StageSummary& s) {
  text << "  " << std::left << std::setw(8) << name << std::right << std::setw(9) << s.p50_ms << std::setw(9)
       << s.p95_ms << std::setw(9) << s.max_ms << "\n";
}

}  // namespace

std::array<double, kLatencyStages> FrameTimeline::stage_ms() const {
  return {ms_between(captured_ns, sent_ns),   ms_between(sent_ns, received_ns),    ms_between(received_ns, decoded_ns),
          ms_between(decoded_ns, picked_ns),  ms_between(picked_ns, segmented_ns), ms_between(segmented_ns, planned_ns),
          ms_between(planned_ns, replied_ns), ms_between(captured_ns, replied_ns)};
}

LatencyLog::LatencyLog(const std::string& csv_path) {
  if (csv_path.empty()) return;
  csv_.open(csv_path);
  if (!csv_) throw Error(ErrorCode::unreadable_file, csv_path + ": cannot write");
  csv_ << "sequence,captured_ns,sent_ns,received_ns,decoded_ns,picked_ns,segmented_ns,planned_ns,replied_ns";
  for (std::size_t s = 0; s < kLatencyStages; ++s)
    csv_ << "," << kLatencyStageNames.name(static_cast<LatencyStage>(s)) << "_ms";
  csv_ << ",detect_ms,detection_age_ms\n";
}

void LatencyLog::add(const FrameTimeline& f) {
  const std::lock_guard lock(mutex_);
  ++added_;
  frames_.push_back(f.stage_ms());
  keep_window(frames_);
  if (f.detect_ms >= 0.0) {
    detect_ms_.push_back(f.detect_ms);
    detection_age_ms_.push_back(f.detection_age_ms);
    keep_window(detect_ms_);
    keep_window(detection_age_ms_);
  }
  if (!csv_.is_open()) return;
  csv_ << f.sequence << "," << f.captured_ns << "," << f.sent_ns << "," << f.received_ns << "," << f.decoded_ns << ","
       << f.picked_ns << "," << f.segmented_ns << "," << f.planned_ns << "," << f.replied_ns;
  for (double ms : frames_.back()) csv_ << "," << ms;
  csv_ << "," << f.detect_ms << "," << f.detection_age_ms << "\n";
  csv_.flush();
}

std::size_t LatencyLog::size() const {
  const std::lock_guard lock(mutex_);
  return added_;
}

std::array<StageSummary, kLatencyStages> LatencyLog::summary() const {
  const std::lock_guard lock(mutex_);
  return summary_locked();
}

std::array<StageSummary, kLatencyStages> LatencyLog::summary_locked() const {
  std::array<StageSummary, kLatencyStages> out{};
  for (std::size_t s = 0; s < kLatencyStages; ++s) {
    std::vector<double> values;
    values.reserve(frames_.size());
    for (const auto& frame : frames_) values.push_back(frame[s]);
    out[s] = summarise(values);
  }
  return out;
}

std::string LatencyLog::summary_text() const {
  const std::lock_guard lock(mutex_);
  return summary_text_locked();
}

std::string LatencyLog::summary_text_locked() const {
  std::ostringstream text;
  text << "latency over ";
  if (added_ > frames_.size()) text << "the newest " << frames_.size() << " of ";
  text << added_ << " planned frame(s), ms (p50 / p95 / max):\n" << std::fixed << std::setprecision(2);
  const auto stages = summary_locked();
  for (std::size_t s = 0; s < kLatencyStages; ++s)
    print_row(text, kLatencyStageNames.name(static_cast<LatencyStage>(s)), stages[s]);
  if (!detect_ms_.empty()) {
    text << "  the detection each frame used, over " << detect_ms_.size() << " frame(s):\n";
    print_row(text, "detector", summarise(detect_ms_));
    print_row(text, "det. age", summarise(detection_age_ms_));
  }
  return text.str();
}

}  // namespace swoop
