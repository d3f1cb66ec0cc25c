// PNG encoding for the data engine's frames: libdeflate's compressor (1.5-2x
// zlib's speed at its fastest level on our colour and depth images) behind the
// scanline filter PNG calls "Sub". Files are standard PNG (non-interlaced,
// one IDAT chunk) that any reader, OpenCV's included, decodes to the same
// pixels; for other formats or options use WriteImageAtomically.
//
// Measured on synthetic frames (640x480, the scenes of `gcasp bench synth`,
// the 2-core machine, one thread), against OpenCV's fastest PNG path (zlib
// level 1, run-length strategy): colour 9.5 ms against 14.2 for files 8 %
// larger; 16-bit depth 3.5 against 6.7, the same size; masks and NOCS
// coordinate maps (mostly background) about as fast at level 2, coordinate
// maps ~25 % smaller.
#pragma once

#include <cstdint>
#include <filesystem>
#include <vector>

#include <opencv2/core/mat.hpp>

namespace gcasp {

struct PngOptions {
  // libdeflate's compression level: 0 (stored) to 12 (smallest, slowest).
  // 1 is its fastest compressing level.
  int compression_level = 1;

  // Throws std::invalid_argument naming the field.
  void Check() const;
};

// The PNG file's bytes for an image of 8-bit or 16-bit channels: 1 channel
// (grey), 3 (OpenCV's BGR order; stored as PNG's RGB) or 4 (BGRA). Throws
// std::invalid_argument for an empty image or another type.
std::vector<uint8_t> EncodePng(const cv::Mat& image, const PngOptions& options = {});

// EncodePng written to `path` atomically (WriteAtomically). Throws
// std::runtime_error naming the file when it cannot be written.
void WritePngAtomically(const std::filesystem::path& path, const cv::Mat& image, const PngOptions& options = {});

}  // namespace gcasp
