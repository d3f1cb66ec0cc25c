// Image reading with errors that name the file.
#pragma once

#include <filesystem>

#include <opencv2/core/mat.hpp>

namespace gcasp {

// cv::imread with IMREAD_UNCHANGED; throws std::runtime_error
// "<path>: cannot read image (missing or not an image)" on failure.
cv::Mat ReadImageUnchanged(const std::filesystem::path& path);

// Colour image as CV_8UC3 RGB (grey and BGRA inputs converted).
cv::Mat ReadColorRgb(const std::filesystem::path& path);

// Throws std::runtime_error naming the file when `image` is not
// width x height.
void CheckImageSize(const cv::Mat& image, int width, int height,
                    const std::filesystem::path& path, const char* what);

}  // namespace gcasp
