#include "gcasp/io/png_writer.h"

#include <random>

#include <gtest/gtest.h>
#include <opencv2/core.hpp>
#include <opencv2/imgcodecs.hpp>

namespace gcasp {
namespace {

namespace fs = std::filesystem;

cv::Mat RandomImage(int type, int rows, int cols, uint64_t seed) {
  cv::Mat image(rows, cols, type);
  cv::RNG rng(seed);
  rng.fill(image, cv::RNG::UNIFORM, 0, CV_MAT_DEPTH(type) == CV_16U ? 65536 : 256);
  return image;
}

cv::Mat Decode(const std::vector<uint8_t>& png) { return cv::imdecode(png, cv::IMREAD_UNCHANGED); }

// Where a level-0 (stored) file's first filtered row begins: after the IDAT
// type, the zlib header (2 bytes) and the stored block's header (5 bytes);
// 0 when there is no IDAT chunk.
size_t StoredRowOffset(const std::vector<uint8_t>& png) {
  const auto idat = std::search(png.begin(), png.end(), std::begin("IDAT"), std::begin("IDAT") + 4);
  return idat == png.end() ? 0 : static_cast<size_t>(idat - png.begin()) + 4 + 2 + 5;
}

bool SamePixels(const cv::Mat& a, const cv::Mat& b) {
  return a.type() == b.type() && a.size() == b.size() && cv::norm(a, b, cv::NORM_INF) == 0.0;
}

// Every supported type, an odd size (rows not a multiple of anything), and
// random content (every byte value, the Sub filter's wrap-around included):
// OpenCV's libpng decoder gives back the same pixels, channels in BGR order.
TEST(PngWriterTest, OpenCvDecodesEverySupportedTypeToTheSamePixels) {
  for (const int type : {CV_8UC1, CV_8UC3, CV_8UC4, CV_16UC1, CV_16UC3, CV_16UC4}) {
    const cv::Mat image = RandomImage(type, 23, 37, 7 + type);
    const cv::Mat decoded = Decode(EncodePng(image));
    EXPECT_TRUE(SamePixels(image, decoded)) << "type " << cv::typeToString(type);
  }
}

TEST(PngWriterTest, EveryStrategyDecodesToTheSamePixels) {
  const cv::Mat image = RandomImage(CV_8UC3, 31, 45, 5);
  for (const PngStrategy strategy : {PngStrategy::kRunLength, PngStrategy::kHuffmanOnly, PngStrategy::kDefault}) {
    EXPECT_TRUE(SamePixels(image, Decode(EncodePng(image, {.strategy = strategy})))) << static_cast<int>(strategy);
  }
  // Flat regions: run-length finds the repeats that Huffman-only cannot
  // (which needs at least a bit per byte: 256 x 257 bits = 8 KB here).
  const cv::Mat flat(256, 256, CV_8UC1, cv::Scalar(7));
  const size_t run_length = EncodePng(flat, {.strategy = PngStrategy::kRunLength}).size();
  const size_t huffman_only = EncodePng(flat, {.strategy = PngStrategy::kHuffmanOnly}).size();
  EXPECT_GT(huffman_only, 8000u);
  EXPECT_LT(run_length, huffman_only / 10);
}

TEST(PngWriterTest, ChannelOrderIsRgbInTheFile) {
  // A pure blue pixel in OpenCV's BGR: PNG stores it as RGB (0, 0, 255), so
  // a decoder that returns RGB sees blue last; OpenCV gives BGR back.
  cv::Mat bgr(1, 1, CV_8UC3, cv::Scalar(255, 0, 0));
  const std::vector<uint8_t> png = EncodePng(bgr, {.compression_level = 0});
  // Level 0 stores the filtered row: after the zlib header and the stored
  // block's 5-byte header come the filter byte and R, G, B.
  const size_t row = StoredRowOffset(png);
  ASSERT_NE(row, 0u);
  ASSERT_LT(row + 3, png.size());
  EXPECT_EQ(png[row], 1);  // Sub
  EXPECT_EQ(png[row + 1], 0);
  EXPECT_EQ(png[row + 2], 0);
  EXPECT_EQ(png[row + 3], 255);
  EXPECT_TRUE(SamePixels(bgr, Decode(png)));
  // The same pixel given in RGB order is the same file.
  const cv::Mat rgb(1, 1, CV_8UC3, cv::Scalar(0, 0, 255));
  EXPECT_EQ(EncodePng(rgb, {.compression_level = 0, .rgb_order = true}), png);
}

TEST(PngWriterTest, SixteenBitSamplesAreBigEndian) {
  cv::Mat depth(1, 2, CV_16UC1);
  depth.at<uint16_t>(0, 0) = 0x1234;
  depth.at<uint16_t>(0, 1) = 0x1235;
  const std::vector<uint8_t> png = EncodePng(depth, {.compression_level = 0});
  const size_t row = StoredRowOffset(png);
  ASSERT_NE(row, 0u);
  EXPECT_EQ(png[row + 1], 0x12);
  EXPECT_EQ(png[row + 2], 0x34);
  EXPECT_EQ(png[row + 3], 0x00);  // Sub: 0x12 - 0x12
  EXPECT_EQ(png[row + 4], 0x01);  // 0x35 - 0x34
  EXPECT_TRUE(SamePixels(depth, Decode(png)));
}

TEST(PngWriterTest, EveryCompressionLevelDecodesAndHigherLevelsAreNotLarger) {
  // A smooth 16-bit ramp with noise, like a depth image.
  cv::Mat depth(120, 160, CV_16UC1);
  std::mt19937 rng(3);
  for (int v = 0; v < depth.rows; ++v)
    for (int u = 0; u < depth.cols; ++u) depth.at<uint16_t>(v, u) = static_cast<uint16_t>(800 + 2 * v + u + rng() % 3);
  size_t stored = 0, fastest = 0, smallest = 0;
  for (int level = 0; level <= 9; ++level) {
    const std::vector<uint8_t> png = EncodePng(depth, {.compression_level = level});
    EXPECT_TRUE(SamePixels(depth, Decode(png))) << "level " << level;
    if (level == 0) stored = png.size();
    if (level == 1) fastest = png.size();
    if (level == 9) smallest = png.size();
  }
  EXPECT_GT(stored, 2u * 160 * 120);
  EXPECT_LT(fastest, stored / 2);
  EXPECT_LE(smallest, fastest);
}

TEST(PngWriterTest, WritesAtomicallyAndReadsBack) {
  const fs::path dir = fs::temp_directory_path() / "gcasp_png_writer_test";
  fs::remove_all(dir);
  const cv::Mat image = RandomImage(CV_8UC3, 48, 64, 11);
  WritePngAtomically(dir / "sub" / "frame_color.png", image);
  EXPECT_TRUE(SamePixels(image, cv::imread((dir / "sub" / "frame_color.png").string(), cv::IMREAD_UNCHANGED)));
  int files = 0;
  for (const auto& entry : fs::directory_iterator(dir / "sub")) files += entry.is_regular_file();
  EXPECT_EQ(files, 1);  // no temporary left behind
  fs::remove_all(dir);
}

TEST(PngWriterTest, RejectsWhatPngCannotHoldWithAClearMessage) {
  auto message = [](const cv::Mat& image, PngOptions options = {}) {
    try {
      EncodePng(image, options);
    } catch (const std::invalid_argument& e) {
      return std::string(e.what());
    }
    return std::string("no exception");
  };
  EXPECT_EQ(message(cv::Mat()), "EncodePng: empty image");
  EXPECT_EQ(message(cv::Mat(2, 2, CV_32FC1, cv::Scalar(0))), "EncodePng: channels must be 8-bit or 16-bit unsigned");
  EXPECT_EQ(message(cv::Mat(2, 2, CV_8UC2, cv::Scalar(0))), "EncodePng: 2 channels (1, 3 or 4 are supported)");
  EXPECT_EQ(message(cv::Mat(2, 2, CV_8UC1, cv::Scalar(0)), {.compression_level = 10}),
            "PngOptions.compression_level must be in [0, 9], got 10");
}

}  // namespace
}  // namespace gcasp
