#include "segmentation/detect_then_track.h"

#include "core/clock.h"
#include "core/error.h"
#include "core/stopwatch.h"
#include "segmentation/detection_passes.h"

namespace swoop {

DetectThenTrack::DetectThenTrack(const YoloxConfig& yolox, const GeometricSegmenterConfig& geometric,
                                 const FusionConfig& fusion, const ColourSplitConfig& colour_split,
                                 double max_detection_age_s)
    : detector_(yolox),
      geometry_(geometric),
      fusion_(fusion),
      colour_split_(colour_split),
      max_age_ns_(static_cast<std::int64_t>(max_detection_age_s * 1e9)),
      thread_([this] { detect_frames(); }) {}

DetectThenTrack::~DetectThenTrack() {
  stop_ = true;
  thread_.join();
}

void DetectThenTrack::detect_frames() {
  while (!stop_) {
    std::optional<Frame> frame = frames_.take(std::chrono::milliseconds(50));
    if (!frame) continue;
    Detections d;
    d.seen_ns = frame->seen_ns;
    const Stopwatch time;
    try {
      d.detections = detect_in_passes(detector_, frame->color_bgr, frame->tracked, detector_.config().passes);
    } catch (const std::exception& e) {  // swoop::Error or OpenCV's: the frame has no detections, the thread goes on
      d.error = e.what();
    }
    d.detect_ms = time.elapsed_ms();
    const std::lock_guard lock(newest_mutex_);
    newest_ = std::move(d);
  }
}

std::optional<DetectThenTrack::Detections> DetectThenTrack::newest() const {
  const std::lock_guard lock(newest_mutex_);
  return newest_;
}

std::vector<Instance> DetectThenTrack::segment(const cv::Mat& color, const cv::Mat& depth, const CameraIntrinsics& k) {
  if (color.empty() || color.type() != CV_8UC3) {
    throw Error(ErrorCode::invalid_argument, "detect-then-track needs an 8-bit 3-channel colour image");
  }
  const GeometricSegmenter& geometry = geometry_(k);
  const FrameGeometry frame = geometry.analyse(depth);  // checks the depth against the camera first
  if (color.size() != depth.size()) {
    throw Error(ErrorCode::size_mismatch, "detect-then-track: colour and depth differ in size");
  }
  // The newest detection before this frame goes to the detector: always one of an earlier frame (a real
  // detector never finishes within this frame's few milliseconds anyway).
  const std::optional<Detections> d = newest();
  const std::int64_t seen_ns = steady_ns();
  frames_.put({color, seen_ns, tracked_});
  std::vector<Instance> clusters = split_by_colour(geometry.segment(frame), color, frame, geometry, colour_split_);
  use_ = {};
  if (!d) {
    use_.note = "no detection yet";
    return clusters;
  }
  const std::int64_t age_ns = seen_ns - d->seen_ns;
  if (!d->error.empty() || age_ns > max_age_ns_) {
    use_.note = !d->error.empty() ? "the detector refused the newest frame: " + d->error
                                  : "newest detection " + std::to_string(age_ns / 1000000) + " ms old, older than " +
                                        std::to_string(max_age_ns_ / 1000000) + " ms";
    return clusters;
  }
  use_ = {d->detect_ms, static_cast<double>(age_ns) * 1e-6, ""};
  return fuse_detections(d->detections, clusters, frame, geometry, DetectionSource::earlier_frame, fusion_);
}

}  // namespace swoop
