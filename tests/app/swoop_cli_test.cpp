// End-to-end: the real `swoop` binary on real files, good and bad.

#include <gtest/gtest.h>
#include <sys/wait.h>

#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>

#include "inference/network.h"
#include "io/cloud_io.h"
#include "io/image_io.h"
#include "io/json_config.h"
#include "segmentation/instance.h"
#include "sim/synthetic_scene.h"
#include "support/test_data.h"
#include "support/tiny_mask_rcnn.h"

namespace swoop {
namespace {

namespace fs = std::filesystem;

struct CliRun {
  int exit_code = -1;
  std::string out, err;
};

std::string slurp(const fs::path& path) {
  std::ifstream in(path);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

CliRun run_exe(const std::string& exe, const std::string& args) {
  static int counter = 0;
  const fs::path dir = test::temp_dir("cli_run" + std::to_string(counter++));
  const std::string command =
      exe + " " + args + " > " + (dir / "out").string() + " 2> " + (dir / "err").string() + " < /dev/null";
  const int status = std::system(command.c_str());
  return {WIFEXITED(status) ? WEXITSTATUS(status) : -1, slurp(dir / "out"), slurp(dir / "err")};
}

CliRun swoop(const std::string& args) { return run_exe(SWOOP_EXE, args); }

std::size_t lines(const std::string& text) {
  return static_cast<std::size_t>(std::count(text.begin(), text.end(), '\n'));
}

// The synthetic bottle frame written as the files a user would pass.
struct FrameFiles {
  fs::path dir;
  std::string color, depth, mask, intrinsics;
  std::string args() const { return args_without_mask() + " --mask " + mask; }
  std::string args_without_mask() const {
    return "--color " + color + " --depth " + depth + " --intrinsics " + intrinsics;
  }
};

FrameFiles write_synthetic_frame(const std::string& name) {
  const SyntheticFrame f = render_bottle_scene();
  FrameFiles files;
  files.dir = test::temp_dir(name);
  files.color = (files.dir / "color.png").string();
  files.depth = (files.dir / "depth.png").string();
  files.mask = (files.dir / "mask.png").string();
  files.intrinsics = (files.dir / "intrinsics.json").string();
  write_image(files.color, f.color_bgr);
  write_image(files.depth, f.depth);
  write_image(files.mask, f.mask);
  std::ofstream(files.intrinsics) << to_json(f.intrinsics).dump();
  return files;
}

void expect_one_line_error(const CliRun& run, const std::string& must_mention) {
  EXPECT_EQ(run.exit_code, 2) << run.err;
  EXPECT_TRUE(run.out.empty()) << run.out;
  EXPECT_EQ(lines(run.err), 1u) << run.err;
  EXPECT_NE(run.err.find(must_mention), std::string::npos) << run.err;
}

TEST(SwoopPlan, SyntheticFramePlansAndWritesCloudAndOverlay) {
  const FrameFiles files = write_synthetic_frame("cli_plan");
  const std::string cloud = (files.dir / "plan.ply").string(), overlay = (files.dir / "plan.png").string();
  const CliRun run = swoop("plan " + files.args() + " --pose-values 0 0 0.85 0 0 0 --save-cloud " + cloud +
                           " --save-overlay " + overlay);
  ASSERT_EQ(run.exit_code, 0) << run.err;
  const auto plan = nlohmann::json::parse(run.out);
  EXPECT_EQ(plan["status"], "ok");
  EXPECT_NEAR(plan["grasp_width_m"].get<double>(), 0.07, 0.006);
  EXPECT_NEAR(plan["target"]["world_m"][2].get<double>(), 0.11, 0.03);
  EXPECT_GT(read_point_cloud(cloud).size(), 100u);
  EXPECT_EQ(read_color_image(overlay).cols, 640);
}

TEST(SwoopPlan, OutputFileAndConfigAreHonoured) {
  const FrameFiles files = write_synthetic_frame("cli_config");
  const std::string config = (files.dir / "config.json").string(), out = (files.dir / "plan.json").string();
  std::ofstream(config) << R"({"grasp": {"gripper_max_opening_m": 0.03}})";
  const CliRun run = swoop("plan " + files.args() + " --config " + config + " -o " + out);
  ASSERT_EQ(run.exit_code, 0) << run.err;
  EXPECT_TRUE(run.out.empty());
  const auto plan = nlohmann::json::parse(slurp(out));
  EXPECT_EQ(plan["status"], "too_wide");
  EXPECT_NE(plan["reason"].get<std::string>().find("gripper opening"), std::string::npos);
}

TEST(SwoopPlan, RealGraspNetFrame) {
  SWOOP_SKIP_WITHOUT_DATA();
  const std::string d = test::data_dir() + "/rgbd_6dof_graspnet/";
  const CliRun run = swoop("plan --color " + d + "mustard_color.png --depth " + d + "mustard_depth_mm.png --mask " + d +
                           "mustard_object_mask.png --intrinsics " + d + "intrinsics.json");
  ASSERT_EQ(run.exit_code, 0) << run.err;
  EXPECT_EQ(nlohmann::json::parse(run.out)["status"], "ok");
}

TEST(SwoopPlan, OriginalCloudFileWithFlippedAxes) {
  SWOOP_SKIP_WITHOUT_DATA();
  const CliRun run = swoop("plan --cloud " + test::data_dir() +
                           "/d455_detectron_realsense/clouds/233_teddy_bear_masked_1.pcd --flipped");
  ASSERT_EQ(run.exit_code, 0) << run.err;
  const auto plan = nlohmann::json::parse(run.out);
  EXPECT_EQ(plan["status"], "ok");
  EXPECT_GT(plan["target"]["camera_m"][2].get<double>(), 0.3);
}

TEST(SwoopPlan, GeometricSegmenterFindsTheObjectWithoutAMask) {
  const FrameFiles files = write_synthetic_frame("cli_segment");
  const std::string overlay = (files.dir / "segmented.png").string();
  const CliRun run = swoop("plan --color " + files.color + " --depth " + files.depth + " --intrinsics " +
                           files.intrinsics + " --segment geometric --target-policy nearest --save-overlay " + overlay);
  ASSERT_EQ(run.exit_code, 0) << run.err;
  const auto plan = nlohmann::json::parse(run.out);
  EXPECT_EQ(plan["status"], "ok");
  EXPECT_EQ(plan["segmentation"]["instances"].size(), 1u);
  EXPECT_NEAR(plan["grasp_width_m"].get<double>(), 0.07, 0.006);
  EXPECT_TRUE(fs::exists(overlay));
}

TEST(SwoopPlan, MaskRcnnBackendWithTheTinyModel) {
  const FrameFiles files = write_synthetic_frame("cli_maskrcnn");
  // Paint the bottle red, the colour the tiny model "detects", with a prior box around the image centre.
  const SyntheticFrame f = render_bottle_scene();
  cv::Mat color = f.color_bgr.clone();
  color.setTo(cv::Scalar(0, 0, 255), f.mask);
  write_image(files.color, color);
  const std::string graph = (files.dir / "tiny.pbtxt").string();
  std::ofstream(graph) << test::tiny_mask_rcnn_graph(90, 43, 120, 120.0);
  // The tiny model's one box is a 120 px square around a bottle 20 px wide: the mask spans a few percent of it,
  // which the target rules refuse, naming why; allowed here, the plan is the bottle's.
  const std::string maskrcnn = " --segment maskrcnn --target-class bottle --maskrcnn-graph " + graph;
  expect_one_line_error(swoop("plan " + files.args_without_mask() + maskrcnn),
                        "bottle 0: its mask spans 7 % of its detection box (at least 50 %)");
  const CliRun run =
      swoop("plan " + files.args_without_mask() + maskrcnn + " --set vision.target_rules.min_box_cover=0.05");
  ASSERT_EQ(run.exit_code, 0) << run.err;
  const auto plan = nlohmann::json::parse(run.out);
  EXPECT_EQ(plan["segmentation"]["backend"], "maskrcnn");
  EXPECT_EQ(plan["segmentation"]["instances"][0]["class_name"], "bottle");
  EXPECT_EQ(plan["status"], "ok") << plan["reason"];
  // A 15x15 mask blown up to the box loses the bottle's edges: the width comes out a little short.
  EXPECT_NEAR(plan["grasp_width_m"].get<double>(), 0.065, 0.015);
  expect_one_line_error(swoop("plan " + files.args_without_mask() +
                              " --segment maskrcnn --target-class teddy\\ bear --maskrcnn-graph " + graph),
                        "found no teddy bear");
}

// The real YOLOX-Nano on the GraspNet mustard frame, as a user runs it: the bottle by name, every instance in the
// JSON with its mask file, the far detections out of depth range listed as not plannable.
TEST(SwoopPlan, YoloxFindsTheMustardBottleByNameAndSavesEveryMask) {
  SWOOP_SKIP_WITHOUT_DATA();
  const std::string model = std::string(SWOOP_SOURCE_DIR) + "/../shared/models/yolox_nano/yolox_nano.onnx";
  if (!fs::exists(model)) GTEST_SKIP() << "YOLOX model not found at " << model;
  const std::string d = test::data_dir() + "/rgbd_6dof_graspnet/";
  const fs::path masks = test::temp_dir("cli_yolox") / "masks";
  const CliRun run = swoop("plan --color " + d + "mustard_color.png --depth " + d +
                           "mustard_depth_mm.png --intrinsics " + d + "intrinsics.json --segment yolox --yolox-model " +
                           model + " --target-class bottle --save-masks " + masks.string());
  ASSERT_EQ(run.exit_code, 0) << run.err;
  const auto plan = nlohmann::json::parse(run.out);
  EXPECT_EQ(plan["status"], "ok") << plan["reason"];
  const auto& seg = plan["segmentation"];
  EXPECT_EQ(seg["backend"], "yolox");
  const auto& target = seg["instances"][seg["target_index"].get<std::size_t>()];
  EXPECT_EQ(target["class_name"], "bottle");
  EXPECT_GT(target["score"].get<double>(), 0.8);
  const cv::Mat saved = read_mask_image(target["mask_file"]);
  EXPECT_GT(mask_iou(saved, read_mask_image(d + "mustard_object_mask.png")), 0.9);
  for (const auto& instance : seg["instances"]) {
    EXPECT_TRUE(fs::exists(instance["mask_file"].get<std::string>()));
    if (!instance["plannable"].get<bool>()) {
      EXPECT_FALSE(instance["mask_problem"].get<std::string>().empty());
    }
  }
  // The bottle is about 8 cm wide and 0.45 m from the camera.
  EXPECT_NEAR(plan["grasp_width_m"].get<double>(), 0.08, 0.015);
  EXPECT_NEAR(plan["target"]["camera_m"][2].get<double>(), 0.47, 0.04);
}

TEST(SwoopPlanErrors, YoloxWithoutItsModelOrWithABadSetting) {
  const FrameFiles files = write_synthetic_frame("cli_yolox_errors");
  expect_one_line_error(swoop("plan " + files.args_without_mask() + " --segment yolox --yolox-model /no/model.onnx"),
                        "/no/model.onnx: no such file");
  const std::string config = (files.dir / "bad_yolox.json").string();
  std::ofstream(config) << R"({"segmentation": {"yolox": {"input_size_px": 400}}})";
  expect_one_line_error(swoop("plan " + files.args_without_mask() + " --segment yolox --config " + config),
                        "multiple of 32");
}

TEST(SwoopPlanErrors, SegmenterThatFindsNothing) {
  const FrameFiles files = write_synthetic_frame("cli_segment_none");
  write_image(files.depth, cv::Mat::zeros(480, 640, CV_16UC1));
  expect_one_line_error(
      swoop("plan --depth " + files.depth + " --intrinsics " + files.intrinsics + " --segment geometric"),
      "found no object");
  expect_one_line_error(
      swoop("plan --depth " + files.depth + " --intrinsics " + files.intrinsics + " --segment maskrcnn"),
      "needs --color");
  expect_one_line_error(swoop("plan --depth " + files.depth + " --intrinsics " + files.intrinsics + " --segment magic"),
                        "unknown segmenter");
  expect_one_line_error(swoop("plan --depth " + files.depth + " --intrinsics " + files.intrinsics + " --mask " +
                              files.mask + " --segment geometric"),
                        "one of --mask or --segment");
}

// A key pair a peer can be given half of; an existing pair is not replaced by accident.
TEST(SwoopKeys, WritesAPairAndKeepsAnExistingOne) {
  const fs::path dir = test::temp_dir("cli_keys");
  const CliRun made = swoop("keys vision --dir " + dir.string());
  ASSERT_EQ(made.exit_code, 0) << made.err;
  const std::string first = slurp(dir / "vision.key_secret");
  EXPECT_NE(first.find("secret-key = \""), std::string::npos) << first;
  EXPECT_NE(made.out.find(slurp(dir / "vision.key").substr(slurp(dir / "vision.key").find("public-key = \"") + 14, 40)),
            std::string::npos)
      << made.out;
  expect_one_line_error(swoop("keys vision --dir " + dir.string()), "--force");
  EXPECT_EQ(slurp(dir / "vision.key_secret"), first);
  EXPECT_EQ(swoop("keys vision --force --dir " + dir.string()).exit_code, 0);
  EXPECT_NE(slurp(dir / "vision.key_secret"), first);
}

// The vision server's CURVE key and its clients' folder may come one from the file, one from the command line;
// one of the two alone is a one-line error naming both.
TEST(SwoopVision, CurveKeyFromTheFileAndClientsFromTheCommandLine) {
  const fs::path dir = test::temp_dir("cli_vision_keys");
  ASSERT_EQ(swoop("keys vision --dir " + dir.string()).exit_code, 0);
  ASSERT_EQ(swoop("keys camera --dir " + (dir / "clients").string()).exit_code, 0);
  const std::string config = (dir / "vision.json").string();
  std::ofstream(config) << R"({"vision": {"security": {"curve_key": ")" << (dir / "vision.key_secret").string()
                        << R"("}}})";
  const std::string vision =
      "vision --endpoint tcp://127.0.0.1:* --bridge tcp://127.0.0.1:1 --duration 0.2 --config " + config;
  expect_one_line_error(swoop(vision), "--curve-clients");
  const CliRun run = swoop(vision + " --curve-clients " + (dir / "clients").string());
  EXPECT_EQ(run.exit_code, 0) << run.err;
  EXPECT_NE(run.out.find("(CURVE server (1 allowed clients)), bridge"), std::string::npos) << run.out;
}

TEST(SwoopPlanErrors, MissingFile) {
  const FrameFiles files = write_synthetic_frame("cli_missing");
  expect_one_line_error(
      swoop("plan --depth /nonexistent/depth.png --mask " + files.mask + " --intrinsics " + files.intrinsics),
      "/nonexistent/depth.png");
}

TEST(SwoopPlanErrors, CorruptImage) {
  const FrameFiles files = write_synthetic_frame("cli_corrupt");
  std::ofstream(files.depth, std::ios::trunc) << "\x89PNG garbage";
  expect_one_line_error(swoop("plan " + files.args()), "depth.png");
}

TEST(SwoopPlanErrors, SizeMismatch) {
  const FrameFiles files = write_synthetic_frame("cli_size");
  write_image(files.mask, cv::Mat(240, 320, CV_8UC1, cv::Scalar(255)));
  expect_one_line_error(swoop("plan " + files.args()), "mask is 320x240");
}

TEST(SwoopPlanErrors, EmptyMask) {
  const FrameFiles files = write_synthetic_frame("cli_empty");
  write_image(files.mask, cv::Mat::zeros(480, 640, CV_8UC1));
  expect_one_line_error(swoop("plan " + files.args()), "empty_mask");
}

TEST(SwoopPlanErrors, NoValidDepthInMask) {
  const FrameFiles files = write_synthetic_frame("cli_nodepth");
  write_image(files.depth, cv::Mat::zeros(480, 640, CV_16UC1));
  expect_one_line_error(swoop("plan " + files.args()), "no_valid_depth");
}

TEST(SwoopPlanErrors, MalformedJson) {
  const FrameFiles files = write_synthetic_frame("cli_json");
  std::ofstream(files.intrinsics, std::ios::trunc) << "{\"width\": 640,";
  expect_one_line_error(swoop("plan " + files.args()), "intrinsics.json");
  const std::string config = (files.dir / "config.json").string();
  std::ofstream(config) << R"({"cloud": {"voxel": 1}})";
  const FrameFiles good = write_synthetic_frame("cli_json_good");
  expect_one_line_error(swoop("plan " + good.args() + " --config " + config), "unknown key 'voxel'");
}

TEST(SwoopPlanErrors, IncompleteInputsAreExplained) { expect_one_line_error(swoop("plan --depth x.png"), "--cloud"); }

TEST(SwoopDemo, RunsTheBuiltInSceneAndWritesItsFiles) {
  const fs::path dir = test::temp_dir("cli_demo");
  const CliRun run = swoop("demo --no-json --out-dir " + dir.string());
  ASSERT_EQ(run.exit_code, 0) << run.err;
  EXPECT_NE(run.out.find("status                    ok"), std::string::npos) << run.out;
  for (const char* name : {"demo_overlay.png", "demo_cloud.ply", "demo_plan.json", "demo_depth.png"}) {
    EXPECT_TRUE(fs::exists(dir / name)) << name;
  }
  EXPECT_EQ(nlohmann::json::parse(slurp(dir / "demo_plan.json"))["status"], "ok");
}

TEST(SwoopEval, LocalizationOnAReducedGridWritesItsReport) {
  const fs::path dir = test::temp_dir("cli_eval");
  const CliRun run = swoop(
      "eval localization --object teddy --per-position 2 --distances 1.0 --laterals -0.5 0.5 "
      "--out-dir " +
      dir.string() + " --json " + (dir / "report.json").string());
  ASSERT_EQ(run.exit_code, 0) << run.err;
  EXPECT_NE(run.out.find("the paper (real flights)"), std::string::npos) << run.out;
  EXPECT_NE(run.out.find("4 measurements at 2 positions"), std::string::npos) << run.out;
  EXPECT_NE(run.err.find("4/4"), std::string::npos) << run.err;  // progress
  for (const char* name : {"localization.csv", "error_distribution.png", "error_grid.png"}) {
    EXPECT_TRUE(fs::exists(dir / name)) << name;
  }
  const auto report = nlohmann::json::parse(slurp(dir / "report.json"));
  EXPECT_EQ(report["measurements"], 4);
  EXPECT_GT(report["round_section"]["along_view"]["rmse_m"].get<double>(), 0.0);
  EXPECT_DOUBLE_EQ(report["paper"]["error_m"][0].get<double>(), 0.062);
  expect_one_line_error(swoop("eval localization --object unicorn"), "unknown object");
  expect_one_line_error(swoop("eval localization --object mesh"), "--mesh");
  expect_one_line_error(swoop("eval localization --bottle 0.03 0.15 0.04 0.05 0.03"), "neck");
  expect_one_line_error(swoop("eval localization --masks yolox --yolox-model /no/yolox.onnx"),
                        "/no/yolox.onnx: no such file");
}

TEST(SwoopEval, SeveralSeedsEndWithATableOfTheWorstErrors) {
  const fs::path dir = test::temp_dir("cli_eval_seeds");
  const CliRun run = swoop(
      "eval localization --object teddy --per-position 2 --distances 1.0 --laterals 0.5 "
      "--quiet --seeds 3 4 --out-dir " +
      dir.string() + " --json " + (dir / "seeds.json").string());
  ASSERT_EQ(run.exit_code, 0) << run.err;
  EXPECT_NE(run.out.find("horizontal error: median"), std::string::npos) << run.out;
  EXPECT_NE(run.out.find("seed 4   round section (ours)"), std::string::npos) << run.out;
  const auto runs = nlohmann::json::parse(slurp(dir / "seeds.json"));
  ASSERT_EQ(runs.size(), 2u);
  EXPECT_EQ(runs[1]["seed"], 4);
  for (const auto& r : runs) {
    const auto& ours = r["round_section"];
    EXPECT_LE(ours["horizontal_median_m"].get<double>(), ours["horizontal_max_m"].get<double>());
  }
  EXPECT_TRUE(fs::exists(dir / "seed_3" / "localization.csv"));
  const CliRun both = swoop("eval localization --seed 1 --seeds 2 3");
  EXPECT_NE(both.exit_code, 0);
  EXPECT_NE(both.err.find("--seed excludes --seeds"), std::string::npos) << both.err;
}

// The shared libraries each executable loads: Open3D and OpenCV's imgcodecs (the benchmarks' yardsticks, GDAL
// with it) only in swoop-bench, no DNN runtime in the drone's swoop-camera, Fast DDS only in swoop-vision.
TEST(SwoopExecutables, LoadOnlyWhatTheirCommandsUse) {
  const auto libraries = [](const std::string& exe) { return run_exe("ldd", exe).out; };
  const std::string front_libs = libraries(SWOOP_EXE);
  const std::string swoop_libs = libraries((fs::path(SWOOP_EXE).parent_path() / "swoop-full").string());
  const std::string camera_libs = libraries(SWOOP_CAMERA_EXE), bench_libs = libraries(SWOOP_BENCH_EXE);
  for (const char* heavy : {"libopencv", "libzmq", "libprotobuf"}) EXPECT_EQ(front_libs.find(heavy), std::string::npos);
  EXPECT_NE(swoop_libs.find("libopencv_core"), std::string::npos) << swoop_libs;
  EXPECT_NE(bench_libs.find("libOpen3D"), std::string::npos) << bench_libs;
  for (const std::string* libs : {&swoop_libs, &camera_libs}) {
    EXPECT_EQ(libs->find("libopencv_imgcodecs"), std::string::npos) << *libs;
    EXPECT_EQ(libs->find("libgdal"), std::string::npos) << *libs;
  }
  EXPECT_EQ(swoop_libs.find("libOpen3D"), std::string::npos) << swoop_libs;
  EXPECT_EQ(camera_libs.find("libOpen3D"), std::string::npos) << camera_libs;
  EXPECT_EQ(camera_libs.find("libopencv_dnn"), std::string::npos) << camera_libs;
  const std::string vision_libs = libraries((fs::path(SWOOP_EXE).parent_path() / "swoop-vision").string());
  EXPECT_NE(vision_libs.find("libfastrtps"), std::string::npos) << vision_libs;
  for (const std::string* libs : {&swoop_libs, &camera_libs, &front_libs}) {
    EXPECT_EQ(libs->find("libfastrtps"), std::string::npos) << *libs;
    EXPECT_EQ(libs->find("libssl"), std::string::npos) << *libs;
  }
  const CliRun camera = run_exe(SWOOP_CAMERA_EXE, "--help");
  EXPECT_EQ(camera.exit_code, 0) << camera.err;
  EXPECT_NE(camera.out.find("--curve-server"), std::string::npos) << camera.out;
  const CliRun bench = swoop("bench --help");  // swoop-bench's own help, through swoop
  EXPECT_EQ(bench.exit_code, 0) << bench.err;
  EXPECT_NE(bench.out.find("--segmenters"), std::string::npos) << bench.out;
}

// `swoop` lists its commands and runs each in its executable, in the same process (a signal to it reaches the
// command); a name that is no command is a one-line error.
TEST(SwoopExecutables, TheFrontListsEveryCommandAndRunsIt) {
  const CliRun help = swoop("--help");
  EXPECT_EQ(help.exit_code, 0);
  for (const char* command :
       {"plan", "demo", "camera", "vision", "bridge", "record", "eval", "keys", "config", "bench"}) {
    EXPECT_NE(help.out.find("\n  " + std::string(command) + " "), std::string::npos) << command << help.out;
  }
  const CliRun plan_help = swoop("plan --help");
  EXPECT_EQ(plan_help.exit_code, 0);
  EXPECT_NE(plan_help.out.find("--save-overlay"), std::string::npos) << plan_help.out;
  expect_one_line_error(swoop("frobnicate --now"), "no command 'frobnicate'");
  EXPECT_EQ(swoop("").exit_code, 2);
}

TEST(SwoopBench, PrintsRatiosAndWritesJson) {
  SWOOP_SKIP_WITHOUT_DATA();
  const fs::path dir = test::temp_dir("cli_bench");
  const CliRun run = swoop("bench --repeat 1 --json " + (dir / "bench.json").string());
  ASSERT_EQ(run.exit_code, 0) << run.err;
  const auto bench = nlohmann::json::parse(slurp(dir / "bench.json"));
  ASSERT_EQ(bench["stages"].size(), 6u);
  for (const auto& stage : bench["stages"]) {
    EXPECT_GT(stage["ours_median_ms"].get<double>(), 0.0) << stage["stage"];
    EXPECT_GT(stage["ratio"].get<double>(), 0.0) << stage["stage"];
  }
  EXPECT_EQ(bench["per_frame"].size(), 5u);
  EXPECT_EQ(bench["contacts_per_cloud"].size(), 7u);
}

TEST(SwoopBench, SegmentersSideBySideOnTheRealFrames) {
  SWOOP_SKIP_WITHOUT_DATA();
  const fs::path dir = test::temp_dir("cli_bench_segmenters");
  const CliRun run = swoop("bench --segmenters --repeat 1 --json " + (dir / "segmenters.json").string());
  ASSERT_EQ(run.exit_code, 0) << run.err;
  const auto backends = nlohmann::json::parse(slurp(dir / "segmenters.json"))["backends"];
  ASSERT_GE(backends.size(), 1u);
  EXPECT_EQ(backends[0]["backend"], "geometric");
  for (const auto& b : backends) {
    EXPECT_GT(b["median_ms"].get<double>(), 0.0) << b["backend"];
    EXPECT_EQ(b["best_iou_per_masked_frame"].size(), 6u) << b["backend"];  // five GraspNet frames, the milk carton
  }
  const std::string model = std::string(SWOOP_SOURCE_DIR) + "/../shared/models/yolox_nano/yolox_nano.onnx";
  if (!fs::exists(model)) return;
  const auto detector = nlohmann::json::parse(slurp(dir / "segmenters.json"))["yolox_detector"];
  std::vector<std::string> names;
  for (const auto& b : backends) names.push_back(b["backend"]);
  if (onnxruntime_availability().available) {
    EXPECT_EQ(names, (std::vector<std::string>{"geometric", "geometric, depth only", "yolox 416 onnxruntime",
                                               "yolox 320 opencv", "yolox 416 opencv"}))
        << run.out;
    ASSERT_EQ(detector.size(), 2u) << run.out;  // the detector alone on each engine, ONNX Runtime first
    EXPECT_EQ(detector[0]["engine"].get<std::string>().rfind("onnxruntime ", 0), 0u) << run.out;
    EXPECT_EQ(detector[1]["engine"].get<std::string>().rfind("opencv ", 0), 0u) << run.out;
  } else {
    EXPECT_EQ(names,
              (std::vector<std::string>{"geometric", "geometric, depth only", "yolox 320 opencv", "yolox 416 opencv"}))
        << run.out;
    EXPECT_EQ(detector.size(), 1u) << run.out;
  }
}

// `swoop bench --range`: the real mustard frame seen from farther; the whole frame alone loses the bottle at
// 40 px, tiles and the zoom see it far smaller, and no mode plans on anything else.
TEST(SwoopBench, RangeOfEachDetectionMode) {
  SWOOP_SKIP_WITHOUT_DATA();
  const std::string model = std::string(SWOOP_SOURCE_DIR) + "/../shared/models/yolox_nano/yolox_nano.onnx";
  if (!fs::exists(model)) GTEST_SKIP() << "YOLOX model not found at " << model;
  const fs::path dir = test::temp_dir("cli_bench_range");
  const CliRun run = swoop("bench --range --repeat 1 --json " + (dir / "range.json").string());
  ASSERT_EQ(run.exit_code, 0) << run.err;
  const auto modes = nlohmann::json::parse(slurp(dir / "range.json"))["modes"];
  ASSERT_EQ(modes.size(), 3u);
  EXPECT_GE(modes[0]["smallest_width_seen_px"].get<double>(), 40.0) << run.out;  // default
  EXPECT_LE(modes[1]["smallest_width_seen_px"].get<double>(), 27.0) << run.out;  // tiles
  EXPECT_LE(modes[2]["smallest_width_seen_px"].get<double>(), 15.0) << run.out;  // zoom
  for (const auto& m : modes) EXPECT_EQ(m["wrong_objects"], 0) << m["mode"];
}

// `swoop config`: the defaults are config/default.json byte for byte; a file with --set over it, read as one
// document (two settings with a rule between them may be moved together); every mistake a one-line error.
TEST(SwoopConfigCommand, DefaultsAreTheShippedFileAndSetsGoOverAFile) {
  const CliRun defaults = swoop("config --defaults");
  ASSERT_EQ(defaults.exit_code, 0) << defaults.err;
  EXPECT_EQ(defaults.out, slurp(fs::path(SWOOP_SOURCE_DIR) / "config" / "default.json"));

  const fs::path dir = test::temp_dir("cli_config");
  const std::string config = (dir / "swoop.json").string();
  std::ofstream(config) << R"({"vision": {"max_pose_gap_s": 0.05}, "segmentation": {"geometric": {"max_planes": 1}}})";
  const CliRun set = swoop("config --config " + config +
                           " --set cloud.min_depth_m=4 --set cloud.max_depth_m=5 --set vision.smoothing.mode=none"
                           " --set segmentation.geometric.expected_length_m=0.2");
  ASSERT_EQ(set.exit_code, 0) << set.err;
  const nlohmann::json read = nlohmann::json::parse(set.out, nullptr, true, /*ignore_comments=*/true);
  EXPECT_EQ(read["vision"]["max_pose_gap_s"], 0.05);
  EXPECT_EQ(read["segmentation"]["geometric"]["max_planes"], 1);
  EXPECT_EQ(read["segmentation"]["geometric"]["expected_length_m"], 0.2);
  EXPECT_EQ(read["cloud"]["min_depth_m"], 4.0);
  EXPECT_EQ(read["vision"]["smoothing"]["mode"], "none");

  expect_one_line_error(swoop("config --set vision.smoothing.mod=none"), "no setting 'vision.smoothing.mod'");
  expect_one_line_error(swoop("config --set vision.smoothing=none"), "no setting 'vision.smoothing'");
  expect_one_line_error(swoop("config --set cloud.voxel_size_m"), "expected section.key=value");
  expect_one_line_error(swoop("config --set cloud.voxel_size_m=-1"), "'voxel_size_m' must be > 0");
  expect_one_line_error(swoop("config --config " + config + " --set cloud.min_depth_m=4"),
                        "with the command line's settings: cloud: need min_depth_m < max_depth_m");
  expect_one_line_error(swoop("config --defaults --config " + config), "--defaults takes neither");
}

// A flag that stands for a setting is that setting: the server says what it runs with, and a value the setting
// refuses is refused with the setting's words.
TEST(SwoopVision, FlagsAreSettingsOverTheFile) {
  const std::string vision = "vision --endpoint tcp://127.0.0.1:* --bridge tcp://127.0.0.1:1 --duration 0.2";
  const CliRun run =
      swoop(vision + " --max-frame-age-ms 300 --smoothing none --set vision.pose_at_capture=extrapolate");
  EXPECT_EQ(run.exit_code, 0) << run.err;
  EXPECT_NE(run.out.find("smoothing none, pose at capture extrapolate, max frame age 300 ms"), std::string::npos)
      << run.out;
  expect_one_line_error(swoop(vision + " --max-frame-age-ms soon"), "'soon' is not a number of milliseconds");
  expect_one_line_error(swoop(vision + " --smoothing kalman"), "unknown smoothing mode 'kalman'");
}

}  // namespace
}  // namespace swoop
