// How far the named object is found: the real mustard frame seen from farther (sim/farther_view.h), through the
// whole perception (YOLOX-Nano, masks from depth, target rules, the planner), with tiles and with the zoom on a
// track (segmentation/detection_passes.h). Skipped, with the path, without the data or the model.

#include <gtest/gtest.h>

#include <filesystem>

#include "io/real_data.h"
#include "sim/farther_view.h"
#include "support/test_data.h"
#include "vision/perception.h"

namespace swoop {
namespace {

// The frame seen 3.35 and 5 times farther (the bottle 40 and 27 px wide, 1.5 and 2.2 m): the whole frame alone
// loses it at 40 px; tiles find it at 27, and so does the zoom on the track held from the views before. No mode
// plans on anything but the bottle.
TEST(Range, TilesAndTheZoomFindTheFarBottleTheWholeFrameMisses) {
  SWOOP_SKIP_WITHOUT_DATA();
  const std::string model = yolox_model_path({});
  if (!std::filesystem::exists(model)) GTEST_SKIP() << "YOLOX model not found at " << model;
  const auto frames = real_masked_frames(test::data_dir());
  const auto files = std::find_if(frames.begin(), frames.end(), [](const auto& f) { return f.name == "mustard"; });
  ASSERT_NE(files, frames.end());
  const RealFrame f = load_real_frame(*files);
  const auto config = [](bool tiles, bool zoom) {
    PerceptionConfig c;
    c.segmenter.kind = SegmenterKind::yolox;
    c.segmenter.masks = InstanceMasks::depth;
    c.segmenter.yolox.passes.tiles = tiles;
    c.segmenter.yolox.passes.zoom = zoom;
    c.target.class_name = "bottle";
    return c;
  };
  const auto planned_on_bottle = [&](Perception& p, double factor) {
    const FartherView v = seen_farther(f.color_bgr, f.depth, f.mask, files->intrinsics, factor);
    const FramePerception r = p.run(v.color_bgr, v.depth, files->intrinsics, DronePose{});
    if (r.target_instance()) {
      EXPECT_GE(mask_iou(r.target_instance()->mask, v.mask), 0.3) << "a plan on another object at " << factor;
    }
    return r.usable() && mask_iou(r.target_instance()->mask, v.mask) >= 0.5;
  };
  Perception whole(config(false, false)), tiles(config(true, false)), zoom(config(false, true));
  EXPECT_TRUE(planned_on_bottle(whole, 2.5));
  EXPECT_FALSE(planned_on_bottle(whole, 3.35));
  EXPECT_TRUE(planned_on_bottle(tiles, 5.0));
  EXPECT_TRUE(planned_on_bottle(zoom, 2.5));  // the track, then farther
  EXPECT_TRUE(planned_on_bottle(zoom, 3.35));
  EXPECT_TRUE(planned_on_bottle(zoom, 4.1));
  EXPECT_TRUE(planned_on_bottle(zoom, 5.0));
  Perception fresh(config(false, true));
  EXPECT_FALSE(planned_on_bottle(fresh, 5.0));  // no track yet: the whole frame alone
}

}  // namespace
}  // namespace swoop
