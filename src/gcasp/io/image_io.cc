#include "gcasp/io/image_io.h"

#include <stdexcept>
#include <string>

#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

namespace gcasp {

cv::Mat ReadImageUnchanged(const std::filesystem::path& path) {
  if (!std::filesystem::exists(path)) {
    throw std::runtime_error(path.string() + ": file not found");
  }
  cv::Mat image;
  try {
    image = cv::imread(path.string(), cv::IMREAD_UNCHANGED);
  } catch (const cv::Exception& e) {  // e.g. a header whose size exceeds OpenCV's limits
    throw std::runtime_error(path.string() + ": cannot read image: " + e.what());
  }
  if (image.empty()) {
    throw std::runtime_error(path.string() + ": cannot read image (unreadable or not an image)");
  }
  return image;
}

cv::Mat ReadColorRgb(const std::filesystem::path& path) {
  const cv::Mat image = ReadImageUnchanged(path);
  if (image.depth() != CV_8U) {
    throw std::runtime_error(path.string() + ": colour image must have 8-bit channels");
  }
  cv::Mat rgb;
  switch (image.channels()) {
    case 1: cv::cvtColor(image, rgb, cv::COLOR_GRAY2RGB); break;
    case 3: cv::cvtColor(image, rgb, cv::COLOR_BGR2RGB); break;
    case 4: cv::cvtColor(image, rgb, cv::COLOR_BGRA2RGB); break;
    default:
      throw std::runtime_error(path.string() + ": colour image has " +
                               std::to_string(image.channels()) + " channels");
  }
  return rgb;
}

void CheckImageSize(const cv::Mat& image, int width, int height,
                    const std::filesystem::path& path, const char* what) {
  if (image.cols != width || image.rows != height) {
    throw std::runtime_error(path.string() + ": " + what + " is " + std::to_string(image.cols) +
                             "x" + std::to_string(image.rows) + ", expected " +
                             std::to_string(width) + "x" + std::to_string(height));
  }
}

}  // namespace gcasp
