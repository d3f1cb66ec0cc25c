#include "gcasp/io/image_io.h"

#include <algorithm>
#include <array>
#include <cerrno>
#include <cstdint>
#include <cstring>
#include <fstream>
#include <optional>
#include <stdexcept>
#include <string>

#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

namespace gcasp {
namespace {

namespace fs = std::filesystem;

constexpr std::array<uint8_t, 8> kPngSignature = {0x89, 'P', 'N', 'G', '\r', '\n', 0x1a, '\n'};

std::string SizeText(int width, int height) { return std::to_string(width) + "x" + std::to_string(height); }

// Reads `count` bytes big-endian; false at the end of the file.
bool ReadBigEndian(std::istream& in, int count, uint32_t* value) {
  *value = 0;
  for (int i = 0; i < count; ++i) {
    const int byte = in.get();
    if (byte == std::char_traits<char>::eof()) return false;
    *value = (*value << 8) | static_cast<uint32_t>(byte);
  }
  return true;
}

// After the 8-byte signature: the first chunk must be IHDR (length 13), width and height 4 bytes each.
std::optional<cv::Size> PngSize(std::istream& in) {
  uint32_t length = 0, type = 0, width = 0, height = 0;
  if (!ReadBigEndian(in, 4, &length) || !ReadBigEndian(in, 4, &type) || !ReadBigEndian(in, 4, &width) ||
      !ReadBigEndian(in, 4, &height)) {
    return std::nullopt;
  }
  constexpr uint32_t kIhdr = 0x49484452;  // "IHDR"
  constexpr uint32_t kMaxSide = 1u << 30;
  if (length != 13 || type != kIhdr || width > kMaxSide || height > kMaxSide) return std::nullopt;
  return cv::Size(static_cast<int>(width), static_cast<int>(height));
}

// After the SOI marker: walks the marker segments up to the first start-of-frame (SOF0..SOF15 less DHT, JPG and
// DAC), whose body is precision (1 byte), height and width (2 bytes each). Markers inside segments (EXIF
// thumbnails) are skipped with their segment.
std::optional<cv::Size> JpegSize(std::istream& in) {
  while (true) {
    int byte = in.get();
    if (byte != 0xff) return std::nullopt;
    while (byte == 0xff) byte = in.get();  // fill bytes
    if (byte == std::char_traits<char>::eof()) return std::nullopt;
    const int marker = byte;
    if (marker == 0x01 || (marker >= 0xd0 && marker <= 0xd7)) continue;  // no segment body
    if (marker == 0xd9 || marker == 0xda) return std::nullopt;           // end of image or scan before a frame
    uint32_t length = 0;
    if (!ReadBigEndian(in, 2, &length) || length < 2) return std::nullopt;
    const bool start_of_frame = marker >= 0xc0 && marker <= 0xcf && marker != 0xc4 && marker != 0xc8 && marker != 0xcc;
    if (start_of_frame) {
      uint32_t precision = 0, height = 0, width = 0;
      if (!ReadBigEndian(in, 1, &precision) || !ReadBigEndian(in, 2, &height) || !ReadBigEndian(in, 2, &width)) {
        return std::nullopt;
      }
      if (height == 0 || width == 0) return std::nullopt;  // height from a DNL marker: not supported
      return cv::Size(static_cast<int>(width), static_cast<int>(height));
    }
    in.seekg(length - 2, std::ios::cur);
    if (!in) return std::nullopt;
  }
}

}  // namespace

cv::Size ReadImageSize(const fs::path& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) {
    const int error = errno;  // of the failed open(2): "Permission denied"
    throw std::runtime_error(path.string() + (fs::exists(path)
                                                  ? ": cannot open image (" + std::string(std::strerror(error)) + ")"
                                                  : ": file not found"));
  }
  std::array<char, 8> head{};
  in.read(head.data(), head.size());
  const auto byte = [&](int i) { return static_cast<uint8_t>(head[i]); };
  std::optional<cv::Size> size;
  if (in.gcount() == 8 && std::equal(kPngSignature.begin(), kPngSignature.end(), head.begin(),
                                     [](uint8_t a, char b) { return a == static_cast<uint8_t>(b); })) {
    size = PngSize(in);
    if (!size) throw std::runtime_error(path.string() + ": PNG header is cut short or has no IHDR chunk");
  } else if (in.gcount() >= 3 && byte(0) == 0xff && byte(1) == 0xd8 && byte(2) == 0xff) {
    in.clear();
    in.seekg(2);
    size = JpegSize(in);
    if (!size) throw std::runtime_error(path.string() + ": JPEG header has no frame size before its image data");
  } else {
    throw std::runtime_error(path.string() + ": not a PNG or JPEG image");
  }
  return *size;
}

cv::Mat ReadImageUnchanged(const fs::path& path, cv::Size expected, const char* what) {
  const cv::Size declared = ReadImageSize(path);
  if (static_cast<int64_t>(declared.width) * declared.height > kMaxImagePixels) {
    throw std::runtime_error(path.string() + ": " + what + " declares " + SizeText(declared.width, declared.height) +
                             " pixels, more than the " + std::to_string(kMaxImagePixels) + " this tool reads");
  }
  if (declared != expected) {
    throw std::runtime_error(path.string() + ": " + what + " is " + SizeText(declared.width, declared.height) +
                             ", expected " + SizeText(expected.width, expected.height));
  }
  cv::Mat image;
  try {
    image = cv::imread(path.string(), cv::IMREAD_UNCHANGED);
  } catch (const cv::Exception& e) {
    throw std::runtime_error(path.string() + ": cannot read " + what + ": " + e.what());
  }
  if (image.empty()) {
    throw std::runtime_error(path.string() + ": cannot decode " + what + " (corrupt image data)");
  }
  if (image.size() != expected) {  // a decoder that disagrees with the header it was checked by
    throw std::runtime_error(path.string() + ": " + what + " decodes to " + SizeText(image.cols, image.rows) +
                             ", its header says " + SizeText(expected.width, expected.height));
  }
  return image;
}

std::string ImageTypeName(int type) {
  const int depth = CV_MAT_DEPTH(type);
  const char* bits = "?-bit";
  switch (depth) {
    case CV_8U:
      bits = "8-bit";
      break;
    case CV_8S:
      bits = "8-bit signed";
      break;
    case CV_16U:
      bits = "16-bit";
      break;
    case CV_16S:
      bits = "16-bit signed";
      break;
    case CV_32S:
      bits = "32-bit integer";
      break;
    case CV_32F:
      bits = "32-bit float";
      break;
    case CV_64F:
      bits = "64-bit float";
      break;
    default:
      break;
  }
  return std::string(bits) + " " + std::to_string(CV_MAT_CN(type)) + "-channel";
}

cv::Mat ReadColorRgb(const fs::path& path, cv::Size expected) {
  const cv::Mat image = ReadImageUnchanged(path, expected, "colour image");
  if (image.depth() != CV_8U) {
    throw std::runtime_error(path.string() + ": colour image must have 8-bit channels, got " +
                             ImageTypeName(image.type()));
  }
  cv::Mat rgb;
  switch (image.channels()) {
    case 1:
      cv::cvtColor(image, rgb, cv::COLOR_GRAY2RGB);
      break;
    case 3:
      cv::cvtColor(image, rgb, cv::COLOR_BGR2RGB);
      break;
    case 4:
      cv::cvtColor(image, rgb, cv::COLOR_BGRA2RGB);
      break;
    default:
      throw std::runtime_error(path.string() + ": colour image has " + std::to_string(image.channels()) + " channels");
  }
  return rgb;
}

}  // namespace gcasp
