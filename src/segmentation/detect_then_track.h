#pragma once
// Detect-then-track: the detector (30-60 ms a frame on a CPU) runs on its own
// thread on the newest frame, at whatever rate it manages; every frame is
// segmented geometrically (a few ms) and its clusters labelled from the newest
// detection, so a class-named target comes at the geometric segmenter's
// latency. A detection older than the configured age labels nothing.

#include <atomic>
#include <memory>
#include <mutex>
#include <thread>

#include "core/latest_slot.h"
#include "segmentation/segmenter.h"

namespace swoop {

class DetectThenTrack : public Segmenter {
 public:
  // Loads the detector (throws its errors) and starts its thread.
  DetectThenTrack(const YoloxConfig& yolox, const GeometricSegmenterConfig& geometric, const FusionConfig& fusion,
                  const ColourSplitConfig& colour_split, double max_detection_age_s);
  ~DetectThenTrack() override;  // stops and joins the detector's thread
  DetectThenTrack(const DetectThenTrack&) = delete;
  DetectThenTrack& operator=(const DetectThenTrack&) = delete;

  // Hands the frame to the detector (the colour image is shared, not copied: it must not be written after) and
  // returns its clusters labelled from the newest detection young enough.
  std::vector<Instance> segment(const cv::Mat& color_bgr, const cv::Mat& depth, const CameraIntrinsics& k) override;
  DetectionUse detection_use() const override { return use_; }
  void track(const std::optional<cv::Rect>& target_box_px) override { tracked_ = target_box_px; }
  std::string engine_summary() const override { return swoop::engine_summary("yolox", detector_.network()); }

 private:
  struct Frame {
    cv::Mat color_bgr;
    std::int64_t seen_ns = 0;  // steady clock
    std::optional<cv::Rect> tracked;  // the target on the frame before: the detector zooms on it
  };
  struct Detections {
    std::vector<Detection> detections;
    std::int64_t seen_ns = 0;  // of the frame they were detected on
    double detect_ms = 0.0;
    std::string error;  // the detector's, when it refused the frame
  };
  void detect_frames();
  std::optional<Detections> newest() const;

  YoloxDetector detector_;
  GeometryForCamera geometry_;
  FusionConfig fusion_;
  ColourSplitConfig colour_split_;
  std::int64_t max_age_ns_;
  DetectionUse use_;
  std::optional<cv::Rect> tracked_;  // the caller's thread's
  LatestSlot<Frame> frames_;
  mutable std::mutex newest_mutex_;
  std::optional<Detections> newest_;
  std::atomic<bool> stop_{false};
  std::thread thread_;
};

}  // namespace swoop
