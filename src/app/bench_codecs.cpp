// `swoop bench --codecs`: size and speed of each depth codec (and of JPEG
// colour) on the real frames, in one run, against what the original system
// ran (OpenCV's imencode, PNG level 2); picks the default depth codec.

#include <fstream>
#include <functional>
#include <iomanip>
#include <iostream>
#include <opencv2/imgcodecs.hpp>

#include "app/bench_support.h"
#include "codec/color_codec.h"
#include "codec/compressed_depth.h"
#include "codec/depth_codec.h"
#include "core/error.h"
#include "io/real_data.h"

namespace swoop::app {

namespace {

struct CodecRow {
  explicit CodecRow(std::string label) : name(std::move(label)) {}
  std::string name;
  std::size_t raw_bytes = 0, encoded_bytes = 0;
  std::vector<double> encode_ms, decode_ms;
  std::vector<double> frame_encode_ms;  // the median of each frame
  double ratio() const {
    return encoded_bytes ? static_cast<double>(raw_bytes) / static_cast<double>(encoded_bytes) : 0.0;
  }
};

// One codec on one frame: what to time, and the row it adds to.
struct Trial {
  CodecRow* row;
  std::size_t raw_bytes;
  std::function<std::vector<std::uint8_t>()> encode;
  std::function<std::size_t(const std::vector<std::uint8_t>&)> decode;
};

// The codecs take turns, run by run, so that the machine's slow moments fall on all of them alike.
void measure_in_turns(std::vector<Trial>& trials, int repeat) {
  std::vector<std::vector<std::uint8_t>> payloads;
  for (Trial& t : trials) {
    payloads.push_back(t.encode());  // doubles as the warm-up
    t.row->raw_bytes += t.raw_bytes;
    t.row->encoded_bytes += payloads.back().size();
    g_bench_sink = g_bench_sink + t.decode(payloads.back());
  }
  std::vector<std::vector<double>> encode_ms(trials.size());
  for (int r = 0; r < repeat; ++r) {
    for (std::size_t i = 0; i < trials.size(); ++i) {
      encode_ms[i].push_back(time_ms([&] { return trials[i].encode().size(); }));
      trials[i].row->decode_ms.push_back(time_ms([&] { return trials[i].decode(payloads[i]); }));
    }
  }
  for (std::size_t i = 0; i < trials.size(); ++i) {
    append(trials[i].row->encode_ms, encode_ms[i]);
    trials[i].row->frame_encode_ms.push_back(median(encode_ms[i]));
  }
}

}  // namespace

void run_codec_bench(const std::string& data_dir, int repeat, const std::string& json_path) {
  const auto frames = real_rgbd_frames(data_dir);
  if (frames.empty()) throw Error(ErrorCode::file_not_found, data_dir + ": no RGB-D frames found");
  // The three codecs (rvl_zstd at its default, zstd's fastest level), then rvl_zstd at
  // levels that search for matches: what that search buys on RVL bytes.
  struct DepthVariant {
    const char* label;
    DepthCodec codec;
    int zstd_level;  // rvl_zstd only
  };
  const DepthVariant variants[] = {{"png level 2 (libpng)", DepthCodec::png, kZstdFastestLevel},
                                   {"rvl", DepthCodec::rvl, kZstdFastestLevel},
                                   {"rvl_zstd", DepthCodec::rvl_zstd, kZstdFastestLevel},
                                   {"rvl_zstd level 1", DepthCodec::rvl_zstd, 1},
                                   {"rvl_zstd level -5", DepthCodec::rvl_zstd, -5}};
  std::vector<CodecRow> depth_rows;
  for (const DepthVariant& v : variants) depth_rows.emplace_back(v.label);
  CodecRow original("png 2, OpenCV (original)");
  // What realsense-ros users stream today: image_transport's compressedDepth at its publisher's defaults.
  struct RosVariant {
    CodecRow row;
    CompressedDepthCodec codec;
  };
  std::vector<RosVariant> ros{{CodecRow("compressedDepth png 9 (ROS)"), CompressedDepthCodec::png},
                              {CodecRow("compressedDepth rvl (ROS)"), CompressedDepthCodec::rvl}};
  CodecRow jpeg("jpeg q95 (colour)");
  for (const RealFrameFiles& files : frames) {
    const RealFrame frame = load_real_frame(files);
    std::vector<Trial> trials{{&original, frame.depth.total() * 2,
                               [&frame] {
                                 std::vector<std::uint8_t> out;
                                 cv::imencode(".png", frame.depth, out, {cv::IMWRITE_PNG_COMPRESSION, 2});
                                 return out;
                               },
                               [](const auto& p) { return cv::imdecode(p, cv::IMREAD_ANYDEPTH).total(); }}};
    for (std::size_t c = 0; c < depth_rows.size(); ++c) {
      DepthCodecOptions options;
      options.zstd_level = variants[c].zstd_level;
      const DepthCodec codec = variants[c].codec;
      trials.push_back({&depth_rows[c], frame.depth.total() * 2,
                        [&frame, codec, options] { return encode_depth(frame.depth, codec, options); },
                        [codec](const auto& p) { return decode_depth(p, codec).total(); }});
    }
    for (RosVariant& r : ros) {
      const CompressedDepthOptions options{.codec = r.codec};
      const std::string format = encode_compressed_depth(frame.depth, options).format;
      trials.push_back({&r.row, frame.depth.total() * 2,
                        [&frame, options] { return encode_compressed_depth(frame.depth, options).data; },
                        [format](const auto& p) { return decode_compressed_depth(format, p).total(); }});
    }
    if (!frame.color_bgr.empty()) {
      trials.push_back({&jpeg, frame.color_bgr.total() * 3, [&frame] { return encode_color_jpeg(frame.color_bgr); },
                        [](const auto& p) { return decode_color(p).total(); }});
    }
    measure_in_turns(trials, repeat);
  }
  std::vector<CodecRow> rows{original};
  rows.insert(rows.end(), depth_rows.begin(), depth_rows.end());
  for (const RosVariant& r : ros) rows.push_back(r.row);
  rows.push_back(jpeg);
  std::cout << "swoop bench --codecs: " << frames.size() << " real frame(s) from " << data_dir << ", " << repeat
            << " runs each, medians\n"
            << std::left << std::setw(26) << "codec" << std::right << std::setw(8) << "ratio" << std::setw(13)
            << "encode ms" << std::setw(13) << "decode ms" << std::setw(24) << "encode vs the original\n";
  const double png_encode = median(original.encode_ms);
  nlohmann::json table = nlohmann::json::array();
  for (const CodecRow& r : rows) {
    const double speedup = png_encode / std::max(median(r.encode_ms), 1e-9);
    std::cout << std::left << std::setw(26) << r.name << std::right << std::fixed << std::setprecision(2)
              << std::setw(8) << r.ratio() << std::setprecision(3) << std::setw(13) << median(r.encode_ms)
              << std::setw(13) << median(r.decode_ms) << std::setprecision(1) << std::setw(20) << speedup << "x\n";
    table.push_back({{"codec", r.name},
                     {"ratio", r.ratio()},
                     {"encode_median_ms", median(r.encode_ms)},
                     {"decode_median_ms", median(r.decode_ms)},
                     {"encode_speedup_vs_png2", speedup}});
  }
  // The default must compress at least as well as the original's PNG level 2 and encode at least 10x faster.
  const CodecRow& candidate = depth_rows[2];
  const bool qualifies = candidate.ratio() >= original.ratio() && png_encode >= 10 * median(candidate.encode_ms);
  std::vector<double> frame_speedups;
  for (std::size_t f = 0; f < candidate.frame_encode_ms.size(); ++f) {
    frame_speedups.push_back(original.frame_encode_ms[f] / std::max(candidate.frame_encode_ms[f], 1e-9));
  }
  const auto [slowest, fastest] = std::minmax_element(frame_speedups.begin(), frame_speedups.end());
  std::cout << "default depth codec rvl_zstd " << (qualifies ? "meets" : "MISSES")
            << " the rule (ratio >= the original's png level 2, encode >= 10x faster); frame by frame it encodes "
            << std::setprecision(1) << *slowest << "x to " << *fastest << "x faster than the original\n";
  if (!json_path.empty()) {
    std::ofstream out(json_path);
    out << nlohmann::json{{"data_dir", data_dir},
                          {"repeat", repeat},
                          {"codecs", table},
                          {"default_qualifies", qualifies},
                          {"default_frame_speedups_vs_png2", frame_speedups}}
               .dump(2)
        << "\n";
    if (!out) throw Error(ErrorCode::unreadable_file, json_path + ": cannot write");
  }
}

}  // namespace swoop::app
