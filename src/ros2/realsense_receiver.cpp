#include "ros2/realsense_receiver.h"

#include <algorithm>
#include <atomic>
#include <cmath>
#include <mutex>
#include <opencv2/imgproc.hpp>
#include <optional>
#include <utility>

#include "codec/compressed_depth.h"
#include "codec/jpeg_codec.h"
#include "core/error.h"
#include "core/latest_slot.h"

namespace swoop::ros2 {

namespace {

// A colour or depth message as it came: raw or compressed, with its stamp.
struct Arrived {
  std::int64_t stamp_ns = 0;
  std::optional<Image> raw;
  std::optional<CompressedImage> compressed;
};

struct Pair {
  Arrived color, depth;
  Instant received;
};

Arrived arrival(const CdrBytes& m, bool compressed) {
  Arrived a;
  if (compressed) {
    a.compressed = decode_compressed_image(m);
    a.stamp_ns = a.compressed->header.stamp_ns;
  } else {
    a.raw = decode_image(m);
    a.stamp_ns = a.raw->header.stamp_ns;
  }
  return a;
}

cv::Mat color_of(const Arrived& a) {
  if (a.compressed) {
    if (a.compressed->format.find("jpeg") == std::string::npos) {
      throw Error(ErrorCode::unsupported_format, "colour CompressedImage '" + a.compressed->format + "': JPEG only");
    }
    return decode_jpeg_bgr(a.compressed->data);
  }
  const Image& i = *a.raw;
  if (i.encoding != "rgb8" && i.encoding != "bgr8") {
    throw Error(ErrorCode::unsupported_format, "colour Image encoding '" + i.encoding + "': rgb8 or bgr8 only");
  }
  if (i.step < i.width * 3) throw Error(ErrorCode::size_mismatch, "colour Image rows shorter than its width");
  const cv::Mat view(static_cast<int>(i.height), static_cast<int>(i.width), CV_8UC3,
                     const_cast<std::uint8_t*>(i.data.data()), i.step);
  cv::Mat bgr;
  if (i.encoding == "rgb8") {
    cv::cvtColor(view, bgr, cv::COLOR_RGB2BGR);
  } else {
    bgr = view.clone();
  }
  return bgr;
}

cv::Mat depth_of(const Arrived& a, const DecodeLimits& limits) {
  if (a.compressed) return decode_compressed_depth(a.compressed->format, a.compressed->data, limits);
  const Image& i = *a.raw;
  if ((i.encoding != "16UC1" && i.encoding != "mono16") || i.big_endian) {
    throw Error(ErrorCode::unsupported_format, "depth Image encoding '" + i.encoding + "': 16UC1 little-endian only");
  }
  if (i.step < i.width * 2) throw Error(ErrorCode::size_mismatch, "depth Image rows shorter than its width");
  return cv::Mat(static_cast<int>(i.height), static_cast<int>(i.width), CV_16UC1,
                 const_cast<std::uint8_t*>(i.data.data()), i.step)
      .clone();
}

class RealsenseReceiver : public FrameReceiver {
 public:
  explicit RealsenseReceiver(const RealsenseReceiverConfig& config) : config_(config), node_(config.node) {
    const auto& t = config.topics;
    node_.subscribe(t.color(), t.compressed ? kCompressedImageType : kImageType, kSensorDataQos,
                    [this](CdrBytes m) { arrived(std::move(m), true); });
    node_.subscribe(t.depth(), t.compressed ? kCompressedImageType : kImageType, kSensorDataQos,
                    [this](CdrBytes m) { arrived(std::move(m), false); });
    node_.subscribe(t.info(), kCameraInfoType, kSensorDataQos, [this](CdrBytes m) { info_arrived(m); });
  }

  ~RealsenseReceiver() override { node_.close(); }  // its callbacks use the other members
  RealsenseReceiver(const RealsenseReceiver&) = delete;
  RealsenseReceiver& operator=(const RealsenseReceiver&) = delete;

  std::optional<ReceivedFrame> receive(std::chrono::milliseconds timeout) override {
    throw_pending_problem();
    std::optional<Pair> pair = pairs_.take(timeout);
    if (!pair) return std::nullopt;
    return frame_of(*pair);
  }

  std::string endpoint() const override {
    return "ros2:" + config_.topics.camera + " (DDS domain " + std::to_string(config_.node.domain_id) + ")";
  }

  std::string tally() const override {
    return "ROS 2 camera: " + std::to_string(colors_) + " colour, " + std::to_string(depths_) + " depth, " +
           std::to_string(infos_) + " camera_info message(s), " + std::to_string(pairs_made_) + " frame pair(s); " +
           std::to_string(node_.counters().refused) + " over the size cap";
  }

  // Samples over the size cap that the node dropped since the last call, in one line: the server logs and counts it
  // with the link's other events.
  std::vector<std::string> take_link_resets() override {
    const std::uint64_t refused = node_.counters().refused;
    if (refused == reported_refused_) return {};
    const std::uint64_t since = refused - std::exchange(reported_refused_, refused);
    return {std::to_string(since) + " sample(s) over the " + std::to_string(config_.node.max_message_bytes) +
            "-byte cap dropped"};
  }

 private:
  // Fast DDS's thread: decode the CDR (cheap), keep the newest of each, pair them.
  void arrived(CdrBytes message, bool color) {
    ++(color ? colors_ : depths_);
    try {
      Arrived a = arrival(message, config_.topics.compressed);
      std::lock_guard lock(mutex_);
      (color ? color_ : depth_) = std::move(a);
      if (!color_ || !depth_) return;
      const double gap_s = std::abs(static_cast<double>(color_->stamp_ns - depth_->stamp_ns)) * 1e-9;
      if (gap_s > config_.max_pair_gap_s) return;  // wait for the other's next
      pairs_.put({std::move(*color_), std::move(*depth_), Instant::now()});
      ++pairs_made_;
      color_.reset();
      depth_.reset();
    } catch (const Error& e) {
      note_problem(e);
    }
  }

  void info_arrived(const CdrBytes& message) {
    ++infos_;
    try {
      const CameraIntrinsics k = intrinsics_of(decode_camera_info(message));
      std::lock_guard lock(mutex_);
      intrinsics_ = k;
    } catch (const Error& e) {
      note_problem(e);
    }
  }

  void note_problem(const Error& e) {
    std::lock_guard lock(mutex_);
    if (problem_) {
      ++more_problems_;
    } else {
      problem_ = e;
    }
  }

  // The first problem since the last call, with how many more there were: each is a refused frame.
  void throw_pending_problem() {
    std::lock_guard lock(mutex_);
    if (!problem_) return;
    const Error first = *problem_;
    const std::size_t more = std::exchange(more_problems_, 0);
    problem_.reset();
    if (more == 0) throw first;
    throw Error(first.code(), std::string(first.what()) + " (and " + std::to_string(more) + " more messages since)");
  }

  ReceivedFrame frame_of(const Pair& p) {
    const std::optional<CameraIntrinsics> k = [&] {
      std::lock_guard lock(mutex_);
      return intrinsics_;
    }();
    if (!k) throw Error(ErrorCode::malformed_message, "no CameraInfo on " + config_.topics.info() + " yet");
    ReceivedFrame f;
    f.frame.sequence = sequence_++;
    f.frame.times = {p.color.stamp_ns, p.color.stamp_ns};
    f.frame.intrinsics = *k;
    f.frame.color_bgr = color_of(p.color);
    f.frame.depth = depth_of(p.depth, config_.limits);
    for (const cv::Mat* m : {&f.frame.color_bgr, &f.frame.depth}) {
      if (m->cols != k->width_px || m->rows != k->height_px) {
        throw Error(ErrorCode::size_mismatch, "a " + std::to_string(m->cols) + "x" + std::to_string(m->rows) +
                                                  " image from a " + std::to_string(k->width_px) + "x" +
                                                  std::to_string(k->height_px) + " camera (CameraInfo)");
      }
    }
    f.has_capture_time = true;
    f.received = p.received;
    f.decoded_ns = now_ns();
    return f;
  }

  RealsenseReceiverConfig config_;
  std::uint64_t reported_refused_ = 0;  // the receiving thread's
  std::atomic<std::uint64_t> colors_{0}, depths_{0}, infos_{0}, pairs_made_{0};
  std::mutex mutex_;
  std::optional<Arrived> color_, depth_;
  std::optional<CameraIntrinsics> intrinsics_;
  std::optional<Error> problem_;  // the first since the last receive(), thrown from it
  std::size_t more_problems_ = 0;
  LatestSlot<Pair> pairs_;
  std::uint64_t sequence_ = 0;
  DdsNode node_;  // closed first (destructor): its threads call into the rest
};

}  // namespace

std::string RealsenseTopics::color() const { return camera + "/color/image_raw" + (compressed ? "/compressed" : ""); }
std::string RealsenseTopics::depth() const {
  return camera + "/aligned_depth_to_color/image_raw" + (compressed ? "/compressedDepth" : "");
}
std::string RealsenseTopics::info() const { return camera + "/color/camera_info"; }

std::unique_ptr<FrameReceiver> make_realsense_receiver(const RealsenseReceiverConfig& config) {
  return std::make_unique<RealsenseReceiver>(config);
}

CameraIntrinsics intrinsics_of(const CameraInfo& info, Distortion plumb_bob_means) {
  CameraIntrinsics k;
  k.width_px = static_cast<int>(info.width);
  k.height_px = static_cast<int>(info.height);
  k.fx_px = info.k[0];
  k.fy_px = info.k[4];
  k.cx_px = info.k[2];
  k.cy_px = info.k[5];
  k.depth_scale_m_per_unit = 0.001;  // REP 118: 16-bit depth in millimetres
  const bool distorted = std::any_of(info.d.begin(), info.d.end(), [](double c) { return c != 0.0; });
  if (distorted && info.distortion_model != "plumb_bob") {
    throw Error(ErrorCode::unsupported_format,
                "CameraInfo distortion model '" + info.distortion_model + "': only plumb_bob (Brown-Conrady) or none");
  }
  if (distorted) {
    k.distortion = plumb_bob_means;
    std::copy_n(info.d.begin(), std::min<std::size_t>(5, info.d.size()), k.coeffs.begin());
  }
  try {
    validate(k);
  } catch (const std::invalid_argument& e) {
    throw Error(ErrorCode::invalid_config, std::string("CameraInfo: ") + e.what());
  }
  return k;
}

}  // namespace swoop::ros2
