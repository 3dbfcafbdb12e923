#include "segmentation/yolox_detector.h"

#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>

#include "io/real_data.h"
#include "segmentation/dnn_support.h"
#include "segmentation/segmenter.h"
#include "segmentation/target_rules.h"
#include "support/test_data.h"
#include "support/tiny_yolox.h"

namespace swoop {
namespace {

// Stride 16, cell (1, 1): centre ((0.5 + 1) 16, (0.25 + 1) 16) = (24, 20), size 2 x 1.5 cells = 32 x 24 input px.
// A 128 x 96 frame letterboxes into 64 px at scale 0.5 in the top-left corner, so in the frame the box is
// centred at (48, 40), 64 x 48: x 16..80, y 16..64.
const test::TinyYoloxRow kBottle{16, 1, 1, 0.5f, 0.25f, 2.0f, 1.5f, 0.9f, 39, 0.95f};
const cv::Rect kBottleInFrame(16, 16, 64, 48);

YoloxConfig tiny(const std::string& name, const std::vector<test::TinyYoloxRow>& rows) {
  YoloxConfig c;
  c.model_path = (test::temp_dir(name) / "tiny_yolox.onnx").string();
  test::write_tiny_yolox(c.model_path, 64, rows);
  c.input_size_px = 64;
  return c;
}

const cv::Mat kFrame(96, 128, CV_8UC3, cv::Scalar(40, 80, 120));

TEST(Yolox, DecodesTheGridCellThroughTheTopLeftLetterbox) {
  const auto detections = YoloxDetector(tiny("yolox_decode", {kBottle})).detect(kFrame);
  ASSERT_EQ(detections.size(), 1u);
  EXPECT_EQ(detections[0].class_name, "bottle");
  EXPECT_EQ(detections[0].class_id, 39);
  EXPECT_NEAR(detections[0].score, 0.9f * 0.95f, 1e-5);
  EXPECT_EQ(detections[0].box_px, kBottleInFrame);
}

// Stride 8, cell (3, 2): centre (28, 20), 32 x 24: IoU 0.78 with the bottle above.
TEST(Yolox, SuppressesOverlapsWithinAClassOnly) {
  test::TinyYoloxRow weaker{8, 3, 2, 0.5f, 0.5f, 4.0f, 3.0f, 0.6f, 39, 0.95f};
  test::TinyYoloxRow cup = weaker;  // the same box from the cell above: one row holds one best class
  cup.grid_y = 1;
  cup.ty = 1.5f;
  cup.class_id = 41;
  const auto detections = YoloxDetector(tiny("yolox_nms", {weaker, kBottle, cup})).detect(kFrame);
  ASSERT_EQ(detections.size(), 2u);
  EXPECT_EQ(detections[0].class_name, "bottle");
  EXPECT_EQ(detections[0].box_px, kBottleInFrame);
  EXPECT_EQ(detections[1].class_name, "cup");
  EXPECT_EQ(detections[1].box_px, cv::Rect(24, 16, 64, 48));
}

TEST(Yolox, ScoreThresholdIsObjectnessTimesClassScore) {
  test::TinyYoloxRow weak = kBottle;
  weak.objectness = 0.3f;  // 0.285 < 0.3
  EXPECT_TRUE(YoloxDetector(tiny("yolox_weak", {weak})).detect(kFrame).empty());
  YoloxConfig lower = tiny("yolox_lower", {weak});
  lower.score_threshold = 0.25f;
  EXPECT_EQ(YoloxDetector(lower).detect(kFrame).size(), 1u);
}

TEST(Yolox, TheDefaultModelIsYoloxNanoInTheModelDirectory) {
  const char* before = std::getenv("SWOOP_MODEL_DIR");
  const std::string saved = before ? before : "";
  ::setenv("SWOOP_MODEL_DIR", "/opt/models", 1);
  EXPECT_EQ(yolox_model_path({}), "/opt/models/yolox_nano/yolox_nano.onnx");
  ::unsetenv("SWOOP_MODEL_DIR");
  EXPECT_EQ(yolox_model_path({}), default_model_dir() + "/yolox_nano/yolox_nano.onnx");  // the build's folder
  EXPECT_NE(default_model_dir(), "/opt/models");
  if (before) ::setenv("SWOOP_MODEL_DIR", saved.c_str(), 1);
  YoloxConfig given;
  given.model_path = "m.onnx";
  EXPECT_EQ(yolox_model_path(given), "m.onnx");
}

TEST(Yolox, MissingCorruptMisconfiguredOrMismatchedModelsAreNamedErrors) {
  YoloxConfig missing;
  missing.model_path = "/nonexistent/yolox.onnx";
  EXPECT_EQ(test::error_code_of([&] { YoloxDetector{missing}; }), ErrorCode::file_not_found);
  YoloxConfig junk = missing;
  junk.model_path = (test::temp_dir("yolox_junk") / "junk.onnx").string();
  std::ofstream(junk.model_path) << "not a model";
  EXPECT_EQ(test::error_code_of([&] { YoloxDetector{junk}; }), ErrorCode::unsupported_format);
  for (const auto& spoil : std::vector<std::function<void(YoloxConfig&)>>{
           [](YoloxConfig& c) { c.input_size_px = 50; }, [](YoloxConfig& c) { c.score_threshold = 1.5f; },
           [](YoloxConfig& c) { c.nms_iou = -0.1f; }, [](YoloxConfig& c) { c.network.threads = -1; },
           [](YoloxConfig& c) { c.network.compute = "tpu"; }}) {
    YoloxConfig bad = tiny("yolox_bad", {kBottle});
    spoil(bad);
    EXPECT_EQ(test::error_code_of([&] { YoloxDetector{bad}; }), ErrorCode::invalid_config);
  }
  YoloxConfig other_size = tiny("yolox_size", {kBottle});
  other_size.input_size_px = 96;  // the export is static at 64: OpenCV DNN fails the pass, ONNX Runtime the setting
  other_size.network.engine = Engine::opencv;
  EXPECT_EQ(test::error_code_of([&] { YoloxDetector(other_size).detect(kFrame); }), ErrorCode::corrupt_payload);
  if (onnxruntime_availability().available) {
    other_size.network.engine = Engine::onnxruntime;
    std::string message;
    EXPECT_EQ(test::error_code_of([&] { YoloxDetector{other_size}; }, &message), ErrorCode::invalid_config);
    EXPECT_NE(message.find("takes 64 x 64"), std::string::npos) << message;
  }
  YoloxConfig fewer_labels = tiny("yolox_labels", {kBottle});
  fewer_labels.labels = {"bottle"};
  EXPECT_EQ(test::error_code_of([&] { YoloxDetector(fewer_labels).detect(kFrame); }), ErrorCode::corrupt_payload);
  const YoloxDetector good(tiny("yolox_grey", {kBottle}));
  EXPECT_EQ(test::error_code_of([&] { good.detect(cv::Mat(96, 128, CV_8UC1, cv::Scalar(0))); }),
            ErrorCode::invalid_argument);
}

TEST(Yolox, TheSegmenterNeedsColourOfTheDepthsSize) {
  SegmenterConfig c;
  c.kind = SegmenterKind::yolox;
  c.yolox = tiny("yolox_factory", {kBottle});
  const auto segmenter = make_segmenter(c);
  const CameraIntrinsics k{128, 96, 100, 100, 64, 48};
  const cv::Mat depth(96, 128, CV_16UC1, cv::Scalar(1000));
  EXPECT_EQ(test::error_code_of([&] { segmenter->segment(cv::Mat(), depth, k); }), ErrorCode::invalid_argument);
  EXPECT_EQ(test::error_code_of([&] { segmenter->segment(cv::Mat(48, 64, CV_8UC3), depth, k); }),
            ErrorCode::size_mismatch);
}

// The real YOLOX-Nano on the real frames: the object of each GraspNet frame, found by its COCO class, gets a
// mask from depth that matches the authors' exact mask.
std::string real_yolox() { return yolox_model_path({}); }

#define SWOOP_SKIP_WITHOUT_YOLOX()                                                                           \
  do {                                                                                                       \
    SWOOP_SKIP_WITHOUT_DATA();                                                                               \
    if (!std::filesystem::exists(real_yolox())) GTEST_SKIP() << "YOLOX model not found at " << real_yolox(); \
  } while (0)

struct RealCase {
  const char* frame;
  const char* class_name;
};

class RealYolox : public ::testing::TestWithParam<RealCase> {};

TEST_P(RealYolox, FindsTheObjectByClassWithAnExactMaskFromDepth) {
  SWOOP_SKIP_WITHOUT_YOLOX();
  const auto frames = real_masked_frames(test::data_dir());
  const auto files =
      std::find_if(frames.begin(), frames.end(), [](const auto& f) { return f.name == GetParam().frame; });
  ASSERT_NE(files, frames.end());
  const RealFrame frame = load_real_frame(*files);
  SegmenterConfig c;
  c.kind = SegmenterKind::yolox;
  const auto instances = make_segmenter(c)->segment(frame.color_bgr, frame.depth, files->intrinsics);
  const auto target = select_target(instances, GetParam().class_name, TargetPolicy::highest_score);
  ASSERT_TRUE(target) << "no " << GetParam().class_name;
  EXPECT_GE(mask_iou(instances[*target].mask, frame.mask), 0.9);
  for (const Instance& i : instances) {  // the detections of the table and of far objects out of depth range
    if (i.plannable()) {
      EXPECT_GT(cv::countNonZero(i.mask), 1000) << i.class_name;
    }
  }
}

// Either engine runs the same YOLOX-Nano: on every real colour frame, each detection clear of the score threshold
// (by 0.05, so that a rounding difference cannot move one across it) has its twin from the other engine, of the
// same class, within 0.01 of its score and at IoU >= 0.95.
double box_iou(const cv::Rect& a, const cv::Rect& b) {
  const double inter = (a & b).area();
  return inter / (a.area() + b.area() - inter);
}

void expect_twins(const std::vector<Detection>& from, const std::vector<Detection>& in, const std::string& frame) {
  for (const Detection& d : from) {
    if (d.score < 0.35f) continue;
    const bool twin = std::any_of(in.begin(), in.end(), [&](const Detection& e) {
      return e.class_id == d.class_id && std::abs(e.score - d.score) < 0.01f && box_iou(e.box_px, d.box_px) >= 0.95;
    });
    EXPECT_TRUE(twin) << frame << ": " << d.class_name << " " << d.score << " at " << d.box_px;
  }
}

TEST(RealYoloxEngines, OnnxRuntimeAndOpenCvFindTheSameObjectsOnEveryRealFrame) {
  SWOOP_SKIP_WITHOUT_YOLOX();
  if (!onnxruntime_availability().available) GTEST_SKIP() << onnxruntime_availability().why_not;
  YoloxConfig ort, opencv;
  ort.network.engine = Engine::onnxruntime;
  opencv.network.engine = Engine::opencv;
  const YoloxDetector a(ort), b(opencv);
  int detections = 0;
  for (const RealFrameFiles& files : real_rgbd_frames(test::data_dir())) {
    if (files.color.empty()) continue;
    const RealFrame frame = load_real_frame(files);
    const auto from_ort = a.detect(frame.color_bgr), from_opencv = b.detect(frame.color_bgr);
    expect_twins(from_ort, from_opencv, files.name);
    expect_twins(from_opencv, from_ort, files.name);
    detections += static_cast<int>(from_ort.size());
  }
  EXPECT_GE(detections, 5);  // one object at least on each GraspNet frame
}

INSTANTIATE_TEST_SUITE_P(GraspNet, RealYolox,
                         ::testing::Values(RealCase{"blue_mug", "cup"}, RealCase{"cheezit", "book"},
                                           RealCase{"cylinder", "bottle"}, RealCase{"mustard", "bottle"},
                                           RealCase{"pepper", "bottle"}),
                         [](const auto& param) { return std::string(param.param.frame); });

}  // namespace
}  // namespace swoop
