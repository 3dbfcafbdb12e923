#include <gtest/gtest.h>

#include <algorithm>
#include <fstream>

#include "eval/localization_experiment.h"
#include "eval/localization_report.h"
#include "support/test_data.h"
#include "support/tiny_mask_rcnn.h"

namespace swoop {
namespace {

// Two distances, three lateral offsets, three measurements each.
LocalizationConfig reduced(ObjectKind object, MaskSource masks) {
  LocalizationConfig c;
  c.object = object;
  c.masks = masks;
  c.grid.distances_m = {0.8, 1.5};
  c.grid.laterals_m = {-1.0, 0.0, 1.0};
  c.grid.measurements_per_position = 3;
  return c;
}

LocalizationConfig noiseless(ObjectKind object) {
  LocalizationConfig c = reduced(object, MaskSource::ideal);
  c.sensor.noise_scale = 0.0;
  c.hover_jitter_m = c.hover_jitter_rad = c.mocap_noise_m = c.mocap_noise_rad = 0.0;
  return c;
}

TEST(Localization, IdealMasksAndNoNoiseGiveNearZeroErrorForTheBottle) {
  const LocalizationRun run = run_localization(noiseless(ObjectKind::bottle));
  ASSERT_EQ(run.measurements.size(), 18u);
  const LocalizationReport r = summarise(run);
  EXPECT_EQ(r.localized, 18u);
  EXPECT_LT(r.ours.along_view.rmse_m, 0.004);
  EXPECT_LT(r.ours.across_view.rmse_m, 0.002);
  // The paper's estimate keeps its bias towards the camera, about pi/4 of the 3.5 cm radius.
  EXPECT_NEAR(r.paper.along_view.bias_m, -0.035 * M_PI / 4, 0.008);
  EXPECT_GT(r.ours.grasp_success, 0.9);
}

TEST(Localization, ErrorRisesWithTheNoise) {
  double previous = -1.0;
  for (double scale : {0.0, 2.0, 5.0}) {
    LocalizationConfig c = reduced(ObjectKind::bottle, MaskSource::ideal);
    c.sensor.noise_scale = scale;
    c.mocap_noise_m = 0.004 * scale;
    const double rmse = summarise(run_localization(c)).ours.rmse_3d_m;
    EXPECT_GT(rmse, previous) << "noise scale " << scale;
    previous = rmse;
  }
}

TEST(Localization, SameSeedSameResultsOtherSeedOthers) {
  const LocalizationConfig c = reduced(ObjectKind::teddy, MaskSource::degraded);
  const auto a = run_localization(c), b = run_localization(c);
  for (std::size_t i = 0; i < a.measurements.size(); ++i) {
    EXPECT_EQ(a.measurements[i].visible_centroid_m, b.measurements[i].visible_centroid_m);
  }
  LocalizationConfig other = c;
  other.seed = 2;
  EXPECT_NE(run_localization(other).measurements[0].visible_centroid_m, a.measurements[0].visible_centroid_m);
}

TEST(Localization, RoundSectionBeatsTheVisibleCentroidAlongTheViewWithDegradedMasks) {
  for (ObjectKind object : {ObjectKind::bottle, ObjectKind::teddy}) {
    const LocalizationReport r = summarise(run_localization(reduced(object, MaskSource::degraded)));
    EXPECT_LT(r.ours.along_view.rmse_m, 0.02) << kObjectNames.name(object);
    EXPECT_LT(r.ours.along_view.rmse_m, r.paper.along_view.rmse_m) << kObjectNames.name(object);
    for (int axis = 0; axis < 3; ++axis) {
      EXPECT_LE(r.ours.world[axis].rmse_m, r.paper.world[axis].rmse_m + 0.002) << kObjectNames.name(object) << axis;
    }
  }
}

TEST(Localization, GeometricSegmenterFindsTheBottleOnTheFloor) {
  const LocalizationReport r = summarise(run_localization(reduced(ObjectKind::bottle, MaskSource::geometric)));
  EXPECT_GE(r.localized, 15u);
  EXPECT_GT(r.mean_mask_iou, 0.7);
}

TEST(Localization, GeometricSegmenterFindsTheBottleOnAStandFromEveryAngle) {
  LocalizationConfig c = reduced(ObjectKind::bottle, MaskSource::geometric);
  c.stand_height_m = 0.4;
  const LocalizationReport r = summarise(run_localization(c));
  EXPECT_EQ(r.localized, 18u);
  EXPECT_GT(r.mean_mask_iou, 0.75);
}

// Every distractor rests on something: the floor, or with a stand, the table it becomes.
TEST(Localization, DistractorsStandOnTheFloorOrTheTable) {
  for (double stand_m : {0.0, 0.4}) {
    LocalizationConfig c;
    c.distractors = true;
    c.stand_height_m = stand_m;
    const Scene scene = localization_scene(c);
    ASSERT_EQ(scene.objects.size(), stand_m > 0 ? 4u : 3u);
    for (std::size_t i = 1; i < scene.objects.size(); ++i) {
      const SceneObject& o = scene.objects[i];
      const Eigen::Vector3d below_centre(o.bounds.center().x(), o.bounds.center().y(), o.bounds.min().z() - 0.005);
      const bool on_floor = o.bounds.min().z() < 1e-6;
      const bool on_something = std::any_of(scene.objects.begin(), scene.objects.end(),
                                            [&](const SceneObject& other) { return other.contains(below_centre); });
      EXPECT_TRUE(on_floor || on_something) << o.class_name << " floats at " << o.bounds.min().z() << " m";
    }
  }
}

TEST(Localization, CsvFiguresAndReportAreWritten) {
  const LocalizationRun run = run_localization(reduced(ObjectKind::cup, MaskSource::degraded));
  const auto dir = test::temp_dir("localization");
  write_localization_csv(run, (dir / "l.csv").string());
  draw_localization_figures(run, dir.string());
  EXPECT_TRUE(std::filesystem::exists(dir / "error_distribution.png"));
  EXPECT_TRUE(std::filesystem::exists(dir / "error_grid.png"));
  EXPECT_GT(std::filesystem::file_size(dir / "l.csv"), 18u * 100u);
  const std::string text = report_text(run, summarise(run));
  EXPECT_NE(text.find("round section (ours)"), std::string::npos);
  EXPECT_EQ(text.find("the paper (real flights)"), std::string::npos);  // no paper numbers for a cup
}

TEST(Localization, MaskRcnnBackendRunsOnTheRenderedColour) {
  LocalizationConfig c = reduced(ObjectKind::bottle, MaskSource::maskrcnn);
  c.grid.distances_m = {1.0};
  c.grid.laterals_m = {0.0};
  c.grid.measurements_per_position = 2;
  c.segmenter.maskrcnn.graph_path = (test::temp_dir("eval_maskrcnn") / "tiny.pbtxt").string();
  std::ofstream(c.segmenter.maskrcnn.graph_path) << test::tiny_mask_rcnn_graph();
  const LocalizationRun run = run_localization(c);
  ASSERT_EQ(run.measurements.size(), 2u);
  for (const LocalizationMeasurement& m : run.measurements) {
    // Whatever the tiny model (it "detects" red) finds is recorded: a mask that was planned on, or none.
    EXPECT_TRUE(m.status == "no_mask" || m.localized) << m.status << ": " << m.reason;
  }
  c.segmenter.maskrcnn.graph_path.clear();
  EXPECT_EQ(test::error_code_of([&] { run_localization(c); }), ErrorCode::invalid_argument);
}

// A detector's box (the object's, off by 8 % of its side per edge) masked from depth, out to 3 m ahead, where the
// D455's noise grows with the square of the range and the depth range ends: each measurement is a plan on the
// bottle (within its half width horizontally) or a named refusal, never a plan elsewhere.
TEST(Localization, DetectorBoxesAtRangeGiveAPlanOnTheObjectOrANamedRefusal) {
  LocalizationConfig c = reduced(ObjectKind::bottle, MaskSource::box);
  c.grid.distances_m = {1.8, 3.0};
  c.grid.laterals_m = {-1.5, 0.0, 1.5};
  const LocalizationRun run = run_localization(c);
  int planned_far = 0, refused_far = 0;
  for (const LocalizationMeasurement& m : run.measurements) {
    if (m.planned) {
      EXPECT_LT((m.ours_m - m.truth_m).head<2>().norm(), 0.035) << m.distance_m << " " << m.lateral_m;
    } else {
      EXPECT_FALSE(m.reason.empty()) << m.status;
      EXPECT_NE(m.status, "ok");
    }
    if (m.distance_m == 1.8) {
      EXPECT_TRUE(m.planned) << m.lateral_m << ": " << m.reason;
    } else {
      ++(m.planned ? planned_far : refused_far);
    }
  }
  EXPECT_GT(planned_far, 0);
  std::printf("  3 m ahead: %d planned, %d refused\n", planned_far, refused_far);
  EXPECT_NE(report_text(run, summarise(run)).find("by distance ahead"), std::string::npos);
}

TEST(Localization, UnreadableMeshIsANamedError) {
  LocalizationConfig c = reduced(ObjectKind::mesh, MaskSource::ideal);
  c.mesh_path = "/nonexistent.ply";
  EXPECT_EQ(test::error_code_of([&] { run_localization(c); }), ErrorCode::file_not_found);
}

}  // namespace
}  // namespace swoop
