#include "gcasp/io/image_io.h"

#include <gtest/gtest.h>

#include <fstream>
#include <iterator>
#include <opencv2/core.hpp>
#include <opencv2/imgcodecs.hpp>
#include <string>
#include <vector>

#include "support/test_data.h"

namespace gcasp {
namespace {

namespace fs = std::filesystem;

class ImageIoTest : public ::testing::Test {
 protected:
  void SetUp() override { dir_ = testing::MakeTempDir("image_io"); }
  void TearDown() override { fs::remove_all(dir_); }

  fs::path WriteBytes(const std::string& name, const std::string& bytes) {
    const fs::path path = dir_ / name;
    std::ofstream(path, std::ios::binary) << bytes;
    return path;
  }
  std::string ReadBytes(const fs::path& path) {
    std::ifstream in(path, std::ios::binary);
    return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
  }
  template <typename F>
  std::string ErrorOf(F f) {
    try {
      f();
    } catch (const std::runtime_error& e) {
      return e.what();
    }
    return "";
  }

  fs::path dir_;
};

// A 7 x 5 image whose pixels all differ, of the given type.
cv::Mat Numbered(int type) {
  cv::Mat image(5, 7, type);
  cv::randu(image, 0, CV_MAT_DEPTH(type) == CV_16U ? 65535 : 255);
  return image;
}

TEST_F(ImageIoTest, PngOfEveryStoredTypeReadsBackAsWritten) {
  for (const int type : {CV_8UC1, CV_16UC1, CV_8UC3, CV_16UC3, CV_8UC4}) {
    const fs::path path = dir_ / "image.png";
    const cv::Mat written = Numbered(type);
    ASSERT_TRUE(cv::imwrite(path.string(), written));
    EXPECT_EQ(ReadImageSize(path), cv::Size(7, 5));
    const cv::Mat read = ReadImageUnchanged(path, cv::Size(7, 5), "image");
    ASSERT_EQ(read.type(), type);
    EXPECT_EQ(cv::norm(read, written, cv::NORM_INF), 0.0) << "type " << type;
  }
}

TEST_F(ImageIoTest, JpegSizeComesFromItsFrameHeader) {
  const fs::path path = dir_ / "image.jpg";
  const cv::Mat written(48, 64, CV_8UC3, cv::Scalar(40, 80, 120));
  for (const bool progressive : {false, true}) {  // SOF0 and SOF2
    ASSERT_TRUE(cv::imwrite(path.string(), written, {cv::IMWRITE_JPEG_PROGRESSIVE, progressive ? 1 : 0}));
    EXPECT_EQ(ReadImageSize(path), cv::Size(64, 48));
    const cv::Mat rgb = ReadColorRgb(path, cv::Size(64, 48));
    EXPECT_NEAR(rgb.at<cv::Vec3b>(20, 30)[0], 120, 2);
  }
  // An APP1 segment (where EXIF keeps its thumbnail) that holds a start-of-frame marker of another size is
  // skipped whole: the size is the frame's, not the thumbnail's.
  const std::string jpeg = ReadBytes(path);
  const std::string app1 = std::string("\xff\xe1\x00\x0b\xff\xc0\x00\x11\x08\x00\x10\x00\x10", 13);
  const fs::path with_app1 = WriteBytes("app1.jpg", jpeg.substr(0, 2) + app1 + jpeg.substr(2));
  EXPECT_EQ(ReadImageSize(with_app1), cv::Size(64, 48));
}

TEST_F(ImageIoTest, AnotherSizeIsRefusedByItsHeader) {
  const fs::path path = dir_ / "depth.png";
  ASSERT_TRUE(cv::imwrite(path.string(), Numbered(CV_16UC1)));
  EXPECT_EQ(ErrorOf([&] { ReadImageUnchanged(path, cv::Size(640, 480), "depth image"); }),
            path.string() + ": depth image is 7x5, expected 640x480");
}

TEST_F(ImageIoTest, HugeDeclaredSizeIsRefusedBeforeDecoding) {
  // A PNG signature and an IHDR chunk declaring 100000 x 100000 pixels, nothing else.
  const fs::path path = WriteBytes(
      "huge.png", std::string("\x89PNG\r\n\x1a\n\x00\x00\x00\x0dIHDR\x00\x01\x86\xa0\x00\x01\x86\xa0\x08\x00", 26));
  EXPECT_EQ(ReadImageSize(path), cv::Size(100000, 100000));
  EXPECT_EQ(ErrorOf([&] { ReadImageUnchanged(path, cv::Size(100000, 100000), "mask"); }),
            path.string() + ": mask declares 100000x100000 pixels, more than the 67108864 this tool reads");
}

// Found by tests/fuzz/nocs_image_fuzzer in its 10^6-execution run (oom-37287c61...; kept in its corpus): "BM"
// before PNG bytes is a BMP header to cv::imread, whose decoder allocated the 3 GB that header declares.
TEST_F(ImageIoTest, BmpHeaderBeforePngBytesIsNotAnImageOfOurs) {
  const fs::path path = WriteBytes(
      "0000_depth.png",
      std::string("BM\x89PNG\r\n\x1a\n\x00\x00\x00\x0dIHDR\x00\x04\x05\x00\x31\x0c\x00\x00\x01\x01\x18\x00\x00\x00"
                  "\x00\x00\x03\x00\x00\x00\x00\x00\x00\x00\x44\x45\x4e\x44\xae\x95\x42\x60\x82",
                  51));
  EXPECT_EQ(ErrorOf([&] { ReadImageUnchanged(path, cv::Size(640, 480), "depth image"); }),
            path.string() + ": not a PNG or JPEG image");
}

TEST_F(ImageIoTest, CutShortAndCorruptFilesNameTheFile) {
  const fs::path png = dir_ / "mask.png";
  ASSERT_TRUE(cv::imwrite(png.string(), Numbered(CV_8UC1)));
  const std::string bytes = ReadBytes(png);
  const fs::path cut = WriteBytes("cut.png", bytes.substr(0, 14));
  EXPECT_EQ(ErrorOf([&] { ReadImageSize(cut); }), cut.string() + ": PNG header is cut short or has no IHDR chunk");
  const fs::path corrupt = WriteBytes("corrupt.png", bytes.substr(0, 33) + std::string(40, '\x5a'));
  EXPECT_EQ(ErrorOf([&] { ReadImageUnchanged(corrupt, cv::Size(7, 5), "mask"); }),
            corrupt.string() + ": cannot decode mask (corrupt image data)");
  const fs::path jpeg = WriteBytes("scan.jpg", std::string("\xff\xd8\xff\xda\x00\x02", 6));
  EXPECT_EQ(ErrorOf([&] { ReadImageSize(jpeg); }),
            jpeg.string() + ": JPEG header has no frame size before its image data");
  const fs::path text = WriteBytes("text.png", "not a png");
  EXPECT_EQ(ErrorOf([&] { ReadImageSize(text); }), text.string() + ": not a PNG or JPEG image");
  EXPECT_EQ(ErrorOf([&] { ReadImageSize(dir_ / "none.png"); }), (dir_ / "none.png").string() + ": file not found");
}

}  // namespace
}  // namespace gcasp
