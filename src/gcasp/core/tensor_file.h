// Named float32 tensors in a safetensors file (https://github.com/huggingface/safetensors), the format of
// gcasp's network weights. The reader parses nothing but an 8-byte size and a JSON header and copies bytes, so
// a weights file is read without libtorch's archive importer (which runs a TorchScript parser over the file).
// The layout follows the format's specification (below).
//
// The layout: an unsigned little-endian 64-bit size N; N bytes of a JSON object mapping each tensor's name to
// {"dtype": "F32", "shape": [...], "data_offsets": [begin, end]} (offsets into the byte buffer that follows),
// with an optional "__metadata__" object of strings; then the byte buffer, row-major little-endian values.
#pragma once

#include <cstdint>
#include <filesystem>
#include <map>
#include <string>
#include <vector>

namespace gcasp {

// One float32 tensor: its name, its shape and its values in row-major order.
struct StoredTensor {
  std::string name;
  std::vector<int64_t> shape;
  std::vector<float> values;
};

struct TensorFile {
  std::vector<StoredTensor> tensors;  // as ReadTensorFile found them, in the order of their bytes
  std::map<std::string, std::string> metadata;
};

// Reads every tensor of the safetensors file `path`. Strict: besides the format's rules (the header inside the
// file and at most 100 MB, a JSON object starting with '{', no duplicate names, byte ranges inside the buffer
// that cover it without gaps or overlaps, a range's size that of its shape) it accepts only F32 tensors with
// finite values. Throws std::runtime_error "<path>: <what is wrong>".
TensorFile ReadTensorFile(const std::filesystem::path& path);

// Writes `file` as a safetensors file (tensors in the given order, the header padded with spaces to 8 bytes)
// under a temporary name, then renames it to `path`. Throws FileWriteError (core/file_util.h); aborts when a
// tensor's value count is not its shape's.
void WriteTensorFileAtomically(const std::filesystem::path& path, const TensorFile& file);

}  // namespace gcasp
