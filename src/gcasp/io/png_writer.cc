#include "gcasp/io/png_writer.h"

#include <stdexcept>
#include <string>
#include <string_view>

#include <zlib.h>

#include "gcasp/core/file_util.h"

namespace gcasp {
namespace {

constexpr uint8_t kSignature[8] = {0x89, 'P', 'N', 'G', '\r', '\n', 0x1a, '\n'};
constexpr uint8_t kFilterSub = 1;

void PutBigEndian32(uint32_t value, std::vector<uint8_t>* out) {
  for (int shift = 24; shift >= 0; shift -= 8) out->push_back(static_cast<uint8_t>(value >> shift));
}

// A chunk: length, type, data, CRC-32 of type and data.
void PutChunk(const char type[4], const uint8_t* data, size_t size, std::vector<uint8_t>* out) {
  if (size > 0x7fffffffu) throw std::invalid_argument("EncodePng: image too large for one PNG chunk");
  PutBigEndian32(static_cast<uint32_t>(size), out);
  const size_t start = out->size();
  out->insert(out->end(), type, type + 4);
  if (size > 0) out->insert(out->end(), data, data + size);
  PutBigEndian32(static_cast<uint32_t>(crc32(0L, out->data() + start, static_cast<uInt>(size + 4))), out);
}

// Row y as PNG stores it: channels in PNG order (BGR(A) swapped to RGB(A)
// unless `rgb_order`), 16-bit samples big-endian, then the Sub filter (each
// byte minus the byte one pixel to its left), preceded by the filter type
// byte. The frames' layouts (grey or RGB bytes, BGR, 16-bit grey) have their
// own loops.
void FilterRow(const cv::Mat& image, int y, bool rgb_order, uint8_t* out) {
  const int channels = image.channels();
  const int sample_bytes = image.depth() == CV_16U ? 2 : 1;
  const int pixel_bytes = channels * sample_bytes;
  const size_t row_bytes = static_cast<size_t>(image.cols) * pixel_bytes;
  const uint8_t* src = image.ptr<uint8_t>(y);
  out[0] = kFilterSub;
  uint8_t* raw = out + 1;
  const bool swap_colors = channels >= 3 && !rgb_order;
  if (sample_bytes == 1 && !swap_colors) {  // bytes in PNG order already
    for (int i = 0; i < pixel_bytes; ++i) raw[i] = src[i];
    for (size_t i = pixel_bytes; i < row_bytes; ++i) raw[i] = static_cast<uint8_t>(src[i] - src[i - pixel_bytes]);
    return;
  }
  if (sample_bytes == 1 && channels == 3) {
    raw[0] = src[2], raw[1] = src[1], raw[2] = src[0];
    for (size_t i = 3; i < row_bytes; i += 3) {
      raw[i] = static_cast<uint8_t>(src[i + 2] - src[i - 1]);
      raw[i + 1] = static_cast<uint8_t>(src[i + 1] - src[i - 2]);
      raw[i + 2] = static_cast<uint8_t>(src[i] - src[i - 3]);
    }
    return;
  }
  if (sample_bytes == 2 && channels == 1) {
    raw[0] = src[1], raw[1] = src[0];
    for (size_t i = 2; i < row_bytes; i += 2) {
      raw[i] = static_cast<uint8_t>(src[i + 1] - src[i - 1]);
      raw[i + 1] = static_cast<uint8_t>(src[i] - src[i - 2]);
    }
    return;
  }
  // Channel c of PNG's order is the image's channel swap[c].
  int swap[4] = {0, 1, 2, 3};
  if (swap_colors) swap[0] = 2, swap[2] = 0;
  for (int x = 0; x < image.cols; ++x) {
    const uint8_t* pixel = src + static_cast<size_t>(x) * pixel_bytes;
    uint8_t* dst = raw + static_cast<size_t>(x) * pixel_bytes;
    for (int c = 0; c < channels; ++c) {
      const uint8_t* sample = pixel + swap[c] * sample_bytes;
      if (sample_bytes == 1) {
        dst[c] = sample[0];
      } else {
        dst[2 * c] = sample[1];  // little-endian in memory, big-endian in PNG
        dst[2 * c + 1] = sample[0];
      }
    }
  }
  for (size_t i = row_bytes; i-- > static_cast<size_t>(pixel_bytes);) raw[i] = static_cast<uint8_t>(raw[i] - raw[i - pixel_bytes]);
}

// The zlib stream of `data` (one deflate call).
std::vector<uint8_t> Compress(const std::vector<uint8_t>& data, const PngOptions& options) {
  const int strategy = options.strategy == PngStrategy::kRunLength     ? Z_RLE
                       : options.strategy == PngStrategy::kHuffmanOnly ? Z_HUFFMAN_ONLY
                                                                       : Z_DEFAULT_STRATEGY;
  z_stream stream{};
  if (deflateInit2(&stream, options.compression_level, Z_DEFLATED, 15, 8, strategy) != Z_OK) {
    throw std::runtime_error("EncodePng: zlib could not start a deflate stream");
  }
  std::vector<uint8_t> compressed(deflateBound(&stream, static_cast<uLong>(data.size())));
  stream.next_in = const_cast<Bytef*>(data.data());
  stream.avail_in = static_cast<uInt>(data.size());
  stream.next_out = compressed.data();
  stream.avail_out = static_cast<uInt>(compressed.size());
  const int status = deflate(&stream, Z_FINISH);
  compressed.resize(stream.total_out);
  deflateEnd(&stream);
  if (status != Z_STREAM_END) throw std::runtime_error("EncodePng: zlib could not compress the image");
  return compressed;
}

}  // namespace

void PngOptions::Check() const {
  if (compression_level < 0 || compression_level > 9) {
    throw std::invalid_argument("PngOptions.compression_level must be in [0, 9], got " +
                                std::to_string(compression_level));
  }
}

std::vector<uint8_t> EncodePng(const cv::Mat& image, const PngOptions& options) {
  options.Check();
  if (image.empty()) throw std::invalid_argument("EncodePng: empty image");
  const int channels = image.channels();
  if (image.depth() != CV_8U && image.depth() != CV_16U) {
    throw std::invalid_argument("EncodePng: channels must be 8-bit or 16-bit unsigned");
  }
  if (channels != 1 && channels != 3 && channels != 4) {
    throw std::invalid_argument("EncodePng: " + std::to_string(channels) + " channels (1, 3 or 4 are supported)");
  }
  const int sample_bytes = image.depth() == CV_16U ? 2 : 1;
  const size_t line_bytes = 1 + static_cast<size_t>(image.cols) * channels * sample_bytes;
  std::vector<uint8_t> filtered(line_bytes * static_cast<size_t>(image.rows));
  for (int y = 0; y < image.rows; ++y) FilterRow(image, y, options.rgb_order, filtered.data() + line_bytes * static_cast<size_t>(y));

  if (filtered.size() > 0x7fffffffu) throw std::invalid_argument("EncodePng: image too large");
  const std::vector<uint8_t> compressed = Compress(filtered, options);

  std::vector<uint8_t> png(kSignature, kSignature + sizeof(kSignature));
  png.reserve(compressed.size() + 64);
  std::vector<uint8_t> header;
  PutBigEndian32(static_cast<uint32_t>(image.cols), &header);
  PutBigEndian32(static_cast<uint32_t>(image.rows), &header);
  const uint8_t color_type = channels == 1 ? 0 : channels == 3 ? 2 : 6;  // grey, RGB, RGBA
  header.insert(header.end(), {static_cast<uint8_t>(8 * sample_bytes), color_type, 0, 0, 0});
  PutChunk("IHDR", header.data(), header.size(), &png);
  PutChunk("IDAT", compressed.data(), compressed.size(), &png);
  PutChunk("IEND", nullptr, 0, &png);
  return png;
}

void WritePngAtomically(const std::filesystem::path& path, const cv::Mat& image, const PngOptions& options) {
  const std::vector<uint8_t> png = EncodePng(image, options);
  WriteTextAtomically(path, std::string_view(reinterpret_cast<const char*>(png.data()), png.size()));
}

}  // namespace gcasp
