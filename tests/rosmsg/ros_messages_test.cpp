// ROS 2 messages as CDR: the bytes of the documented layout by hand, both
// directions against the official Foxglove libraries (@foxglove/rosmsg2-
// serialization with the ROS 2 Humble definitions), and hostile messages.

#include "rosmsg/ros_messages.h"

#include <gtest/gtest.h>

#include <fstream>
#include <nlohmann/json.hpp>

#include "core/error.h"
#include "rosmsg/cdr.h"
#include "support/npm_tools.h"
#include "support/rosmsg_tools.h"
#include "support/test_data.h"

namespace swoop::ros2 {
namespace {

using Json = nlohmann::json;

template <class F>
ErrorCode error_of(F&& f) {
  try {
    f();
  } catch (const Error& e) {
    return e.code();
  }
  ADD_FAILURE() << "no error";
  return ErrorCode::invalid_argument;
}

std::vector<std::uint8_t> le_double(double v) {
  std::vector<std::uint8_t> b(8);
  std::memcpy(b.data(), &v, 8);
  return b;
}

Image image_of(std::uint32_t height, std::uint32_t width, const std::string& encoding, std::uint32_t step,
               std::vector<std::uint8_t> data) {
  Image m;
  m.header = {0, "cam"};
  m.height = height;
  m.width = width;
  m.encoding = encoding;
  m.step = step;
  m.data = std::move(data);
  return m;
}

CameraInfo d455_info() {
  CameraInfo m;
  m.header = {1'700'000'000'250'000'000, "camera_color_optical_frame"};
  m.height = 480;
  m.width = 640;
  m.distortion_model = "plumb_bob";
  m.d = {0.1, -0.2, 0.001, 0.002, 0.05};
  m.k = {380.0, 0, 320.5, 0, 381.0, 240.25, 0, 0, 1};
  m.r = {1, 0, 0, 0, 1, 0, 0, 0, 1};
  m.p = {380.0, 0, 320.5, 0, 0, 381.0, 240.25, 0, 0, 0, 1, 0};
  m.binning_x = 1;
  m.roi_width = 7;
  m.roi_do_rectify = true;
  return m;
}

TEST(RosMessages, PoseStampedIsTheDocumentedLayoutByteForByte) {
  PoseStamped m;
  m.header = {1'500'000'000, "map"};
  m.pose.position_m = {1.0, -2.0, 0.5};
  m.pose.orientation = Eigen::Quaterniond(0.5, 0.5, 0.5, 0.5);                         // w, x, y, z
  std::vector<std::uint8_t> expected = {0x00, 0x01, 0x00, 0x00,                        // CDR little-endian
                                        0x01, 0x00, 0x00, 0x00,                        // stamp.sec 1
                                        0x00, 0x65, 0xCD, 0x1D,                        // stamp.nanosec 500000000
                                        0x04, 0x00, 0x00, 0x00, 'm', 'a', 'p', 0x00};  // frame_id, NUL counted
  // 16 bytes in: the doubles are 8-aligned already.
  for (double v : {1.0, -2.0, 0.5, 0.5, 0.5, 0.5, 0.5}) {
    const auto b = le_double(v);
    expected.insert(expected.end(), b.begin(), b.end());
  }
  EXPECT_EQ(encode(m), expected);
  const PoseStamped back = decode_pose_stamped(expected);
  EXPECT_EQ(back.header.stamp_ns, 1'500'000'000);
  EXPECT_EQ(back.header.frame_id, "map");
  EXPECT_EQ(back.pose.position_m, m.pose.position_m);
  EXPECT_EQ(back.pose.orientation.coeffs(), m.pose.orientation.coeffs());
}

TEST(RosMessages, PaddingBeforeADoubleFollowsTheStreamNotTheBuffer) {
  CdrWriter w;
  w.u8(7);
  w.f64(2.0);
  const auto bytes = w.take();
  ASSERT_EQ(bytes.size(), 4u + 16u);  // header, one byte, seven of padding, the double
  EXPECT_EQ(std::vector<std::uint8_t>(bytes.begin() + 5, bytes.begin() + 12), std::vector<std::uint8_t>(7, 0));
  CdrReader r(bytes);
  EXPECT_EQ(r.u8(), 7);
  EXPECT_EQ(r.f64(), 2.0);
}

TEST(RosMessages, EveryMessageReadsBackAsWritten) {
  Image image = image_of(2, 3, "rgb8", 9, std::vector<std::uint8_t>(18, 5));
  image.header.stamp_ns = -1'250'000'000;
  image.data[17] = 9;
  const Image i = decode_image(encode(image));
  EXPECT_EQ(i.header.stamp_ns, -1'250'000'000) << "times before 1970 keep nanoseconds in [0, 1e9)";
  EXPECT_EQ(i.encoding, "rgb8");
  EXPECT_EQ(i.data, image.data);
  const CompressedImage c =
      decode_compressed_image(encode(CompressedImage{{5, "d"}, "16UC1; compressedDepth rvl", {1, 2, 3}}));
  EXPECT_EQ(c.format, "16UC1; compressedDepth rvl");
  EXPECT_EQ(c.data, (std::vector<std::uint8_t>{1, 2, 3}));
  const CameraInfo info = decode_camera_info(encode(d455_info()));
  EXPECT_EQ(info.d, d455_info().d);
  EXPECT_EQ(info.k, d455_info().k);
  EXPECT_EQ(info.p, d455_info().p);
  EXPECT_TRUE(info.roi_do_rectify);
  EXPECT_EQ(info.roi_width, 7u);
}

TEST(RosMessages, HostileMessagesAreNamedErrors) {
  const CdrBytes info = encode(d455_info());
  for (std::size_t cut = 0; cut + 8 < info.size(); ++cut) {
    const std::vector<std::uint8_t> shorter(info.begin(), info.begin() + static_cast<std::ptrdiff_t>(cut));
    const ErrorCode code = error_of([&] { decode_camera_info(shorter); });
    EXPECT_TRUE(code == ErrorCode::truncated_payload || code == ErrorCode::oversized_payload ||
                code == ErrorCode::corrupt_payload)
        << "cut at " << cut << ": " << kErrorCodeNames.name(code);
  }
  CdrBytes big_endian = info;
  big_endian[1] = 0x00;
  EXPECT_EQ(error_of([&] { decode_camera_info(big_endian); }), ErrorCode::unsupported_format);
  CdrWriter huge;
  huge.i32(0);
  huge.u32(0);
  huge.u32(0xFFFFFFF0u);  // a frame_id of four gigabytes
  EXPECT_EQ(error_of([&] { decode_pose_stamped(huge.take()); }), ErrorCode::oversized_payload);
  CdrWriter no_nul;
  no_nul.i32(0);
  no_nul.u32(0);
  no_nul.u32(2);
  no_nul.u8('a');
  no_nul.u8('b');
  EXPECT_EQ(error_of([&] { decode_compressed_image(no_nul.take()); }), ErrorCode::corrupt_payload);
  const Image lying = image_of(480, 640, "16UC1", 1280, std::vector<std::uint8_t>(100));
  EXPECT_EQ(error_of([&] { decode_image(encode(lying)); }), ErrorCode::size_mismatch);
  const Image big = image_of(1, 18, "mono8", 18, std::vector<std::uint8_t>(18));
  EXPECT_EQ(error_of([&] { decode_image(encode(big), DecodeCaps{10, 16}); }), ErrorCode::oversized_payload);
  EXPECT_EQ(error_of([] { dds_topic("no_slash"); }), ErrorCode::invalid_argument);
  EXPECT_EQ(dds_topic("/camera/color/image_raw"), "rt/camera/color/image_raw");
}

// What we make of bytes the official writer wrote from this JSON.
CdrBytes official_writing(const RosType& type, const Json& message, const std::string& name) {
  const auto dir = test::temp_dir("ros2_cdr");
  const std::string in = (dir / (name + ".json")).string(), out = (dir / (name + ".cdr")).string();
  std::ofstream(in) << message.dump();
  EXPECT_EQ(test::run_node("ros2_cdr.mjs", {"encode", type.ros_name, in, out}).status, 0);
  std::ifstream file(out, std::ios::binary);
  return {std::istreambuf_iterator<char>(file), std::istreambuf_iterator<char>()};
}

Json checksum_of(const std::vector<std::uint8_t>& bytes) {
  unsigned sum = 0;
  for (std::uint8_t b : bytes) sum = (sum + b) % 65521;
  return Json::array({bytes.size(), sum});
}

Json time_of(std::int64_t sec, std::uint32_t nanosec) { return {{"sec", sec}, {"nanosec", nanosec}}; }

TEST(RosMessagesOfficial, TheOfficialReaderReadsEveryMessageWeWrite) {
  SWOOP_SKIP_WITHOUT_NPM_TOOLS();
  Image image = image_of(2, 3, "bgr8", 9, {1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 11, 12, 13, 14, 15, 16, 17, 18});
  image.header.stamp_ns = 1'700'000'000'000'000'123;
  Json i = test::official_reading(kImageType, encode(image));
  EXPECT_EQ(i["header"], (Json{{"stamp", time_of(1'700'000'000, 123)}, {"frame_id", "cam"}}));
  EXPECT_EQ(i["height"], 2);
  EXPECT_EQ(i["width"], 3);
  EXPECT_EQ(i["encoding"], "bgr8");
  EXPECT_EQ(i["is_bigendian"], 0);
  EXPECT_EQ(i["step"], 9);
  EXPECT_EQ(i["data"], checksum_of(image.data));

  Json c = test::official_reading(kCompressedImageType,
                                  encode(CompressedImage{{7, "d"}, "16UC1; compressedDepth rvl", {9, 8, 7}}));
  EXPECT_EQ(c["format"], "16UC1; compressedDepth rvl");
  EXPECT_EQ(c["data"], checksum_of({9, 8, 7}));

  const CameraInfo info = d455_info();
  Json k = test::official_reading(kCameraInfoType, encode(info));
  EXPECT_EQ(k["distortion_model"], "plumb_bob");
  EXPECT_EQ(k["d"], Json(info.d));
  EXPECT_EQ(k["k"], Json(info.k));
  EXPECT_EQ(k["p"], Json(info.p));
  EXPECT_EQ(k["binning_x"], 1);
  EXPECT_EQ(k["roi"]["width"], 7);
  EXPECT_EQ(k["roi"]["do_rectify"], true);

  PoseStamped pose{{3'000'000'001, "world"}, {{0.1, 0.2, 0.3}, Eigen::Quaterniond(0.0, 0.0, 0.0, 1.0)}};
  Json p = test::official_reading(kPoseStampedType, encode(pose));
  EXPECT_EQ(p["header"]["stamp"], time_of(3, 1));
  EXPECT_EQ(p["pose"]["position"], (Json{{"x", 0.1}, {"y", 0.2}, {"z", 0.3}}));
  EXPECT_EQ(p["pose"]["orientation"], (Json{{"x", 0.0}, {"y", 0.0}, {"z", 1.0}, {"w", 0.0}}));

  const std::vector<TransformStamped> tf{{{5, "world"}, "body", {1, 2, 3}, Eigen::Quaterniond(1, 0, 0, 0)},
                                         {{5, "body"}, "camera", {0.1, 0, -0.1}, Eigen::Quaterniond(0, 1, 0, 0)}};
  Json t = test::official_reading(kTfMessageType, encode_tf(tf));
  ASSERT_EQ(t["transforms"].size(), 2u);
  EXPECT_EQ(t["transforms"][1]["header"]["frame_id"], "body");
  EXPECT_EQ(t["transforms"][1]["child_frame_id"], "camera");
  EXPECT_EQ(t["transforms"][1]["transform"]["translation"]["x"], 0.1);
  EXPECT_EQ(t["transforms"][1]["transform"]["rotation"]["x"], 1.0);

  PointCloud cloud;
  cloud.points_m = {{1, 2, 3}, {-1, 0.5, 2}};
  cloud.colors_rgb = {{1, 0, 0}, {0, 0, 1}};
  const CdrBytes cloud_bytes = encode_point_cloud({9, "world"}, cloud);
  Json pc = test::official_reading(kPointCloud2Type, cloud_bytes);
  EXPECT_EQ(pc["height"], 1);
  EXPECT_EQ(pc["width"], 2);
  ASSERT_EQ(pc["fields"].size(), 4u);
  EXPECT_EQ(pc["fields"][3], (Json{{"name", "rgb"}, {"offset", 12}, {"datatype", 7}, {"count", 1}}));
  EXPECT_EQ(pc["point_step"], 16);
  EXPECT_EQ(pc["row_step"], 32);
  EXPECT_EQ(pc["data"][0], 32);
  EXPECT_EQ(pc["is_dense"], true);

  Detection3D d;
  d.header = {11, "world"};
  d.class_id = "bottle";
  d.score = 0.75;
  d.pose.position_m = {1.5, -0.25, 0.125};
  d.size_m = {0.07, 0.07, 0.2};
  d.id = "42";
  Json det = test::official_reading(kDetection3DArrayType, encode_detections({11, "world"}, {d}));
  ASSERT_EQ(det["detections"].size(), 1u);
  const Json& one = det["detections"][0];
  EXPECT_EQ(one["results"][0]["hypothesis"], (Json{{"class_id", "bottle"}, {"score", 0.75}}));
  EXPECT_EQ(one["results"][0]["pose"]["pose"]["position"], (Json{{"x", 1.5}, {"y", -0.25}, {"z", 0.125}}));
  EXPECT_EQ(one["results"][0]["pose"]["covariance"].size(), 36u);
  EXPECT_EQ(one["bbox"]["center"]["position"]["x"], 1.5);
  EXPECT_EQ(one["bbox"]["size"], (Json{{"x", 0.07}, {"y", 0.07}, {"z", 0.2}}));
  EXPECT_EQ(one["id"], "42");
}

TEST(RosMessagesOfficial, WeReadWhatTheOfficialWriterWrites) {
  SWOOP_SKIP_WITHOUT_NPM_TOOLS();
  const Json header{{"stamp", time_of(1'700'000'000, 999'999'999)}, {"frame_id", "camera_color_optical_frame"}};
  const Image i = decode_image(official_writing(kImageType,
                                                {{"header", header},
                                                 {"height", 1},
                                                 {"width", 2},
                                                 {"encoding", "16UC1"},
                                                 {"is_bigendian", 0},
                                                 {"step", 4},
                                                 {"data", {1, 0, 255, 255}}},
                                                "image_in"));
  EXPECT_EQ(i.header.stamp_ns, 1'700'000'000'999'999'999);
  EXPECT_EQ(i.header.frame_id, "camera_color_optical_frame");
  EXPECT_EQ(i.encoding, "16UC1");
  EXPECT_EQ(i.data, (std::vector<std::uint8_t>{1, 0, 255, 255}));
  const CompressedImage c = decode_compressed_image(official_writing(
      kCompressedImageType, {{"header", header}, {"format", "jpeg"}, {"data", {255, 216, 255}}}, "compressed_in"));
  EXPECT_EQ(c.format, "jpeg");
  EXPECT_EQ(c.data.size(), 3u);
  const CameraInfo info = decode_camera_info(official_writing(
      kCameraInfoType,
      {{"header", header},
       {"height", 480},
       {"width", 640},
       {"distortion_model", "plumb_bob"},
       {"d", {0.1, 0.2, 0.0, 0.0, 0.3}},
       {"k", {390, 0, 321, 0, 391, 241, 0, 0, 1}},
       {"r", {1, 0, 0, 0, 1, 0, 0, 0, 1}},
       {"p", {390, 0, 321, 0, 0, 391, 241, 0, 0, 0, 1, 0}},
       {"binning_x", 0},
       {"binning_y", 0},
       {"roi", {{"x_offset", 0}, {"y_offset", 0}, {"height", 0}, {"width", 0}, {"do_rectify", false}}}},
      "camera_info_in"));
  EXPECT_EQ(info.width, 640u);
  EXPECT_EQ(info.d, (std::vector<double>{0.1, 0.2, 0.0, 0.0, 0.3}));
  EXPECT_EQ(info.k[2], 321.0);
  EXPECT_EQ(info.p[6], 241.0);
  const PoseStamped p =
      decode_pose_stamped(official_writing(kPoseStampedType,
                                           {{"header", header},
                                            {"pose",
                                             {{"position", {{"x", 1.0}, {"y", 2.0}, {"z", 3.0}}},
                                              {"orientation", {{"x", 0.0}, {"y", 0.0}, {"z", 0.0}, {"w", 1.0}}}}}},
                                           "pose_in"));
  EXPECT_EQ(p.pose.position_m, Eigen::Vector3d(1, 2, 3));
  EXPECT_EQ(p.pose.orientation.w(), 1.0);
}

}  // namespace
}  // namespace swoop::ros2
