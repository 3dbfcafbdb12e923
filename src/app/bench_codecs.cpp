// `swoop bench --codecs`: size and speed of each depth codec (and of JPEG
// colour) on the real frames, in one run; picks the default depth codec.

#include <fstream>
#include <iomanip>
#include <iostream>

#include "app/bench_support.h"
#include "codec/color_codec.h"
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
  double ratio() const {
    return encoded_bytes ? static_cast<double>(raw_bytes) / static_cast<double>(encoded_bytes) : 0.0;
  }
};

template <class Encode, class Decode>
void measure(CodecRow& row, std::size_t raw_bytes, int repeat, Encode&& encode, Decode&& decode) {
  const std::vector<std::uint8_t> payload = encode();
  row.raw_bytes += raw_bytes;
  row.encoded_bytes += payload.size();
  append(row.encode_ms, runs(repeat, [&] { return encode().size(); }));
  append(row.decode_ms, runs(repeat, [&] { return decode(payload).total(); }));
}

}  // namespace

void run_codec_bench(const std::string& data_dir, int repeat, const std::string& json_path) {
  const auto frames = real_rgbd_frames(data_dir);
  if (frames.empty()) throw Error(ErrorCode::file_not_found, data_dir + ": no RGB-D frames found");
  // The three codecs, then rvl_zstd at zstd's fast levels: what trading ratio for speed would buy.
  std::vector<CodecRow> depth_rows = {CodecRow("png level 2"), CodecRow("rvl"), CodecRow("rvl_zstd"),
                                      CodecRow("rvl_zstd level -1"), CodecRow("rvl_zstd level -5")};
  const DepthCodec codecs[] = {DepthCodec::png, DepthCodec::rvl, DepthCodec::rvl_zstd, DepthCodec::rvl_zstd,
                               DepthCodec::rvl_zstd};
  const int zstd_levels[] = {1, 1, 1, -1, -5};
  CodecRow jpeg("jpeg q95 (colour)");
  for (const RealFrameFiles& files : frames) {
    const RealFrame frame = load_real_frame(files);
    for (std::size_t c = 0; c < depth_rows.size(); ++c) {
      DepthCodecOptions options;
      options.zstd_level = zstd_levels[c];
      measure(
          depth_rows[c], frame.depth.total() * 2, repeat,
          [&] { return encode_depth(frame.depth, codecs[c], options); },
          [&](const auto& p) { return decode_depth(p, codecs[c]); });
    }
    if (!frame.color_bgr.empty()) {
      measure(
          jpeg, frame.color_bgr.total() * 3, repeat, [&] { return encode_color_jpeg(frame.color_bgr); },
          [&](const auto& p) { return decode_color(p); });
    }
  }
  std::vector<CodecRow> rows = depth_rows;
  rows.push_back(jpeg);
  std::cout << "swoop bench --codecs: " << frames.size() << " real frame(s) from " << data_dir << ", " << repeat
            << " runs each, medians\n"
            << std::left << std::setw(20) << "codec" << std::right << std::setw(8) << "ratio" << std::setw(13)
            << "encode ms" << std::setw(13) << "decode ms" << std::setw(24) << "encode vs png level 2\n";
  const double png_encode = median(depth_rows[0].encode_ms);
  nlohmann::json table = nlohmann::json::array();
  for (const CodecRow& r : rows) {
    const double speedup = png_encode / std::max(median(r.encode_ms), 1e-9);
    std::cout << std::left << std::setw(20) << r.name << std::right << std::fixed << std::setprecision(2)
              << std::setw(8) << r.ratio() << std::setprecision(3) << std::setw(13) << median(r.encode_ms)
              << std::setw(13) << median(r.decode_ms) << std::setprecision(1) << std::setw(20) << speedup << "x\n";
    table.push_back({{"codec", r.name},
                     {"ratio", r.ratio()},
                     {"encode_median_ms", median(r.encode_ms)},
                     {"decode_median_ms", median(r.decode_ms)},
                     {"encode_speedup_vs_png2", speedup}});
  }
  // The default must compress at least as well as PNG level 2 and encode at least 10x faster.
  const CodecRow& candidate = depth_rows[2];
  const bool qualifies = candidate.ratio() >= depth_rows[0].ratio() && png_encode >= 10 * median(candidate.encode_ms);
  std::cout << "default depth codec rvl_zstd " << (qualifies ? "meets" : "MISSES")
            << " the rule (ratio >= png level 2, encode >= 10x faster)\n";
  if (!json_path.empty()) {
    std::ofstream out(json_path);
    out << nlohmann::json{{"data_dir", data_dir},
                          {"repeat", repeat},
                          {"codecs", table},
                          {"default_qualifies", qualifies}}
               .dump(2)
        << "\n";
    if (!out) throw Error(ErrorCode::unreadable_file, json_path + ": cannot write");
  }
}

}  // namespace swoop::app
