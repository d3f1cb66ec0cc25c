#include "gcasp/io/png_writer.h"

#include <algorithm>
#include <cmath>
#include <random>

#include <gtest/gtest.h>
#include <opencv2/core.hpp>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>
#include <zlib.h>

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

// The zlib stream in a file's (single) IDAT chunk.
std::vector<uint8_t> IdatStream(const std::vector<uint8_t>& png) {
  const auto idat = std::search(png.begin(), png.end(), std::begin("IDAT"), std::begin("IDAT") + 4);
  if (idat == png.end()) return {};
  const size_t at = static_cast<size_t>(idat - png.begin());
  const size_t size = static_cast<size_t>(png[at - 4]) << 24 | static_cast<size_t>(png[at - 3]) << 16 |
                      static_cast<size_t>(png[at - 2]) << 8 | png[at - 1];
  return std::vector<uint8_t>(png.begin() + static_cast<std::ptrdiff_t>(at + 4),
                              png.begin() + static_cast<std::ptrdiff_t>(at + 4 + size));
}

// zlib's inflate of a whole stream, its Adler-32 checked: whether it ends
// cleanly, and the bytes.
bool Inflate(const std::vector<uint8_t>& stream, std::vector<uint8_t>* out) {
  z_stream z{};
  if (inflateInit(&z) != Z_OK) return false;
  out->assign(4 << 20, 0);
  z.next_in = const_cast<Bytef*>(stream.data());
  z.avail_in = static_cast<uInt>(stream.size());
  z.next_out = out->data();
  z.avail_out = static_cast<uInt>(out->size());
  const int status = inflate(&z, Z_FINISH);
  out->resize(z.total_out);
  inflateEnd(&z);
  return status == Z_STREAM_END && z.avail_in == 0;
}

// An 8-bit grey image whose Sub-filtered bytes are `filtered`, row by row
// (each row's first byte as it is, then the differences).
cv::Mat ImageWithFilteredBytes(const std::vector<uint8_t>& filtered, int cols) {
  const int rows = static_cast<int>(filtered.size()) / cols;
  cv::Mat image(rows, cols, CV_8UC1);
  for (int y = 0; y < rows; ++y) {
    uint8_t* row = image.ptr<uint8_t>(y);
    for (int x = 0; x < cols; ++x) row[x] = static_cast<uint8_t>((x > 0 ? row[x - 1] : 0) + filtered[y * cols + x]);
  }
  return image;
}

// Huffman-only is gcasp's own literal coder (dynamic blocks of 64 KiB):
// zlib's inflate accepts the stream (checksum included) and gives back the
// filtered rows; across several blocks, for a single byte value (a code of
// two symbols: the byte and the block's end), and for byte frequencies
// that grow like the Fibonacci numbers, whose Huffman code would be 24 bits
// deep, over deflate's limit of 15.
TEST(PngWriterTest, HuffmanOnlyStreamsInflateWithZlib) {
  std::vector<std::vector<uint8_t>> cases;
  {
    std::vector<uint8_t> noise(300 * 1000);
    std::mt19937 rng(3);
    std::normal_distribution<double> normal(0.0, 6.0);
    for (uint8_t& b : noise) b = static_cast<uint8_t>(static_cast<int>(std::lround(normal(rng))));
    cases.push_back(noise);  // 5 blocks
  }
  cases.push_back(std::vector<uint8_t>(4000, 9));
  {
    std::vector<uint8_t> fibonacci;
    uint64_t a = 1, b = 1;
    for (int symbol = 0; symbol < 25; ++symbol) {
      fibonacci.insert(fibonacci.end(), a, static_cast<uint8_t>(symbol));
      const uint64_t next = a + b;
      a = b, b = next;
    }
    fibonacci.resize(fibonacci.size() / 100 * 100);
    std::shuffle(fibonacci.begin(), fibonacci.end(), std::mt19937(4));
    cases.push_back(fibonacci);  // ~200k bytes, 4 blocks
  }
  for (size_t c = 0; c < cases.size(); ++c) {
    const cv::Mat image = ImageWithFilteredBytes(cases[c], 100);
    const std::vector<uint8_t> png = EncodePng(image, {.strategy = PngStrategy::kHuffmanOnly});
    std::vector<uint8_t> inflated;
    ASSERT_TRUE(Inflate(IdatStream(png), &inflated)) << "case " << c;
    ASSERT_EQ(inflated.size(), image.total() + image.rows) << "case " << c;
    for (int y = 0; y < image.rows; ++y) {
      ASSERT_EQ(inflated[y * 101], 1) << "case " << c << ", row " << y;  // Sub
      ASSERT_TRUE(std::equal(cases[c].begin() + y * 100 + 1, cases[c].begin() + (y + 1) * 100,
                             inflated.begin() + y * 101 + 2))
          << "case " << c << ", row " << y;
    }
    EXPECT_TRUE(SamePixels(image, Decode(png))) << "case " << c;
  }
  // On noise the code comes within 2 % of the bytes' entropy (the blocks'
  // own histograms: a bound no literal coder can beat).
  std::vector<uint8_t> filtered;
  ASSERT_TRUE(Inflate(IdatStream(EncodePng(ImageWithFilteredBytes(cases[0], 100), {.compression_level = 0})), &filtered));
  double entropy_bits = 0.0;
  for (size_t begin = 0; begin < filtered.size(); begin += 65536) {
    const size_t end = std::min(filtered.size(), begin + 65536);
    std::vector<double> count(256, 0.0);
    for (size_t i = begin; i < end; ++i) ++count[filtered[i]];
    for (double n : count) {
      if (n > 0) entropy_bits -= n * std::log2(n / static_cast<double>(end - begin));
    }
  }
  const size_t coded = IdatStream(EncodePng(ImageWithFilteredBytes(cases[0], 100), {.strategy = PngStrategy::kHuffmanOnly})).size();
  EXPECT_LT(coded, entropy_bits / 8 * 1.02);
  EXPECT_GT(coded, entropy_bits / 8);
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

// zlib's own Z_RLE stream of `data` (level 1), for comparing sizes.
std::vector<uint8_t> ZlibRunLength(const std::vector<uint8_t>& data) {
  z_stream z{};
  EXPECT_EQ(deflateInit2(&z, 1, Z_DEFLATED, 15, 8, Z_RLE), Z_OK);
  std::vector<uint8_t> out(deflateBound(&z, static_cast<uLong>(data.size())));
  z.next_in = const_cast<Bytef*>(data.data());
  z.avail_in = static_cast<uInt>(data.size());
  z.next_out = out.data();
  z.avail_out = static_cast<uInt>(out.size());
  EXPECT_EQ(deflate(&z, Z_FINISH), Z_STREAM_END);
  out.resize(z.total_out);
  deflateEnd(&z);
  return out;
}

// Run-length is gcasp's own coder too (matches at distance one, dynamic
// blocks of up to 32768 symbols): zlib's inflate gives back the filtered
// rows for runs longer than a match (258), runs across rows, a whole image
// of one value, a mask-like image (a few flat regions), and noise with
// short runs over several blocks; the files within 3 % of zlib's Z_RLE.
TEST(PngWriterTest, RunLengthStreamsInflateWithZlibAndMatchItsSize) {
  std::vector<cv::Mat> images;
  images.push_back(cv::Mat(300, 400, CV_8UC1, cv::Scalar(0)));
  {
    cv::Mat mask(480, 640, CV_8UC1, cv::Scalar(255));
    cv::circle(mask, {200, 200}, 90, cv::Scalar(1), cv::FILLED);
    cv::rectangle(mask, {350, 100}, {600, 420}, cv::Scalar(2), cv::FILLED);
    cv::ellipse(mask, {300, 380}, {120, 50}, 30, 0, 360, cv::Scalar(3), cv::FILLED);
    images.push_back(mask);
  }
  {
    cv::Mat coord(240, 320, CV_8UC3, cv::Scalar::all(0));
    for (int v = 60; v < 200; ++v)
      for (int u = 80; u < 260; ++u) coord.at<cv::Vec3b>(v, u) = cv::Vec3b(u - 80, v - 60, (u + v) / 3);
    images.push_back(coord);
  }
  {
    cv::Mat runs(400, 500, CV_8UC1);
    std::mt19937 rng(9);
    for (int v = 0; v < runs.rows; ++v)
      for (int u = 0; u < runs.cols; ++u) runs.at<uint8_t>(v, u) = rng() % 4 == 0 ? static_cast<uint8_t>(rng()) : 0;
    images.push_back(runs);  // ~200k bytes, many symbols: several blocks
  }
  images.push_back(RandomImage(CV_16UC1, 50, 70, 11));
  for (size_t c = 0; c < images.size(); ++c) {
    const std::vector<uint8_t> png = EncodePng(images[c], {.strategy = PngStrategy::kRunLength});
    EXPECT_TRUE(SamePixels(images[c], Decode(png))) << "case " << c;
    std::vector<uint8_t> inflated, filtered;
    ASSERT_TRUE(Inflate(IdatStream(png), &inflated)) << "case " << c;
    ASSERT_TRUE(Inflate(IdatStream(EncodePng(images[c], {.compression_level = 0})), &filtered)) << "case " << c;
    EXPECT_EQ(inflated, filtered) << "case " << c;
    const size_t zlib_size = ZlibRunLength(filtered).size();
    EXPECT_LT(IdatStream(png).size(), zlib_size * 1.03 + 16) << "case " << c << ": zlib " << zlib_size;
  }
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
