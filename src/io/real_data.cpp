#include "io/real_data.h"

#include <algorithm>
#include <cstdlib>
#include <filesystem>

#include "io/image_io.h"
#include "io/json_config.h"

namespace swoop {

namespace fs = std::filesystem;

std::string default_data_dir() {
  if (const char* env = std::getenv("SWOOP_DATA_DIR")) return env;
  return SWOOP_DEFAULT_DATA_DIR;
}

namespace {

CameraIntrinsics pinhole(double fx, double fy, double cx, double cy) {
  CameraIntrinsics k;
  k.width_px = 640;
  k.height_px = 480;
  k.fx_px = fx;
  k.fy_px = fy;
  k.cx_px = cx;
  k.cy_px = cy;
  return k;
}

bool files_exist(const RealFrameFiles& f) {
  for (const std::string* p : {&f.color, &f.depth, &f.mask}) {
    if (!p->empty() && !fs::exists(*p)) return false;
  }
  return !f.depth.empty();
}

void graspnet_frames(const fs::path& dir, std::vector<RealFrameFiles>& out) {
  const fs::path set = dir / "rgbd_6dof_graspnet";
  if (!fs::exists(set / "intrinsics.json")) return;
  const CameraIntrinsics k = load_intrinsics((set / "intrinsics.json").string());
  for (const char* object : {"blue_mug", "cheezit", "cylinder", "mustard", "pepper"}) {
    const std::string stem = (set / object).string();
    out.push_back(
        {object, "rgbd_6dof_graspnet", stem + "_color.png", stem + "_depth_mm.png", stem + "_object_mask.png", k});
  }
}

void d455_frames(const fs::path& dir, std::vector<RealFrameFiles>& out) {
  const fs::path set = dir / "d455_detectron_realsense";
  out.push_back({"d455_bottle", "d455_detectron_realsense", "", (set / "color_masked_full_depth_mm.png").string(),
                 (set / "color_masked_full_object_mask.png").string(), d455_color_640x480()});
}

void kinect_frames(const fs::path& dir, std::vector<RealFrameFiles>& out) {
  const fs::path set = dir / "rgbd_pcl_kinect" / "derived";
  const std::string milk = (set / "milk_cartoon_all_small_clorox").string();
  out.push_back({"kinect_milk", "rgbd_pcl_kinect", milk + "_color.png", milk + "_depth_mm.png", milk + "_milk_mask.png",
                 pinhole(525, 525, 319.5, 239.5)});
  for (const char* stamp : {"20121214T142255.814212", "20121214T142256.068683", "20121214T142256.332395"}) {
    const std::string stem = (set / (std::string("frame_") + stamp)).string();
    out.push_back({std::string("kinect_") + stamp, "rgbd_pcl_kinect", stem + "_color.png", stem + "_depth_mm.png", "",
                   pinhole(525, 525, 320, 240)});
  }
  out.push_back({"kinect_table_scene", "rgbd_pcl_kinect", "",
                 (set / "table_scene_mug_stereo_textured_depth_mm.png").string(), "", pinhole(525, 525, 319.5, 239.5)});
}

void annotator_frames(const fs::path& dir, std::vector<RealFrameFiles>& out) {
  const fs::path set = dir / "rgbd_realsense_annotator";
  if (!fs::exists(set / "realsense_intrinsic.json")) return;
  out.push_back({"realsense_mallet", "rgbd_realsense_annotator", (set / "rgb.png").string(),
                 (set / "depth.png").string(), "", load_intrinsics((set / "realsense_intrinsic.json").string())});
}

}  // namespace

std::vector<RealFrameFiles> real_rgbd_frames(const std::string& data_dir) {
  std::vector<RealFrameFiles> all;
  const fs::path dir(data_dir);
  graspnet_frames(dir, all);
  d455_frames(dir, all);
  kinect_frames(dir, all);
  annotator_frames(dir, all);
  std::erase_if(all, [](const RealFrameFiles& f) { return !files_exist(f); });
  return all;
}

std::vector<RealFrameFiles> real_masked_frames(const std::string& data_dir) {
  auto frames = real_rgbd_frames(data_dir);
  std::erase_if(frames, [](const RealFrameFiles& f) { return f.mask.empty(); });
  return frames;
}

std::vector<RealCloudFile> real_clouds(const std::string& data_dir) {
  std::vector<RealCloudFile> clouds;
  const fs::path d455 = fs::path(data_dir) / "d455_detectron_realsense" / "clouds";
  const fs::path graspnet = fs::path(data_dir) / "rgbd_6dof_graspnet";
  const fs::path kinect = fs::path(data_dir) / "rgbd_pcl_kinect" / "test";
  for (const fs::path& folder : {d455, graspnet, kinect}) {
    if (!fs::is_directory(folder)) continue;
    for (const auto& entry : fs::directory_iterator(folder)) {
      if (entry.path().extension() != ".pcd") continue;
      clouds.push_back({entry.path().stem().string(), entry.path().string(), folder == d455});
    }
  }
  std::sort(clouds.begin(), clouds.end(), [](const auto& a, const auto& b) { return a.path < b.path; });
  return clouds;
}

RealFrame load_real_frame(const RealFrameFiles& files) {
  RealFrame frame;
  frame.files = files;
  if (!files.color.empty()) frame.color_bgr = read_color_image(files.color);
  frame.depth = read_depth_image(files.depth);
  frame.mask = files.mask.empty() ? cv::Mat(frame.depth.size(), CV_8UC1, cv::Scalar(255)) : read_mask_image(files.mask);
  return frame;
}

}  // namespace swoop
