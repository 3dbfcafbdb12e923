// swoop-test-digests [DATA_DIR]: one line per result, "name digest", of what the drone side's codecs, the cloud
// stage and the vision server's perception make of fixed inputs: an integer test pattern, the synthetic scene, and
// the real masked frames of DATA_DIR when it has them. Built for x86-64 and for aarch64 (scripts/cross_build.sh),
// so that a test can compare the two builds line by line (tests/system/cross_arch_test.cpp): bit for bit, or where
// they part. Where they part by design, lines give numbers, "name = v ...", each name ending in its unit, to compare
// within a tolerance: a network's outputs (ONNX Runtime's kernels are AVX2 on one, NEON on the other), and the
// target (Eigen's NEON packets fuse multiply-adds in the camera -> body transform, where SSE2 has none: the last
// bit of a coordinate may differ).

#include <cstdint>
#include <cstdio>
#include <filesystem>
#include <optional>
#include <span>
#include <string>

#include "cloud/cloud_pipeline.h"
#include "codec/compressed_depth.h"
#include "codec/depth_codec.h"
#include "codec/jpeg_codec.h"
#include "io/real_data.h"
#include "onboard_yolox.h"
#include "segmentation/yolox_detector.h"
#include "sim/synthetic_scene.h"
#include "vision/perception.h"

namespace swoop {
namespace {

// FNV-1a, 64 bits: enough to tell two byte strings apart, and the same on every machine.
std::uint64_t digest(std::span<const std::uint8_t> bytes) {
  std::uint64_t h = 14695981039346656037ull;
  for (const std::uint8_t b : bytes) h = (h ^ b) * 1099511628211ull;
  return h;
}
template <class T>
std::uint64_t digest_of(const std::vector<T>& values) {
  return digest({reinterpret_cast<const std::uint8_t*>(values.data()), values.size() * sizeof(T)});
}
std::uint64_t digest_of(const cv::Mat& m) {
  const cv::Mat c = m.isContinuous() ? m : m.clone();
  return digest({c.data, c.total() * c.elemSize()});
}

void say(const std::string& input, const char* what, std::uint64_t value) {
  std::printf("%s/%s %016llx\n", input.c_str(), what, static_cast<unsigned long long>(value));
}

struct Input {
  std::string name;
  cv::Mat color_bgr, depth, mask;
  CameraIntrinsics intrinsics;
};

// Integers only: the same pixels whatever the machine's floating point does.
Input test_pattern() {
  Input in{"pattern", cv::Mat(480, 640, CV_8UC3), cv::Mat(480, 640, CV_16UC1), cv::Mat::zeros(480, 640, CV_8UC1),
           d455_color_640x480()};
  std::uint32_t state = 2463534242u;
  for (int v = 0; v < 480; ++v) {
    for (int u = 0; u < 640; ++u) {
      state ^= state << 13;
      state ^= state >> 17;
      state ^= state << 5;
      const auto noise = static_cast<std::uint8_t>(state & 31);
      in.color_bgr.at<cv::Vec3b>(v, u) = {static_cast<std::uint8_t>(u / 3 + noise), static_cast<std::uint8_t>(v / 2),
                                          static_cast<std::uint8_t>((u + v) / 5 + noise)};
      const bool hole = (state >> 8) % 17 == 0;
      in.depth.at<std::uint16_t>(v, u) = hole ? 0 : static_cast<std::uint16_t>(600 + (u * 3 + v) % 900 + noise);
    }
  }
  in.mask(cv::Rect(220, 140, 200, 200)).setTo(255);
  return in;
}

void digest_input(const Input& in) {
  say(in.name, "input_color", digest_of(in.color_bgr));
  say(in.name, "input_depth", digest_of(in.depth));
  const auto jpeg = encode_jpeg_bgr(in.color_bgr, 95);
  say(in.name, "jpeg_q95", digest_of(jpeg));
  say(in.name, "jpeg_q95_decoded", digest_of(decode_jpeg_bgr(jpeg)));
  for (const DepthCodec codec : {DepthCodec::rvl_zstd, DepthCodec::png}) {
    const auto encoded = encode_depth(in.depth, codec);
    const std::string name = std::string("depth_") + kDepthCodecNames.name(codec);
    say(in.name, name.c_str(), digest_of(encoded));
    say(in.name, (name + "_decoded").c_str(), digest_of(decode_depth(encoded, codec)));
  }
  say(in.name, "compressed_depth_rvl", digest_of(encode_compressed_depth(in.depth, {CompressedDepthCodec::rvl}).data));
  const CloudStageResult cloud =
      run_cloud_stage(MaskedCloudBuilder(in.intrinsics), in.depth, in.mask, in.color_bgr, CloudStageConfig{});
  say(in.name, "cloud_points", digest_of(cloud.cloud.points_m));
  say(in.name, "cloud_colors", digest_of(cloud.cloud.colors_rgb));
  say(in.name, "cloud_counts",
      digest_of(std::vector<std::size_t>{cloud.points_masked, cloud.points_after_voxel, cloud.points_after_radius}));
  const PrincipalAxes& a = cloud.axes;
  say(in.name, "cloud_axes",
      digest_of(std::vector<double>{a.centroid_m.x(), a.centroid_m.y(), a.centroid_m.z(), a.extents_m.x(),
                                    a.extents_m.y(), a.extents_m.z()}));
}

void say_values(const std::string& input, const char* what, const std::vector<double>& values) {
  std::printf("%s/%s =", input.c_str(), what);
  for (const double v : values) std::printf(" %.17g", v);
  std::printf("\n");
}

// The target in the world and the object's extents, in metres (times `scale`); none without a usable plan.
std::vector<double> target_numbers(const FramePerception& p, double scale) {
  if (!p.usable()) return {};
  const Eigen::Vector3d& t = p.plan.target_world.metres;
  const Eigen::Vector3d& e = p.plan.visible_axes.extents_m;
  std::vector<double> v{t.x(), t.y(), t.z(), e.x(), e.y(), e.z()};
  for (double& x : v) x *= scale;
  return v;
}

// The geometric segmenter and the grasp plan, as the vision server runs them on a frame: bit for bit.
void digest_geometric_perception(Perception& perception, const Input& in) {
  const FramePerception p = perception.run(in.color_bgr, in.depth, in.intrinsics, DronePose{});
  std::vector<std::uint64_t> masks;
  for (const Instance& instance : p.instances) masks.push_back(digest_of(instance.mask));
  say(in.name, "geometric_masks", digest_of(masks));
  say_values(in.name, "geometric_target_m", target_numbers(p, 1.0));
  say(in.name, "geometric_cloud", digest_of(p.plan.object_cloud.points_m));
}

// YOLOX-Nano on ONNX Runtime (the shared models' weights, one thread) with depth masks, and the plan on its target.
void say_yolox_perception(Perception& perception, const Input& in) {
  const FramePerception p = perception.run(in.color_bgr, in.depth, in.intrinsics, DronePose{});
  std::vector<double> classes, scores, boxes;
  for (const Instance& instance : p.instances) {
    classes.push_back(instance.class_id);
    scores.push_back(instance.score);
    const cv::Rect& b = instance.box_px;
    boxes.insert(boxes.end(), {double(b.x), double(b.y), double(b.x + b.width), double(b.y + b.height)});
  }
  say_values(in.name, "yolox_classes_id", classes);
  say_values(in.name, "yolox_scores_1", scores);
  say_values(in.name, "yolox_mask_boxes_px", boxes);
  say_values(in.name, "yolox_target_mm", target_numbers(p, 1000.0));
}

}  // namespace
}  // namespace swoop

int main(int argc, char** argv) {
  using namespace swoop;
  digest_input(test_pattern());
  const SyntheticFrame scene = render_bottle_scene();
  std::vector<Input> frames{{"synthetic", scene.color_bgr, scene.depth, scene.mask, scene.intrinsics}};
  const std::string data = argc > 1 ? argv[1] : default_data_dir();
  const auto real = real_masked_frames(data);
  for (std::size_t i = 0; i < real.size() && i < 3; ++i) {
    const RealFrame f = load_real_frame(real[i]);
    frames.push_back({"real_" + f.files.name, f.color_bgr, f.depth, f.mask, f.files.intrinsics});
  }
  // One of each, as the server keeps one: a network's session is made once, not for every frame.
  const PerceptionConfig geometric_config;
  Perception geometric(geometric_config);
  const bool yolox = std::filesystem::exists(yolox_model_path({}));
  std::optional<Perception> detector;
  if (yolox) detector.emplace(test::onboard_yolox());
  for (const Input& in : frames) {
    digest_input(in);
    digest_geometric_perception(geometric, in);
    if (detector) say_yolox_perception(*detector, in);
  }
  if (!yolox) std::printf("yolox skipped: no %s\n", yolox_model_path({}).c_str());
  return 0;
}
