// swoop-test-drone-work WORK FRAMES [DATA_DIR]: one frame's work on the drone's computer, FRAMES times, on a
// 640 x 480 colour and depth pair: the first real D455 frame of DATA_DIR when there is one, else the synthetic
// scene. WORK is
//   camera     the camera side: the pair encoded as the publisher sends it (JPEG q95 and RVL+zstd in the native
//              frame message); prints the bytes sent per frame;
//   geometric  the vision server fully onboard: the geometric segmenter, the target and its grasp plan;
//   yolox      the same with YOLOX-Nano on ONNX Runtime (one thread) and depth masks.
// Built for x86-64 and for aarch64 so that scripts/bench_drone_work.sh can count the instructions of each
// (callgrind; a QEMU plugin): the same work, not a time.

#include <cstdio>
#include <string>

#include "io/real_data.h"
#include "onboard_yolox.h"
#include "sim/synthetic_scene.h"
#include "vision/perception.h"
#include "wire/frame_message.h"

namespace swoop {
namespace {

struct Pair {
  std::string name = "synthetic";
  cv::Mat color, depth;
  CameraIntrinsics intrinsics;
};

Pair first_pair(const std::string& data_dir) {
  for (const RealFrameFiles& files : real_rgbd_frames(data_dir)) {
    if (files.color.empty() || files.intrinsics.width_px != 640) continue;
    const RealFrame f = load_real_frame(files);
    return {files.name, f.color_bgr, f.depth, f.files.intrinsics};
  }
  const SyntheticFrame s = render_bottle_scene();
  return {"synthetic", s.color_bgr, s.depth, s.intrinsics};
}

void camera_work(const Pair& pair, int frames) {
  std::size_t bytes = 0;
  for (int n = 0; n < frames; ++n) {
    const FrameMessage m =
        encode_frame(pair.color, pair.depth, pair.intrinsics, static_cast<std::uint64_t>(n + 1), {1, 1});
    bytes = m.header.size() + m.color.size() + m.depth.size();
  }
  std::printf("camera work: %d frame(s) of %s, %zu bytes each\n", frames, pair.name.c_str(), bytes);
}

void vision_work(const Pair& pair, int frames, const PerceptionConfig& config, const char* what) {
  Perception perception(config);
  std::string said = "no frame";
  for (int n = 0; n < frames; ++n) {
    const FramePerception p = perception.run(pair.color, pair.depth, pair.intrinsics, DronePose{});
    said = p.usable() ? std::to_string(p.instances.size()) + " instance(s), a target" : p.reason;
  }
  std::printf("%s work: %d frame(s) of %s: %s\n", what, frames, pair.name.c_str(), said.c_str());
}

}  // namespace
}  // namespace swoop

int main(int argc, char** argv) {
  using namespace swoop;
  const std::string work = argc > 1 ? argv[1] : "";
  const int frames = argc > 2 ? std::stoi(argv[2]) : 1;
  const Pair pair = first_pair(argc > 3 ? argv[3] : default_data_dir());
  if (work == "camera") {
    camera_work(pair, frames);
  } else if (work == "geometric") {
    vision_work(pair, frames, PerceptionConfig{}, "geometric");
  } else if (work == "yolox") {
    vision_work(pair, frames, test::onboard_yolox(), "yolox");
  } else {
    std::fprintf(stderr, "usage: swoop-test-drone-work camera|geometric|yolox FRAMES [DATA_DIR]\n");
    return 2;
  }
  return 0;
}
