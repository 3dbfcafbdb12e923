#pragma once
// Prompted masks in a stream: the prompted mask model's encoder takes half a
// second a frame on a CPU, longer than a frame may wait. As detect-then-track
// does with the detector, the whole prompted segmentation (detections, the
// model's masks cleaned with depth) runs on its own thread on the newest frame,
// at whatever rate it manages; every frame is segmented by depth at once and its
// clusters told apart and named by the newest prompted instances
// (earlier_instances.h). Older ones than the configured age tell nothing, and
// the reason says so.

#include <atomic>
#include <memory>
#include <mutex>
#include <thread>

#include "core/latest_slot.h"
#include "segmentation/segmenter.h"

namespace swoop {

class PromptedTrack : public Segmenter {
 public:
  // `slow`: the prompted segmenter the thread runs (make_segmenter with masks prompted); `config`: this frame's
  // own clusters (geometric, colour split). Starts the thread.
  PromptedTrack(std::unique_ptr<Segmenter> slow, const SegmenterConfig& config, double max_age_s);
  ~PromptedTrack() override;  // stops and joins the thread
  PromptedTrack(const PromptedTrack&) = delete;
  PromptedTrack& operator=(const PromptedTrack&) = delete;

  // Hands the frame to the thread (the images are shared, not copied: they must not be written after).
  std::vector<Instance> segment(const cv::Mat& color_bgr, const cv::Mat& depth, const CameraIntrinsics& k) override;
  DetectionUse detection_use() const override { return use_; }
  void track(const std::optional<cv::Rect>& target_box_px) override { tracked_ = target_box_px; }
  std::string engine_summary() const override;

 private:
  struct Frame {
    cv::Mat color_bgr, depth;
    CameraIntrinsics intrinsics;
    std::int64_t seen_ns = 0;  // steady clock
    std::optional<cv::Rect> tracked;
  };
  struct Segmented {
    std::vector<Instance> instances;
    std::int64_t seen_ns = 0;
    double ms = 0.0;
    std::string error;
  };
  void segment_frames();

  std::unique_ptr<Segmenter> slow_;
  std::string slow_summary_;
  GeometryForCamera geometry_;
  ColourSplitConfig colour_split_;
  std::int64_t max_age_ns_;
  DetectionUse use_;
  std::optional<cv::Rect> tracked_;
  LatestSlot<Frame> frames_;
  mutable std::mutex newest_mutex_;
  std::optional<Segmented> newest_;
  std::atomic<bool> stop_{false};
  std::thread thread_;
};

}  // namespace swoop
