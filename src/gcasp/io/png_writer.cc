#include "gcasp/io/png_writer.h"

#include <algorithm>
#include <array>
#include <bit>
#include <cstring>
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

// Code lengths of a Huffman code for `frequencies`, none longer than
// `max_length` (Huffman's merge, then the Kraft-sum repair miniz uses:
// overlong codes shortened, shorter ones lengthened until the code is
// complete). Symbols of frequency 0 get length 0; when fewer than two
// have a frequency, the first one or two symbols get length 1 (a single
// code is one bit in deflate).
std::vector<uint8_t> HuffmanLengths(const std::vector<uint32_t>& frequencies, int max_length) {
  const int n = static_cast<int>(frequencies.size());
  std::vector<uint8_t> lengths(static_cast<size_t>(n), 0);
  std::vector<int> used;
  for (int s = 0; s < n; ++s) {
    if (frequencies[s] > 0) used.push_back(s);
  }
  for (int s = 0; used.size() < 2 && s < n; ++s) {
    if (frequencies[s] == 0) used.insert(std::upper_bound(used.begin(), used.end(), s), s);
  }
  // Most frequent first (ties: lower symbol), as the lengths are handed out.
  std::stable_sort(used.begin(), used.end(), [&](int a, int b) { return frequencies[a] > frequencies[b]; });
  const int m = static_cast<int>(used.size());
  // Merge: leaves are the symbols (least frequent last), inner nodes made
  // in increasing weight; the two-queue method needs no heap.
  std::vector<uint64_t> weight(static_cast<size_t>(2 * m));
  std::vector<int> parent(static_cast<size_t>(2 * m), -1);
  for (int k = 0; k < m; ++k) weight[k] = std::max<uint64_t>(frequencies[used[m - 1 - k]], 1);  // ascending
  int leaf = 0, inner = m, made = m;
  auto take = [&] { return (leaf < m && (inner >= made || weight[leaf] <= weight[inner])) ? leaf++ : inner++; };
  while (made < 2 * m - 1) {
    const int a = take(), b = take();
    weight[made] = weight[a] + weight[b];
    parent[a] = parent[b] = made;
    ++made;
  }
  std::vector<int> depth(static_cast<size_t>(2 * m), 0);
  for (int k = 2 * m - 3; k >= 0; --k) depth[k] = depth[parent[k]] + 1;
  // Codes per length, the overlong ones repaired.
  std::vector<int> count(static_cast<size_t>(max_length) + 1, 0);
  for (int k = 0; k < m; ++k) ++count[std::min(depth[k], max_length)];
  uint64_t kraft = 0;  // in units of 2^-max_length
  for (int length = 1; length <= max_length; ++length) kraft += static_cast<uint64_t>(count[length]) << (max_length - length);
  while (kraft > (uint64_t{1} << max_length)) {
    --count[max_length];
    for (int length = max_length - 1; length > 0; --length) {
      if (count[length] > 0) {
        --count[length];
        count[length + 1] += 2;
        break;
      }
    }
    --kraft;
  }
  int k = 0;
  for (int length = 1; length <= max_length; ++length) {
    for (int c = 0; c < count[length]; ++c) lengths[used[k++]] = static_cast<uint8_t>(length);
  }
  return lengths;
}

// Canonical codes (RFC 1951, 3.2.2) for `lengths`, bit-reversed: deflate
// sends a code's most significant bit first into its least-significant-
// bit-first stream.
std::vector<uint32_t> CanonicalCodes(const std::vector<uint8_t>& lengths) {
  int count[16] = {}, next[16] = {};
  for (uint8_t length : lengths) ++count[length];
  count[0] = 0;
  for (int length = 1, code = 0; length < 16; ++length) next[length] = code = (code + count[length - 1]) << 1;
  std::vector<uint32_t> codes(lengths.size(), 0);
  for (size_t s = 0; s < lengths.size(); ++s) {
    const int length = lengths[s];
    if (length == 0) continue;
    uint32_t code = static_cast<uint32_t>(next[length]++), reversed = 0;
    for (int b = 0; b < length; ++b, code >>= 1) reversed = reversed << 1 | (code & 1);
    codes[s] = reversed;
  }
  return codes;
}

// Writes bits least significant first into a buffer sized beforehand, 32
// at a time.
class BitWriter {
 public:
  explicit BitWriter(uint8_t* out) : out_(out) {}
  void Put(uint32_t value, int count) {
    bits_ |= static_cast<uint64_t>(value) << count_;
    count_ += count;
    if (count_ >= 32) {
      const uint32_t word = static_cast<uint32_t>(bits_);
      for (int b = 0; b < 4; ++b) out_[b] = static_cast<uint8_t>(word >> (8 * b));
      out_ += 4;
      bits_ >>= 32;
      count_ -= 32;
    }
  }
  // Pads to a whole byte; the end of what was written.
  uint8_t* Flush() {
    for (; count_ > 0; count_ -= 8, bits_ >>= 8) *out_++ = static_cast<uint8_t>(bits_);
    count_ = 0;
    return out_;
  }

 private:
  uint8_t* out_;
  uint64_t bits_ = 0;
  int count_ = 0;
};

// A Huffman code as deflate sends it: the lengths (HuffmanLengths) and
// the codes (CanonicalCodes) by symbol.
struct HuffmanCode {
  std::vector<uint8_t> lengths;
  std::vector<uint32_t> codes;

  HuffmanCode(const std::vector<uint32_t>& frequencies, int max_length)
      : lengths(HuffmanLengths(frequencies, max_length)), codes(CanonicalCodes(lengths)) {}
  void Put(int symbol, BitWriter* writer) const { writer->Put(codes[symbol], lengths[symbol]); }
};

constexpr int kEndOfBlock = 256;
// A dynamic block's header (PutDynamicHeader: 17 bits, 19 code-length
// lengths of 3 bits, at most 288 code lengths of at most 7 bits each, a
// zero run's 7 + 7 bits standing for 3 or more) and its end (15 bits).
constexpr size_t kMaxBlockOverheadBits = 17 + 19 * 3 + 288 * 7 + 15;

// A dynamic block's header (RFC 1951, 3.2.7): BFINAL, BTYPE, the code sizes,
// the code-length code, then the literal/length code lengths (those past
// the last used symbol left out, down to the 257 deflate requires) and the
// distance code lengths as code-length symbols (0-15, and 17 and 18 for
// runs of zeros). The distance code is distance code 0 (distance one) and
// an unused one, one bit each: run-length uses the first, Huffman-only
// neither, but decoders expect a complete code (as zlib writes it).
void PutDynamicHeader(bool final, const HuffmanCode& literals, BitWriter* writer) {
  constexpr uint8_t kDistanceLengths[2] = {1, 1};
  // Lengths of the code-length alphabet, in the order the header sends them.
  constexpr int kLengthOrder[19] = {16, 17, 18, 0, 8, 7, 9, 6, 10, 5, 11, 4, 12, 3, 13, 2, 14, 1, 15};
  size_t num_literals = literals.lengths.size();
  while (num_literals > 257 && literals.lengths[num_literals - 1] == 0) --num_literals;
  std::vector<uint8_t> all_lengths(literals.lengths.begin(),
                                   literals.lengths.begin() + static_cast<std::ptrdiff_t>(num_literals));
  all_lengths.insert(all_lengths.end(), std::begin(kDistanceLengths), std::end(kDistanceLengths));
  // The lengths as (symbol, extra bits' value) pairs.
  std::vector<std::pair<uint8_t, uint8_t>> symbols;
  for (size_t i = 0; i < all_lengths.size();) {
    size_t zeros = 0;
    while (i + zeros < all_lengths.size() && all_lengths[i + zeros] == 0 && zeros < 138) ++zeros;
    if (zeros >= 11) {
      symbols.push_back({18, static_cast<uint8_t>(zeros - 11)});
    } else if (zeros >= 3) {
      symbols.push_back({17, static_cast<uint8_t>(zeros - 3)});
    } else {
      symbols.push_back({all_lengths[i], 0});
      zeros = 1;
    }
    i += zeros;
  }
  std::vector<uint32_t> length_frequencies(19, 0);
  for (const auto& [symbol, extra] : symbols) ++length_frequencies[symbol];
  const HuffmanCode length_code(length_frequencies, 7);
  int num_length_lengths = 19;
  while (num_length_lengths > 4 && length_code.lengths[kLengthOrder[num_length_lengths - 1]] == 0) --num_length_lengths;
  writer->Put(final ? 1 : 0, 1);                                        // BFINAL
  writer->Put(2, 2);                                                    // BTYPE: dynamic Huffman
  writer->Put(static_cast<uint32_t>(num_literals - 257), 5);            // HLIT
  writer->Put(static_cast<uint32_t>(std::size(kDistanceLengths) - 1), 5);  // HDIST
  writer->Put(static_cast<uint32_t>(num_length_lengths - 4), 4);        // HCLEN
  for (int k = 0; k < num_length_lengths; ++k) writer->Put(length_code.lengths[kLengthOrder[k]], 3);
  for (const auto& [symbol, extra] : symbols) {
    length_code.Put(symbol, writer);
    if (symbol == 17) writer->Put(extra, 3);
    if (symbol == 18) writer->Put(extra, 7);
  }
}

// A zlib stream (RFC 1950) of `data`: the header, the deflate blocks that
// put_blocks(writer) writes (at most `max_bits` in all), then the Adler-32
// of `data`.
template <typename PutBlocks>
std::vector<uint8_t> ZlibStream(const std::vector<uint8_t>& data, size_t max_bits, PutBlocks put_blocks) {
  std::vector<uint8_t> out(2 + max_bits / 8 + 16);
  out[0] = 0x78, out[1] = 0x01;  // deflate, 32 KiB window, "fastest"
  BitWriter writer(out.data() + 2);
  put_blocks(&writer);
  out.resize(static_cast<size_t>(writer.Flush() - out.data()));
  const uint32_t checksum = static_cast<uint32_t>(adler32(1L, data.data(), static_cast<uInt>(data.size())));
  PutBigEndian32(checksum, &out);
  return out;
}

// Input bytes per deflate block of HuffmanOnlyStream, each with its own code.
constexpr size_t kHuffmanBlockBytes = size_t{1} << 16;

// A zlib stream of `data` coded as literals only: one dynamic Huffman block
// (RFC 1951, 3.2.7) per kHuffmanBlockBytes. The form of zlib's
// Z_HUFFMAN_ONLY output (whose blocks hold 16k literals), ~3x faster (see
// png_writer.h).
std::vector<uint8_t> HuffmanOnlyStream(const std::vector<uint8_t>& data) {
  // At most 15 bits per byte, and per block its end and a header.
  const size_t num_blocks = std::max<size_t>(1, (data.size() + kHuffmanBlockBytes - 1) / kHuffmanBlockBytes);
  return ZlibStream(data, 15 * data.size() + kMaxBlockOverheadBits * num_blocks, [&](BitWriter* writer) {
    size_t begin = 0;
    do {
      const size_t end = std::min(data.size(), begin + kHuffmanBlockBytes);
      std::vector<uint32_t> frequencies(257, 0);
      for (size_t i = begin; i < end; ++i) ++frequencies[data[i]];
      frequencies[kEndOfBlock] = 1;
      const HuffmanCode literals(frequencies, 15);
      PutDynamicHeader(end == data.size(), literals, writer);
      for (size_t i = begin; i < end; ++i) literals.Put(data[i], writer);
      literals.Put(kEndOfBlock, writer);
      begin = end;
    } while (begin < data.size());
  });
}

// Deflate's length symbols (RFC 1951, 3.2.5) by match length 3-258: the
// symbol's index above 257, its extra bits and their value.
struct LengthSymbol {
  uint8_t index, extra_bits;
  uint8_t extra;
};
constexpr std::array<LengthSymbol, 259> kLengthSymbols = [] {
  constexpr int kBase[29] = {3,  4,  5,  6,  7,  8,  9,  10, 11,  13,  15,  17,  19,  23, 27,
                             31, 35, 43, 51, 59, 67, 83, 99, 115, 131, 163, 195, 227, 258};
  constexpr int kExtraBits[29] = {0, 0, 0, 0, 0, 0, 0, 0, 1, 1, 1, 1, 2, 2, 2,
                                  2, 3, 3, 3, 3, 4, 4, 4, 4, 5, 5, 5, 5, 0};
  std::array<LengthSymbol, 259> table{};
  for (int length = 3; length <= 258; ++length) {
    int k = 28;
    while (kBase[k] > length) --k;
    table[length] = {static_cast<uint8_t>(k), static_cast<uint8_t>(kExtraBits[k]),
                     static_cast<uint8_t>(length - kBase[k])};
  }
  return table;
}();

// Symbols per deflate block of RunLengthStream, each block with its own code.
constexpr size_t kRunLengthBlockSymbols = size_t{1} << 15;

// A zlib stream of `data` with matches at distance one only, as zlib's
// Z_RLE finds them (greedily: a run of three or more repeats of the byte
// before, up to 258, is a match), in dynamic Huffman blocks of up to
// kRunLengthBlockSymbols symbols. ~2x faster than zlib's (see
// png_writer.h).
std::vector<uint8_t> RunLengthStream(const std::vector<uint8_t>& data) {
  // At most 15 bits per literal byte and 15 + 5 + 1 per run (of three
  // bytes or more), and per block its end and a header.
  const size_t max_blocks = data.size() / kRunLengthBlockSymbols + 1;
  return ZlibStream(data, 15 * data.size() + kMaxBlockOverheadBits * max_blocks, [&](BitWriter* writer) {
    // A block's symbols: a literal byte, or a run (kRun | its length).
    constexpr uint16_t kRun = 0x8000;
    std::vector<uint16_t> symbols;
    symbols.reserve(std::min(data.size(), kRunLengthBlockSymbols));
    const size_t n = data.size();
    size_t i = 0;
    do {
      symbols.clear();
      std::vector<uint32_t> frequencies(286, 0);
      while (i < n && symbols.size() < kRunLengthBlockSymbols) {
        size_t run = 0;
        if (i > 0) {
          // Repeats of data[i - 1] from i, eight bytes at a time.
          const size_t limit = std::min<size_t>(258, n - i);
          const uint64_t pattern = 0x0101010101010101ull * data[i - 1];
          while (run + 8 <= limit) {
            uint64_t word;
            std::memcpy(&word, data.data() + i + run, 8);
            const uint64_t differ = word ^ pattern;  // little-endian: the first byte lowest
            if (differ != 0) {
              run += static_cast<size_t>(std::countr_zero(differ)) / 8;
              break;
            }
            run += 8;
          }
          if (run + 8 > limit) {
            while (run < limit && data[i + run] == data[i - 1]) ++run;
          }
        }
        if (run >= 3) {
          symbols.push_back(static_cast<uint16_t>(kRun | run));
          ++frequencies[257 + kLengthSymbols[run].index];
          i += run;
        } else {
          symbols.push_back(data[i]);
          ++frequencies[data[i]];
          ++i;
        }
      }
      frequencies[kEndOfBlock] = 1;
      const HuffmanCode literals(frequencies, 15);
      PutDynamicHeader(i == n, literals, writer);
      for (const uint16_t symbol : symbols) {
        if (symbol & kRun) {
          const LengthSymbol& length = kLengthSymbols[symbol & ~kRun];
          literals.Put(257 + length.index, writer);
          writer->Put(length.extra, length.extra_bits);
          writer->Put(0, 1);  // distance code 0: distance one
        } else {
          literals.Put(symbol, writer);
        }
      }
      literals.Put(kEndOfBlock, writer);
    } while (i < n);
  });
}

// The zlib stream of `data`: HuffmanOnlyStream or RunLengthStream, else one
// deflate call.
std::vector<uint8_t> Compress(const std::vector<uint8_t>& data, const PngOptions& options) {
  if (options.compression_level > 0 && options.strategy == PngStrategy::kHuffmanOnly) return HuffmanOnlyStream(data);
  if (options.compression_level > 0 && options.strategy == PngStrategy::kRunLength) return RunLengthStream(data);
  // (Huffman-only and run-length arrive here at level 0 only, which stores
  // whatever the strategy.)
  const int strategy = options.strategy == PngStrategy::kDefault ? Z_DEFAULT_STRATEGY : Z_RLE;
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
