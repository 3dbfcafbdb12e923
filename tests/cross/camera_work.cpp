// swoop-test-camera-work FRAMES [DATA_DIR]: the camera side's work on one frame, FRAMES times: a 640 x 480 colour
// and depth pair encoded as the publisher sends it (JPEG q95 and RVL+zstd in the native frame message). The pair
// is the first real D455 frame of DATA_DIR when there is one, else the synthetic scene. Built for x86-64 and for
// aarch64 so that scripts/bench_camera_work.sh can count the instructions of each (callgrind; a QEMU plugin): the
// same work, not a time. Prints the bytes sent per frame.

#include <cstdio>
#include <string>

#include "io/real_data.h"
#include "sim/synthetic_scene.h"
#include "wire/frame_message.h"

int main(int argc, char** argv) {
  using namespace swoop;
  const int frames = argc > 1 ? std::stoi(argv[1]) : 1;
  const auto real = real_rgbd_frames(argc > 2 ? argv[2] : default_data_dir());
  cv::Mat color, depth;
  CameraIntrinsics intrinsics;
  std::string name = "synthetic";
  for (const RealFrameFiles& files : real) {
    if (files.color.empty() || files.intrinsics.width_px != 640) continue;
    const RealFrame f = load_real_frame(files);
    color = f.color_bgr, depth = f.depth, intrinsics = f.files.intrinsics, name = files.name;
    break;
  }
  if (color.empty()) {
    const SyntheticFrame s = render_bottle_scene();
    color = s.color_bgr, depth = s.depth, intrinsics = s.intrinsics;
  }
  std::size_t bytes = 0;
  for (int n = 0; n < frames; ++n) {
    const FrameMessage m = encode_frame(color, depth, intrinsics, static_cast<std::uint64_t>(n + 1), {1, 1});
    bytes = m.header.size() + m.color.size() + m.depth.size();
  }
  std::printf("camera work: %d frame(s) of %s, %zu bytes each\n", frames, name.c_str(), bytes);
  return 0;
}
