#include "segmentation/prompted_track.h"

#include "core/clock.h"
#include "core/error.h"
#include "core/stopwatch.h"
#include "segmentation/colour_split.h"
#include "segmentation/earlier_instances.h"

namespace swoop {

PromptedTrack::PromptedTrack(std::unique_ptr<Segmenter> slow, const SegmenterConfig& config, double max_age_s)
    : slow_(std::move(slow)),
      slow_summary_(slow_->engine_summary()),
      geometry_(config.geometric),
      colour_split_(config.colour_split),
      max_age_ns_(static_cast<std::int64_t>(max_age_s * 1e9)),
      thread_([this] { segment_frames(); }) {}

PromptedTrack::~PromptedTrack() {
  stop_ = true;
  thread_.join();
}

void PromptedTrack::segment_frames() {
  while (!stop_) {
    std::optional<Frame> frame = frames_.take(std::chrono::milliseconds(50));
    if (!frame) continue;
    Segmented s;
    s.seen_ns = frame->seen_ns;
    const Stopwatch time;
    try {
      slow_->track(frame->tracked);
      s.instances = slow_->segment(frame->color_bgr, frame->depth, frame->intrinsics);
    } catch (const std::exception& e) {  // the frame has no instances; the thread goes on
      s.error = e.what();
    }
    s.ms = time.elapsed_ms();
    const std::lock_guard lock(newest_mutex_);
    newest_ = std::move(s);
  }
}

std::vector<Instance> PromptedTrack::segment(const cv::Mat& color, const cv::Mat& depth, const CameraIntrinsics& k) {
  if (color.empty() || color.type() != CV_8UC3 || color.size() != depth.size()) {
    throw Error(ErrorCode::invalid_argument, "prompted masks need an 8-bit 3-channel colour image of the depth's size");
  }
  const GeometricSegmenter& geometry = geometry_(k);
  const FrameGeometry frame = geometry.analyse(depth);
  std::optional<Segmented> newest;
  {
    const std::lock_guard lock(newest_mutex_);
    newest = newest_;
  }
  const std::int64_t seen_ns = steady_ns();
  frames_.put({color, depth, k, seen_ns, tracked_});
  std::vector<Instance> clusters = split_by_colour(geometry.segment(frame), color, frame, geometry, colour_split_);
  use_ = {};
  if (!newest) {
    use_.note = "no prompted masks yet";
    return clusters;
  }
  const std::int64_t age_ns = seen_ns - newest->seen_ns;
  if (!newest->error.empty() || age_ns > max_age_ns_) {
    use_.note = !newest->error.empty() ? "the prompted segmenter refused the newest frame: " + newest->error
                                       : "newest prompted masks " + std::to_string(age_ns / 1000000) +
                                             " ms old, older than " + std::to_string(max_age_ns_ / 1000000) + " ms";
    return clusters;
  }
  use_ = {newest->ms, static_cast<double>(age_ns) * 1e-6, ""};
  std::vector<Instance> out = label_from_earlier(clusters, newest->instances, frame, geometry);
  if (!frame.planes.empty()) {
    for (Instance& i : out) i.support_up_camera = frame.planes.front().normal;
  }
  return out;
}

std::string PromptedTrack::engine_summary() const { return slow_summary_ + " (on its own thread)"; }

}  // namespace swoop
