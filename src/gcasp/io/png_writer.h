// PNG encoding for the data engine's frames: the scanline filter PNG calls
// "Sub", then gcasp's own deflate coders for Huffman-only and run-length
// coding, zlib for its default search; written without libpng. Files are
// standard PNG (non-interlaced, one IDAT chunk) that any reader, OpenCV's
// included, decodes to the same pixels; for other formats use
// WriteImageAtomically.
//
// Why not cv::imwrite: with the same filter and zlib settings (level 1,
// run-length strategy: its fastest path) OpenCV took 10.0 ms for a 640x480
// synthetic colour frame against 7.9 here; the difference is libpng's and
// OpenCV's per-row work. Why an own Huffman-only coder: zlib's
// Z_HUFFMAN_ONLY does per-byte bookkeeping for matches it will not look
// for; in one process on a frame's colour image (640x480, noisy) it took
// 7.0-7.3 ms against 2.3-2.6 here, the file 0.3 % smaller here, and on the
// noisy 16-bit depth 4.4-6.3 ms (run-length) against 1.5-2.5, the file
// -3 % to +22 % (+1.7 % over 8 frames). Run-length, for flat images
// (masks, coordinate maps, noise-free depth), is gcasp's own too, for the
// same reason: on 8 frames' masks 0.21 ms per file (filter and CRC
// included) against 0.49 for zlib's Z_RLE deflate alone, coordinate maps
// 1.24 against 2.19, the files 1.1-1.7 % larger. libdeflate (level 1) was
// tried: faster on depth (3.1 ms), not on the others, and 8 % larger
// colour files.
#pragma once

#include <cstdint>
#include <filesystem>
#include <vector>

#include <opencv2/core/mat.hpp>

namespace gcasp {

// The match search (after zlib's deflateInit2 strategies).
enum class PngStrategy {
  // Matches at distance one only, as zlib's Z_RLE finds them (gcasp's own
  // coder, dynamic blocks of up to 32768 symbols; see above): fast, and
  // small on flat regions (masks, coordinate maps, noise-free depth).
  // Level 0 still stores.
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
  // run-length and Huffman-only code alike at every level above 0.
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
