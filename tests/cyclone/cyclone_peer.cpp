// A ROS 2 peer on Cyclone DDS (the DDS under rmw_cyclonedds), for the tests: an implementation of DDS other than
// swoop's Fast DDS, with message types from ros2_messages.idl (written from the .msg definitions, not from swoop's
// encoders). Between two DDS implementations nothing goes through shared memory: every sample crosses UDP, as it
// would between two machines.
//
//   swoop-test-cyclone-peer listen DOMAIN SECONDS OUT.jsonl TOPIC=KIND...
//       one JSON line per sample heard (KIND: pose, detections, cloud, tf, image, compressed, camera_info; and
//       tf_static, read as tf2_ros's static listener reads: reliable, transient local, keep last 100)
//   swoop-test-cyclone-peer camera DOMAIN FRAMES_DIR raw|compressed FRAMES RATE_HZ
//       realsense-ros's topics (/camera/camera/...) and /drone/pose from the frames a test prepared
//       (camera.json: the pose and each frame's camera; N.rgb and N.depth, or N.jpg, N.cdepth and
//       N.cdepth.format); one JSON line per frame sent
//
// ROS_LOCALHOST_ONLY=1 gives what rmw_cyclonedds gives: the loopback interface only.

#include <dds/dds.h>

#include <chrono>
#include <csignal>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <functional>
#include <iostream>
#include <map>
#include <nlohmann/json.hpp>
#include <string>
#include <thread>
#include <vector>

#include "ros2_messages.h"

namespace {

using Json = nlohmann::json;
namespace fs = std::filesystem;

volatile std::sig_atomic_t g_stop = 0;

[[noreturn]] void fail(const std::string& why) {
  std::cerr << "cyclone peer: " << why << "\n";
  std::exit(2);
}

std::int64_t now_ns() {
  return std::chrono::duration_cast<std::chrono::nanoseconds>(std::chrono::system_clock::now().time_since_epoch())
      .count();
}

builtin_interfaces_msg_dds__Time_ time_of(std::int64_t ns) {
  return {static_cast<std::int32_t>(ns / 1000000000), static_cast<std::uint32_t>(ns % 1000000000)};
}
std::int64_t ns_of(const builtin_interfaces_msg_dds__Time_& t) {
  return static_cast<std::int64_t>(t.sec_) * 1000000000 + t.nanosec_;
}

// rmw_cyclonedds's localhost-only configuration, then the user's CYCLONEDDS_URI, as it joins them.
dds_entity_t participant_on(int domain) {
  const char* localhost = std::getenv("ROS_LOCALHOST_ONLY");
  if (localhost && std::string(localhost) == "1") {
    std::string config =
        "<CycloneDDS><Domain><General><Interfaces><NetworkInterface address=\"127.0.0.1\"/></Interfaces></General>"
        "</Domain></CycloneDDS>,";
    if (const char* uri = std::getenv("CYCLONEDDS_URI")) config += uri;
    if (dds_create_domain(static_cast<dds_domainid_t>(domain), config.c_str()) < 0) fail("no localhost domain");
  }
  const dds_entity_t participant = dds_create_participant(static_cast<dds_domainid_t>(domain), nullptr, nullptr);
  if (participant < 0) fail(std::string("no participant: ") + dds_strretcode(participant));
  return participant;
}

dds_qos_t* latched_qos() {
  dds_qos_t* qos = dds_create_qos();
  dds_qset_reliability(qos, DDS_RELIABILITY_RELIABLE, DDS_SECS(1));
  dds_qset_durability(qos, DDS_DURABILITY_TRANSIENT_LOCAL);
  dds_qset_history(qos, DDS_HISTORY_KEEP_LAST, 100);
  return qos;
}

dds_qos_t* best_effort_qos(int depth) {
  dds_qos_t* qos = dds_create_qos();
  dds_qset_reliability(qos, DDS_RELIABILITY_BEST_EFFORT, 0);
  dds_qset_durability(qos, DDS_DURABILITY_VOLATILE);
  dds_qset_history(qos, DDS_HISTORY_KEEP_LAST, depth);
  return qos;
}

Json header_json(const std_msgs_msg_dds__Header_& h) {
  return {{"stamp_ns", ns_of(h.stamp_)}, {"frame_id", h.frame_id_}};
}
Json pose_json(const geometry_msgs_msg_dds__Pose_& p) {
  return {{"position", {p.position_.x_, p.position_.y_, p.position_.z_}},
          {"orientation", {p.orientation_.x_, p.orientation_.y_, p.orientation_.z_, p.orientation_.w_}}};
}

Json pose_stamped(const void* s) {
  const auto& m = *static_cast<const geometry_msgs_msg_dds__PoseStamped_*>(s);
  Json j = pose_json(m.pose_);
  j["header"] = header_json(m.header_);
  return j;
}

Json detections(const void* s) {
  const auto& m = *static_cast<const vision_msgs_msg_dds__Detection3DArray_*>(s);
  Json all = Json::array();
  for (std::uint32_t i = 0; i < m.detections_._length; ++i) {
    const auto& d = m.detections_._buffer[i];
    Json results = Json::array();
    for (std::uint32_t r = 0; r < d.results_._length; ++r) {
      const auto& h = d.results_._buffer[r];
      results.push_back({{"class_id", h.hypothesis_.class_id_}, {"score", h.hypothesis_.score_}});
    }
    all.push_back({{"results", results},
                   {"center", pose_json(d.bbox_.center_)},
                   {"size", {d.bbox_.size_.x_, d.bbox_.size_.y_, d.bbox_.size_.z_}},
                   {"id", d.id_}});
  }
  return {{"header", header_json(m.header_)}, {"detections", all}};
}

Json cloud(const void* s) {
  const auto& m = *static_cast<const sensor_msgs_msg_dds__PointCloud2_*>(s);
  Json fields = Json::array();
  for (std::uint32_t i = 0; i < m.fields_._length; ++i) {
    const auto& f = m.fields_._buffer[i];
    fields.push_back({{"name", f.name_}, {"offset", f.offset_}, {"datatype", f.datatype_}, {"count", f.count_}});
  }
  Json first = Json::array();  // the first point's x, y, z
  if (m.point_step_ >= 12 && m.data_._length >= 12) {
    for (int c = 0; c < 3; ++c) {
      float v = 0;
      std::memcpy(&v, m.data_._buffer + 4 * c, 4);
      first.push_back(v);
    }
  }
  return {{"header", header_json(m.header_)},
          {"width", m.width_},
          {"height", m.height_},
          {"fields", fields},
          {"point_step", m.point_step_},
          {"row_step", m.row_step_},
          {"data_bytes", m.data_._length},
          {"first_point", first},
          {"is_dense", m.is_dense_}};
}

Json tf(const void* s) {
  const auto& m = *static_cast<const tf2_msgs_msg_dds__TFMessage_*>(s);
  Json all = Json::array();
  for (std::uint32_t i = 0; i < m.transforms_._length; ++i) {
    const auto& t = m.transforms_._buffer[i];
    const auto& x = t.transform_;
    all.push_back({{"header", header_json(t.header_)},
                   {"child_frame_id", t.child_frame_id_},
                   {"translation", {x.translation_.x_, x.translation_.y_, x.translation_.z_}},
                   {"rotation", {x.rotation_.x_, x.rotation_.y_, x.rotation_.z_, x.rotation_.w_}}});
  }
  return {{"transforms", all}};
}

Json image(const void* s) {
  const auto& m = *static_cast<const sensor_msgs_msg_dds__Image_*>(s);
  return {{"header", header_json(m.header_)}, {"width", m.width_}, {"height", m.height_},
          {"encoding", m.encoding_},          {"step", m.step_},   {"data_bytes", m.data_._length}};
}

Json compressed(const void* s) {
  const auto& m = *static_cast<const sensor_msgs_msg_dds__CompressedImage_*>(s);
  return {{"header", header_json(m.header_)}, {"format", m.format_}, {"data_bytes", m.data_._length}};
}

Json camera_info(const void* s) {
  const auto& m = *static_cast<const sensor_msgs_msg_dds__CameraInfo_*>(s);
  return {{"header", header_json(m.header_)},
          {"width", m.width_},
          {"height", m.height_},
          {"k", std::vector<double>(m.k_, m.k_ + 9)}};
}

struct Kind {
  const dds_topic_descriptor_t* descriptor;
  Json (*to_json)(const void*);
  bool latched = false;
};
const std::map<std::string, Kind> kKinds{
    {"pose", {&geometry_msgs_msg_dds__PoseStamped__desc, pose_stamped}},
    {"detections", {&vision_msgs_msg_dds__Detection3DArray__desc, detections}},
    {"cloud", {&sensor_msgs_msg_dds__PointCloud2__desc, cloud}},
    {"tf", {&tf2_msgs_msg_dds__TFMessage__desc, tf}},
    {"tf_static", {&tf2_msgs_msg_dds__TFMessage__desc, tf, true}},
    {"image", {&sensor_msgs_msg_dds__Image__desc, image}},
    {"compressed", {&sensor_msgs_msg_dds__CompressedImage__desc, compressed}},
    {"camera_info", {&sensor_msgs_msg_dds__CameraInfo__desc, camera_info}},
};

struct Reader {
  std::string ros_topic;
  const Kind* kind;
  dds_entity_t reader;
};

// "rt/" + the ROS topic, as every rmw names DDS topics.
dds_entity_t topic_on(dds_entity_t participant, const dds_topic_descriptor_t* d, const std::string& ros_topic) {
  const dds_entity_t topic = dds_create_topic(participant, d, ("rt" + ros_topic).c_str(), nullptr, nullptr);
  if (topic < 0) fail("no topic " + ros_topic + ": " + dds_strretcode(topic));
  return topic;
}

int listen(int domain, double seconds, const std::string& out_path, const std::vector<std::string>& specs) {
  const dds_entity_t participant = participant_on(domain);
  std::vector<Reader> readers;
  dds_qos_t* qos = best_effort_qos(64);  // best effort matches a reliable writer and a best-effort one
  dds_qos_t* latched = latched_qos();
  for (const std::string& spec : specs) {
    const auto eq = spec.find('=');
    const auto kind = kKinds.find(eq == std::string::npos ? "" : spec.substr(eq + 1));
    if (kind == kKinds.end()) fail("not TOPIC=KIND: " + spec);
    const std::string ros_topic = spec.substr(0, eq);
    const dds_entity_t r = dds_create_reader(participant, topic_on(participant, kind->second.descriptor, ros_topic),
                                             kind->second.latched ? latched : qos, nullptr);
    if (r < 0) fail("no reader on " + ros_topic);
    readers.push_back({ros_topic, &kind->second, r});
  }
  dds_delete_qos(qos);
  dds_delete_qos(latched);
  std::ofstream out(out_path);
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::duration<double>(seconds);
  while (!g_stop && std::chrono::steady_clock::now() < deadline) {
    bool any = false;
    for (const Reader& r : readers) {
      void* samples[16] = {nullptr};
      dds_sample_info_t infos[16];
      const dds_return_t n = dds_take(r.reader, samples, infos, 16, 16);
      for (dds_return_t i = 0; i < n; ++i) {
        if (!infos[i].valid_data) continue;
        Json line = r.kind->to_json(samples[i]);
        line["topic"] = r.ros_topic;
        line["heard_ns"] = now_ns();
        out << line.dump() << "\n";
        any = true;
      }
      if (n > 0) dds_return_loan(r.reader, samples, n);
    }
    if (any) {
      out.flush();
    } else {
      std::this_thread::sleep_for(std::chrono::milliseconds(2));
    }
  }
  dds_delete(participant);
  return 0;
}

std::vector<std::uint8_t> bytes_of(const fs::path& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) fail("cannot read " + path.string());
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

dds_sequence_uint8 sequence_of(std::vector<std::uint8_t>& bytes) {
  return {static_cast<std::uint32_t>(bytes.size()), static_cast<std::uint32_t>(bytes.size()), bytes.data(), false};
}

struct Writers {
  dds_entity_t color, depth, info, pose;
};

Writers camera_writers(dds_entity_t participant, bool compressed) {
  dds_qos_t* qos = best_effort_qos(5);  // rmw_qos_profile_sensor_data, as realsense-ros publishes
  const auto* image = compressed ? &sensor_msgs_msg_dds__CompressedImage__desc : &sensor_msgs_msg_dds__Image__desc;
  const std::string color = compressed ? "/camera/camera/color/image_raw/compressed" : "/camera/camera/color/image_raw";
  const std::string depth = compressed ? "/camera/camera/aligned_depth_to_color/image_raw/compressedDepth"
                                       : "/camera/camera/aligned_depth_to_color/image_raw";
  Writers w{
      dds_create_writer(participant, topic_on(participant, image, color), qos, nullptr),
      dds_create_writer(participant, topic_on(participant, image, depth), qos, nullptr),
      dds_create_writer(
          participant,
          topic_on(participant, &sensor_msgs_msg_dds__CameraInfo__desc, "/camera/camera/color/camera_info"), qos,
          nullptr),
      dds_create_writer(participant, topic_on(participant, &geometry_msgs_msg_dds__PoseStamped__desc, "/drone/pose"),
                        qos, nullptr)};
  dds_delete_qos(qos);
  if (w.color < 0 || w.depth < 0 || w.info < 0 || w.pose < 0) fail("no camera writers");
  return w;
}

// As realsense-ros fills it for a D4xx colour stream.
sensor_msgs_msg_dds__CameraInfo_ info_of(const Json& lens, std_msgs_msg_dds__Header_ header, std::vector<double>& d) {
  sensor_msgs_msg_dds__CameraInfo_ info{};
  info.header_ = header;
  info.width_ = lens["width"];
  info.height_ = lens["height"];
  info.distortion_model_ = const_cast<char*>("plumb_bob");
  d = lens["d"].get<std::vector<double>>();
  info.d_ = {static_cast<std::uint32_t>(d.size()), static_cast<std::uint32_t>(d.size()), d.data(), false};
  const auto k = lens["k"].get<std::vector<double>>();
  std::copy(k.begin(), k.end(), info.k_);
  const double r[9] = {1, 0, 0, 0, 1, 0, 0, 0, 1};
  std::copy(r, r + 9, info.r_);
  const double p[12] = {k[0], 0, k[2], 0, 0, k[4], k[5], 0, 0, 0, 1, 0};
  std::copy(p, p + 12, info.p_);
  return info;
}

// Publishes one frame's four messages, all stamped with `stamp`.
void publish_frame(const Writers& w, const fs::path& dir, int n, bool compressed, const Json& camera,
                   std::int64_t stamp) {
  char frame_id[] = "camera_color_optical_frame";
  const std_msgs_msg_dds__Header_ header{time_of(stamp), frame_id};
  const std::string base = (dir / std::to_string(n)).string();
  const Json& lens = camera["cameras"][n];
  const std::uint32_t width = lens["width"], height = lens["height"];
  char world[] = "world";
  const auto position = camera["pose"].get<std::vector<double>>();
  const geometry_msgs_msg_dds__PoseStamped_ pose{{time_of(stamp), world},
                                                 {{position[0], position[1], position[2]}, {0, 0, 0, 1}}};
  dds_write(w.pose, &pose);
  std::vector<double> d;
  const sensor_msgs_msg_dds__CameraInfo_ info = info_of(lens, header, d);
  dds_write(w.info, &info);
  if (compressed) {
    auto jpeg = bytes_of(base + ".jpg"), depth = bytes_of(base + ".cdepth");
    auto format = bytes_of(base + ".cdepth.format");
    format.push_back(0);
    char jpeg_format[] = "rgb8; jpeg compressed bgr8";
    const sensor_msgs_msg_dds__CompressedImage_ c{header, jpeg_format, sequence_of(jpeg)};
    const sensor_msgs_msg_dds__CompressedImage_ z{header, reinterpret_cast<char*>(format.data()), sequence_of(depth)};
    dds_write(w.color, &c);
    dds_write(w.depth, &z);
  } else {
    auto rgb = bytes_of(base + ".rgb"), depth = bytes_of(base + ".depth");
    char rgb8[] = "rgb8", mono16[] = "16UC1";
    const sensor_msgs_msg_dds__Image_ c{header, height, width, rgb8, 0, width * 3, sequence_of(rgb)};
    const sensor_msgs_msg_dds__Image_ z{header, height, width, mono16, 0, width * 2, sequence_of(depth)};
    dds_write(w.color, &c);
    dds_write(w.depth, &z);
  }
}

int camera(int domain, const fs::path& dir, bool compressed, int frames, double rate_hz) {
  const dds_entity_t participant = participant_on(domain);
  const Writers w = camera_writers(participant, compressed);
  const Json camera = Json::parse(std::ifstream(dir / "camera.json"));
  const int distinct = static_cast<int>(camera["cameras"].size());
  // Until someone listens: best effort sends to no one before the readers are matched.
  dds_publication_matched_status_t matched{};
  for (int i = 0; i < 2000 && !g_stop && matched.current_count == 0; ++i) {
    dds_get_publication_matched_status(w.depth, &matched);
    std::this_thread::sleep_for(std::chrono::milliseconds(5));
  }
  std::this_thread::sleep_for(std::chrono::milliseconds(500));  // the other topics' readers match a moment later
  const auto period = std::chrono::duration<double>(1.0 / rate_hz);
  auto next = std::chrono::steady_clock::now();
  for (int n = 0; n < frames && !g_stop; ++n) {
    const std::int64_t stamp = now_ns();
    publish_frame(w, dir, n % distinct, compressed, camera, stamp);
    std::cout << Json{{"frame", n % distinct}, {"stamp_ns", stamp}}.dump() << std::endl;
    next += std::chrono::duration_cast<std::chrono::steady_clock::duration>(period);
    std::this_thread::sleep_until(next);
  }
  std::this_thread::sleep_for(std::chrono::milliseconds(300));  // the last fragments leave before the writer goes
  dds_delete(participant);
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  std::signal(SIGTERM, [](int) { g_stop = 1; });
  std::signal(SIGINT, [](int) { g_stop = 1; });
  const std::vector<std::string> args(argv + 1, argv + argc);
  if (args.size() >= 5 && args[0] == "listen") {
    return listen(std::stoi(args[1]), std::stod(args[2]), args[3], {args.begin() + 4, args.end()});
  }
  if (args.size() == 6 && args[0] == "camera") {
    return camera(std::stoi(args[1]), args[2], args[3] == "compressed", std::stoi(args[4]), std::stod(args[5]));
  }
  fail("usage: listen DOMAIN SECONDS OUT TOPIC=KIND... | camera DOMAIN DIR raw|compressed FRAMES RATE_HZ");
}
