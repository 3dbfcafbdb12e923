// PNG and JPEG through libpng and libjpeg-turbo directly, and image files
// (PNG, JPEG, TIFF) without OpenCV's imgcodecs: the same pixels as OpenCV's
// imdecode / imread on every image of ../shared/data and on made-up ones, the
// same JPEG bytes as its imencode, damaged data refused by name.

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include "codec/jpeg_codec.h"
#include "codec/png_codec.h"
#include "io/image_io.h"
#include "sim/synthetic_scene.h"
#include "support/test_data.h"

namespace swoop {
namespace {

namespace fs = std::filesystem;

bool identical(const cv::Mat& a, const cv::Mat& b) {
  if (a.size() != b.size() || a.type() != b.type()) return false;
  return a.empty() || cv::countNonZero(a.reshape(1) != b.reshape(1)) == 0;
}

std::vector<std::uint8_t> file_bytes(const fs::path& path) {
  std::ifstream in(path, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

std::vector<fs::path> data_images(const std::string& extension) {
  std::vector<fs::path> found;
  for (const auto& entry : fs::recursive_directory_iterator(test::data_dir())) {
    if (entry.path().extension() == extension) found.push_back(entry.path());
  }
  return found;
}

constexpr int kGreyAnyDepth = cv::IMREAD_GRAYSCALE | cv::IMREAD_ANYDEPTH;

TEST(Png, EveryDataImageDecodesToOpenCvsPixels) {
  SWOOP_SKIP_WITHOUT_DATA();
  const auto pngs = data_images(".png");
  ASSERT_FALSE(pngs.empty());
  for (const fs::path& path : pngs) {
    const auto bytes = file_bytes(path);
    EXPECT_TRUE(identical(decode_png(bytes, PngPixels::bgr8), cv::imread(path.string(), cv::IMREAD_COLOR))) << path;
    EXPECT_TRUE(identical(decode_png(bytes, PngPixels::grey_any_depth), cv::imread(path.string(), kGreyAnyDepth)))
        << path;
    EXPECT_TRUE(identical(read_color_image(path.string()), cv::imread(path.string(), cv::IMREAD_COLOR))) << path;
  }
}

TEST(Png, EncodedImagesDecodeBitExactHereAndInOpenCv) {
  const SyntheticFrame& f = render_bottle_scene();
  cv::Mat bgra, grey;
  cv::cvtColor(f.color_bgr, bgra, cv::COLOR_BGR2BGRA);
  cv::cvtColor(f.color_bgr, grey, cv::COLOR_BGR2GRAY);
  for (const cv::Mat& image : {f.color_bgr, bgra, grey, f.depth}) {
    for (int level : {0, 1, 2, 9}) {
      const auto png = encode_png(image, level);
      const cv::Mat theirs = cv::imdecode(png, cv::IMREAD_UNCHANGED);
      EXPECT_TRUE(identical(theirs, image)) << image.type() << " at level " << level;
      if (image.channels() != 4) {
        const PngPixels pixels = image.channels() == 3 ? PngPixels::bgr8 : PngPixels::grey_any_depth;
        EXPECT_TRUE(identical(decode_png(png, pixels), image)) << image.type() << " at level " << level;
      }
    }
  }
  // The same filter and level as OpenCV: sizes within 1 % of its encoder's.
  std::vector<std::uint8_t> opencv;
  cv::imencode(".png", f.depth, opencv, {cv::IMWRITE_PNG_COMPRESSION, 2});
  EXPECT_NEAR(static_cast<double>(encode_png(f.depth, 2).size()), static_cast<double>(opencv.size()),
              0.01 * static_cast<double>(opencv.size()));
}

TEST(Png, ColourAndPalettePngsTurnGreyAsInOpenCv) {
  const SyntheticFrame& f = render_bottle_scene();
  std::vector<std::uint8_t> colour;
  cv::imencode(".png", f.color_bgr, colour);
  EXPECT_TRUE(identical(decode_png(colour, PngPixels::grey_any_depth), cv::imdecode(colour, kGreyAnyDepth)));
  cv::Mat sixteen;
  f.color_bgr.convertTo(sixteen, CV_16U, 257.0);
  std::vector<std::uint8_t> wide;
  cv::imencode(".png", sixteen, wide);
  EXPECT_TRUE(identical(decode_png(wide, PngPixels::bgr8), cv::imdecode(wide, cv::IMREAD_COLOR)));
}

TEST(Png, DamagedPayloadsAreNamedErrors) {
  const auto png = encode_png(render_bottle_scene().depth, 2);
  for (double kept : {0.5, 0.9, 0.99}) {
    const std::vector<std::uint8_t> cut(png.begin(),
                                        png.begin() + static_cast<long>(kept * static_cast<double>(png.size())));
    EXPECT_EQ(test::error_code_of([&] { decode_png(cut, PngPixels::grey_any_depth); }), ErrorCode::truncated_payload)
        << kept;
  }
  auto flipped = png;
  flipped[png.size() / 2] ^= 0xFF;  // inside the image data: a CRC or zlib error
  EXPECT_EQ(test::error_code_of([&] { decode_png(flipped, PngPixels::grey_any_depth); }), ErrorCode::corrupt_payload);
  const std::vector<std::uint8_t> not_png{'G', 'I', 'F', '8', '9', 'a', 0, 0, 0, 0};
  EXPECT_EQ(test::error_code_of([&] { decode_png(not_png, PngPixels::bgr8); }), ErrorCode::corrupt_payload);
  EXPECT_EQ(test::error_code_of([&] { encode_png(cv::Mat(4, 4, CV_32FC1), 2); }), ErrorCode::invalid_argument);
  EXPECT_EQ(test::error_code_of([&] { encode_png(cv::Mat(4, 4, CV_8UC1), 10); }), ErrorCode::invalid_argument);
}

TEST(Jpeg, EncodesOpenCvsBytes) {
  std::vector<cv::Mat> images{render_bottle_scene().color_bgr};
  if (test::have_data()) {
    for (const fs::path& path : data_images(".png")) {
      const cv::Mat colour = cv::imread(path.string(), cv::IMREAD_UNCHANGED);
      if (colour.type() == CV_8UC3) images.push_back(colour);
    }
  }
  for (const cv::Mat& image : images) {
    for (int quality : {95, 50, 100}) {
      std::vector<std::uint8_t> opencv;
      cv::imencode(".jpg", image, opencv, {cv::IMWRITE_JPEG_QUALITY, quality});
      EXPECT_EQ(encode_jpeg_bgr(image, quality), opencv) << image.size() << " at quality " << quality;
    }
  }
  EXPECT_EQ(test::error_code_of([&] { encode_jpeg_bgr(cv::Mat(4, 4, CV_8UC1), 95); }), ErrorCode::invalid_argument);
  EXPECT_EQ(test::error_code_of([&] { encode_jpeg_bgr(images.front(), 0); }), ErrorCode::invalid_argument);
}

TEST(ImageFiles, TiffFramesReadAsOpenCvReadsThem) {
  SWOOP_SKIP_WITHOUT_DATA();
  const auto tiffs = data_images(".tiff");
  ASSERT_FALSE(tiffs.empty());
  for (const fs::path& path : tiffs) {
    const cv::Mat theirs = cv::imread(path.string(), cv::IMREAD_UNCHANGED);
    if (theirs.type() == CV_16UC1) {
      EXPECT_TRUE(identical(read_depth_image(path.string()), theirs)) << path;
    } else {
      EXPECT_TRUE(identical(read_color_image(path.string()), cv::imread(path.string(), cv::IMREAD_COLOR))) << path;
    }
  }
}

TEST(ImageFiles, WrittenPngsAndJpegsAreOpenCvReadable) {
  const fs::path dir = test::temp_dir("image_files");
  const SyntheticFrame& f = render_bottle_scene();
  write_image((dir / "colour.png").string(), f.color_bgr);
  write_image((dir / "depth.png").string(), f.depth);
  write_image((dir / "colour.jpg").string(), f.color_bgr);
  EXPECT_TRUE(identical(cv::imread((dir / "colour.png").string(), cv::IMREAD_UNCHANGED), f.color_bgr));
  EXPECT_TRUE(identical(cv::imread((dir / "depth.png").string(), cv::IMREAD_UNCHANGED), f.depth));
  EXPECT_TRUE(identical(read_color_image((dir / "colour.jpg").string()),
                        cv::imread((dir / "colour.jpg").string(), cv::IMREAD_COLOR)));
  EXPECT_EQ(test::error_code_of([&] { write_image((dir / "x.bmp").string(), f.color_bgr); }),
            ErrorCode::unsupported_format);
}

}  // namespace
}  // namespace swoop
