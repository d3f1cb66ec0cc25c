// Image reading with errors that name the file. Only PNG and JPEG are read: their headers are checked before any
// pixel is decoded, so that a file that declares another size (or a huge one) is refused without allocating it.
#pragma once

#include <cstdint>
#include <filesystem>
#include <string>

#include <opencv2/core/mat.hpp>

namespace gcasp {

// The most pixels an image may have (8192 x 8192); beyond any depth sensor.
inline constexpr int64_t kMaxImagePixels = int64_t{1} << 26;

// The width and height a PNG (IHDR) or JPEG (first start-of-frame marker) file declares, read without decoding.
// Throws std::runtime_error naming the file when it is missing, neither PNG nor JPEG, or its header is cut short.
cv::Size ReadImageSize(const std::filesystem::path& path);

// Decodes a PNG or JPEG file as stored (cv::IMREAD_UNCHANGED: bit depth and channels kept). `expected` is the
// size it must have (the camera's); `what` names the image in messages ("depth image"). Throws std::runtime_error
// naming the file when the header declares another size or more than kMaxImagePixels, or decoding fails.
cv::Mat ReadImageUnchanged(const std::filesystem::path& path, cv::Size expected, const char* what);

// An OpenCV image type in words: "8-bit 1-channel", "16-bit 3-channel",
// "32-bit float 1-channel".
std::string ImageTypeName(int type);

// A colour image of size `expected` as CV_8UC3 RGB (grey and BGRA inputs converted); errors as above.
cv::Mat ReadColorRgb(const std::filesystem::path& path, cv::Size expected);

}  // namespace gcasp
