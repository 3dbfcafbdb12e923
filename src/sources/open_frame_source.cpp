#include "sources/open_frame_source.h"

#include <algorithm>
#include <filesystem>
#include <fstream>

#include "camera/recording_source.h"
#include "core/error.h"
#include "io/image_io.h"
#include "io/json_config.h"
#include "io/real_data.h"
#include "recording/frame_mcap.h"
#include "sim/synthetic_scene.h"

namespace swoop {

namespace {

namespace fs = std::filesystem;

std::vector<SourceFrame> synthetic_frames() {
  std::vector<SourceFrame> frames;
  for (std::uint32_t seed = 1; seed <= 4; ++seed) {
    SyntheticSceneConfig scene;
    scene.depth_noise_m = 0.001;
    scene.seed = seed;
    const SyntheticFrame f = render_bottle_scene(scene);
    frames.push_back({"synthetic_" + std::to_string(seed), f.color_bgr, f.depth, f.intrinsics});
  }
  return frames;
}

std::vector<SourceFrame> folder_frames(const fs::path& dir) {
  if (!fs::is_directory(dir)) throw Error(ErrorCode::file_not_found, dir.string() + ": no such folder");
  const fs::path intrinsics_file = dir / "intrinsics.json";
  const CameraIntrinsics k =
      fs::exists(intrinsics_file) ? load_intrinsics(intrinsics_file.string()) : d455_color_640x480();
  std::vector<fs::path> colors;
  for (const auto& entry : fs::directory_iterator(dir)) {
    if (entry.path().filename().string().ends_with("_color.png")) colors.push_back(entry.path());
  }
  std::sort(colors.begin(), colors.end());
  std::vector<SourceFrame> frames;
  for (const fs::path& color : colors) {
    const std::string stem = color.filename().string();
    const std::string name = stem.substr(0, stem.size() - std::string("_color.png").size());
    const fs::path depth = dir / (name + "_depth.png");
    if (!fs::exists(depth)) continue;
    frames.push_back({name, read_color_image(color.string()), read_depth_image(depth.string()), k});
  }
  if (frames.empty()) {
    throw Error(ErrorCode::file_not_found, dir.string() + ": no NAME_color.png with NAME_depth.png pairs");
  }
  return frames;
}

std::vector<SourceFrame> data_frames(const std::string& data_dir) {
  std::vector<SourceFrame> frames;
  for (const RealFrameFiles& files : real_rgbd_frames(data_dir)) {
    if (files.color.empty()) continue;  // the stream always carries colour
    const RealFrame f = load_real_frame(files);
    const cv::Size camera(files.intrinsics.width_px, files.intrinsics.height_px);
    if (f.depth.type() != CV_16UC1 || f.depth.size() != camera || f.color_bgr.size() != camera) continue;
    frames.push_back({files.set + "/" + files.name, f.color_bgr, f.depth, files.intrinsics});
  }
  if (frames.empty()) throw Error(ErrorCode::file_not_found, data_dir + ": no RGB-D frames with colour");
  return frames;
}

// A recording in MCAP (swoop record --mcap): its native frames, as recorded.
class McapRecordingSource : public FrameSource {
 public:
  explicit McapRecordingSource(const std::string& path) : path_(path), reader_(path) {}
  std::optional<SourcedFrame> next() override {
    std::optional<FrameMessage> message = reader_.next();
    if (!message) return std::nullopt;
    return std::move(*message);
  }
  void rewind() override { reader_.rewind(); }
  std::string end_note() const override {
    if (reader_.bytes_lost() == 0) return {};
    return path_ +
           " ends inside a record (its recorder stopped before closing it): " + std::to_string(reader_.bytes_lost()) +
           " bytes after the last whole chunk were not replayed";
  }

 private:
  std::string path_;
  FrameMcapReader reader_;
};

bool is_mcap(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  char magic[5] = {};
  in.read(magic, 5);
  return in && std::string_view(magic, 5) == "\x89MCAP";
}

constexpr std::string_view kRecording = "recording:";

}  // namespace

std::unique_ptr<FrameSource> open_frame_source(const std::string& spec) {
  if (spec.starts_with(kRecording)) {
    const std::string path = spec.substr(kRecording.size());
    if (is_mcap(path)) return std::make_unique<McapRecordingSource>(path);
    return std::make_unique<RecordingSource>(path);
  }
  return std::make_unique<FrameList>(load_frame_source(spec));
}

std::vector<SourceFrame> load_frame_source(const std::string& spec) {
  if (spec == "synthetic") return synthetic_frames();
  if (spec.starts_with("folder:")) return folder_frames(spec.substr(7));
  if (spec == "data") return data_frames(default_data_dir());
  if (spec.starts_with("data:")) return data_frames(spec.substr(5));
  throw Error(ErrorCode::invalid_argument,
              "unknown frame source '" + spec + "' (expected synthetic, folder:DIR, data, data:DIR or recording:FILE)");
}

}  // namespace swoop
