// PNG encoding for the data engine's frames: zlib behind the scanline
// filter PNG calls "Sub", written without libpng. Files are standard PNG
// (non-interlaced, one IDAT chunk) that any reader, OpenCV's included,
// decodes to the same pixels; for other formats use WriteImageAtomically.
//
// Why not cv::imwrite: with the same filter and zlib settings (level 1,
// run-length strategy: its fastest path) OpenCV took 10.0 ms for a 640x480
// synthetic colour frame against 7.9 here; the difference is libpng's and
// OpenCV's per-row work. Per image of `gcasp bench synth`'s scenes (one
// thread, this 2-core machine; OpenCV in brackets): colour 6.9 ms with
// Huffman-only coding (10.0; 460 KB either way: noisy pixels leave deflate
// few matches), 16-bit depth 4.8 (5.3), masks 0.4 (0.6), NOCS coordinate
// maps 2.2 (2.5) with the run-length strategy. libdeflate (level 1) was
// faster on depth (3.1 ms) but not on the others, and gave 8 % larger
// colour files.
#pragma once

#include <cstdint>
#include <filesystem>
#include <vector>

#include <opencv2/core/mat.hpp>

namespace gcasp {

// zlib's match search (its deflateInit2 strategies).
enum class PngStrategy {
  // Matches at distance one only (Z_RLE): fast, and small on flat regions
  // (masks, coordinate maps, depth).
  kRunLength,
  // No matches (Z_HUFFMAN_ONLY): the fastest on noisy images (colour with
  // sensor noise), where it is as small as run-length; large on flat ones.
  kHuffmanOnly,
  // zlib's default search: the smallest files at high levels, slow.
  kDefault,
};

struct PngOptions {
  // zlib's compression level: 0 (stored) to 9 (smallest, slowest).
  int compression_level = 1;
  // The match search; see PngStrategy.
  PngStrategy strategy = PngStrategy::kRunLength;
  // The colour order of a 3- or 4-channel image: OpenCV's BGR(A), or RGB(A)
  // as PNG stores it (no conversion needed first).
  bool rgb_order = false;

  // Throws std::invalid_argument naming the field.
  void Check() const;
};

// The PNG file's bytes for an image of 8-bit or 16-bit channels: 1 channel
// (grey), 3 (BGR, or RGB with rgb_order) or 4 (BGRA or RGBA). Throws
// std::invalid_argument for an empty image or another type.
std::vector<uint8_t> EncodePng(const cv::Mat& image, const PngOptions& options = {});

// EncodePng written to `path` atomically (WriteAtomically). Throws
// std::runtime_error naming the file when it cannot be written.
void WritePngAtomically(const std::filesystem::path& path, const cv::Mat& image, const PngOptions& options = {});

}  // namespace gcasp
