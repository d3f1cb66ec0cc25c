// PNG encoding for the data engine's frames: the scanline filter PNG calls
// "Sub", then zlib or, for Huffman-only coding, gcasp's own literal coder;
// written without libpng. Files are standard PNG (non-interlaced, one IDAT
// chunk) that any reader, OpenCV's included, decodes to the same pixels;
// for other formats use WriteImageAtomically.
//
// Why not cv::imwrite: with the same filter and zlib settings (level 1,
// run-length strategy: its fastest path) OpenCV took 10.0 ms for a 640x480
// synthetic colour frame against 7.9 here; the difference is libpng's and
// OpenCV's per-row work. Why an own Huffman-only coder: zlib's
// Z_HUFFMAN_ONLY does per-byte bookkeeping for matches it will not look
// for; in one process on a frame's colour image (640x480, noisy) it took
// 7.0-7.3 ms against 2.3-2.6 here, the file 0.3 % smaller here, and on the
// noisy 16-bit depth 4.4-6.3 ms (run-length) against 1.5-2.5, the file
// -3 % to +22 % (+1.7 % over 8 frames). Run-length (zlib) stays for flat
// images: masks 0.4 ms, coordinate maps 2.2 ms, noise-free depth. libdeflate
// (level 1) was tried: faster on depth (3.1 ms), not on the others, and 8 %
// larger colour files.
#pragma once

#include <cstdint>
#include <filesystem>
#include <vector>

#include <opencv2/core/mat.hpp>

namespace gcasp {

// The match search (zlib's deflateInit2 strategies).
enum class PngStrategy {
  // Matches at distance one only (Z_RLE): fast, and small on flat regions
  // (masks, coordinate maps, noise-free depth).
  kRunLength,
  // No matches: literals only, in dynamic Huffman blocks of 64 KiB (gcasp's
  // own coder, not zlib's; see above). The fastest on noisy images (colour
  // and depth with sensor noise), where it is about as small as run-length;
  // large on flat ones. Level 0 still stores.
  kHuffmanOnly,
  // zlib's default search: the smallest files at high levels, slow.
  kDefault,
};

struct PngOptions {
  // zlib's compression level: 0 (stored) to 9 (smallest, slowest);
  // Huffman-only codes alike at every level above 0.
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
