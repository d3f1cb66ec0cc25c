#include "gcasp/core/tensor_file.h"

#include <glog/logging.h>

#include <algorithm>
#include <bit>
#include <cmath>
#include <cstring>
#include <fstream>
#include <nlohmann/json.hpp>
#include <set>
#include <stdexcept>

#include "gcasp/core/file_util.h"

namespace gcasp {
namespace fs = std::filesystem;

static_assert(std::endian::native == std::endian::little, "safetensors' values are little-endian, as this host's");

namespace {

constexpr uint64_t kMaxHeaderBytes = uint64_t{100} << 20;  // the reference implementation's limit
constexpr size_t kMaxRank = 8;
constexpr uint64_t kMaxValues = uint64_t{1} << 58;  // 2^60 bytes of float32

[[noreturn]] void Fail(const fs::path& path, const std::string& what) {
  throw std::runtime_error(path.string() + ": " + what);
}

// The header's JSON. nlohmann::json keeps the last of duplicate keys; the format forbids them, so the parser's
// callback refuses any key already seen in the same object.
nlohmann::json ParseHeader(const fs::path& path, const std::string& text) {
  if (text.empty() || text[0] != '{') Fail(path, "safetensors header does not start with '{'");
  std::vector<std::set<std::string>> keys;
  auto refuse_duplicates = [&](int, nlohmann::json::parse_event_t event, nlohmann::json& value) {
    using Event = nlohmann::json::parse_event_t;
    if (event == Event::object_start) keys.emplace_back();
    if (event == Event::object_end) keys.pop_back();
    if (event == Event::key && !keys.back().insert(value.get<std::string>()).second) {
      Fail(path, "safetensors header has the key '" + value.get<std::string>() + "' twice");
    }
    return true;
  };
  try {
    return nlohmann::json::parse(text, refuse_duplicates);
  } catch (const nlohmann::json::exception& e) {
    Fail(path, std::string("safetensors header is not JSON: ") + e.what());
  }
}

// A non-negative JSON integer, or the error naming `what`.
uint64_t Unsigned(const fs::path& path, const nlohmann::json& value, const std::string& what) {
  if (!value.is_number_unsigned()) Fail(path, what + " is not a non-negative integer");
  return value.get<uint64_t>();
}

struct TensorEntry {
  std::string name;
  std::vector<int64_t> shape;
  uint64_t begin = 0, end = 0;
};

// One tensor's entry of the header, its byte range checked against its shape and the buffer's size.
TensorEntry ParseEntry(const fs::path& path, const std::string& name, const nlohmann::json& entry, uint64_t buffer) {
  const std::string where = "tensor '" + name + "'";
  if (!entry.is_object() || entry.size() != 3 || !entry.contains("dtype") || !entry.contains("shape") ||
      !entry.contains("data_offsets")) {
    Fail(path, where + " is not an object of dtype, shape and data_offsets");
  }
  const nlohmann::json& dtype = entry.at("dtype");
  if (!dtype.is_string() || dtype.get<std::string>() != "F32") {
    Fail(path, where + " has dtype " + dtype.dump() + "; gcasp's weights are F32");
  }
  const nlohmann::json& shape = entry.at("shape");
  if (!shape.is_array() || shape.size() > kMaxRank) Fail(path, where + ": shape is not an array of at most 8 sizes");
  TensorEntry result{name, {}, 0, 0};
  uint64_t count = 1;
  for (const nlohmann::json& size : shape) {
    const uint64_t n = Unsigned(path, size, where + ": a size of its shape");
    if (n > kMaxValues || (n > 0 && count > kMaxValues / n)) {  // before the product could overflow
      Fail(path, where + ": shape " + shape.dump() + " has more values than a file can hold");
    }
    count *= n;
    result.shape.push_back(static_cast<int64_t>(n));
  }
  const nlohmann::json& offsets = entry.at("data_offsets");
  if (!offsets.is_array() || offsets.size() != 2) Fail(path, where + ": data_offsets is not [begin, end]");
  result.begin = Unsigned(path, offsets[0], where + ": data_offsets[0]");
  result.end = Unsigned(path, offsets[1], where + ": data_offsets[1]");
  if (result.begin > result.end || result.end > buffer) {
    Fail(path, where + ": data_offsets " + offsets.dump() + " outside the data's " + std::to_string(buffer) + " bytes");
  }
  if (result.end - result.begin != count * sizeof(float)) {
    Fail(path, where + ": data_offsets " + offsets.dump() + " do not hold the " + std::to_string(count) +
                   " values of shape " + shape.dump());
  }
  return result;
}

std::map<std::string, std::string> ParseMetadata(const fs::path& path, const nlohmann::json& metadata) {
  if (!metadata.is_object()) Fail(path, "__metadata__ is not an object");
  std::map<std::string, std::string> result;
  for (const auto& [key, value] : metadata.items()) {
    if (!value.is_string()) Fail(path, "__metadata__ '" + key + "' is not a string");
    result[key] = value.get<std::string>();
  }
  return result;
}

// The entries in the order of their bytes, which must cover the buffer exactly (the format allows no holes: a
// file is then one thing only, and an aliased or dropped entry shows).
std::vector<TensorEntry> ParseEntries(const fs::path& path, const nlohmann::json& header, uint64_t buffer,
                                      std::map<std::string, std::string>& metadata) {
  std::vector<TensorEntry> entries;
  for (const auto& [name, entry] : header.items()) {
    if (name == "__metadata__") {
      metadata = ParseMetadata(path, entry);
    } else {
      entries.push_back(ParseEntry(path, name, entry, buffer));
    }
  }
  std::sort(entries.begin(), entries.end(), [](const TensorEntry& a, const TensorEntry& b) {
    return a.begin != b.begin ? a.begin < b.begin : a.end < b.end;
  });
  uint64_t covered = 0;
  for (const TensorEntry& e : entries) {
    if (e.begin != covered) {
      Fail(path, "tensor '" + e.name + "' starts at byte " + std::to_string(e.begin) + " of the data, not at " +
                     std::to_string(covered) + " (a gap or an overlap)");
    }
    covered = e.end;
  }
  if (covered != buffer) {
    Fail(path, "the tensors cover " + std::to_string(covered) + " of the data's " + std::to_string(buffer) + " bytes");
  }
  return entries;
}

}  // namespace

TensorFile ReadTensorFile(const fs::path& path) {
  std::error_code error;
  if (!fs::is_regular_file(path, error)) Fail(path, "not a regular file");
  const uint64_t file_size = fs::file_size(path, error);
  if (error) Fail(path, "cannot read: " + error.message());
  std::ifstream in(path, std::ios::binary);
  uint64_t header_size = 0;
  if (!in || file_size < sizeof(header_size) || !in.read(reinterpret_cast<char*>(&header_size), sizeof(header_size))) {
    Fail(path, "shorter than a safetensors file's 8-byte header size");
  }
  if (header_size > kMaxHeaderBytes || header_size > file_size - sizeof(header_size)) {
    Fail(path,
         "safetensors header of " + std::to_string(header_size) + " bytes in a file of " + std::to_string(file_size));
  }
  std::string header_text(header_size, '\0');
  if (!in.read(header_text.data(), static_cast<std::streamsize>(header_size))) Fail(path, "cannot read its header");
  const nlohmann::json header = ParseHeader(path, header_text);
  const uint64_t buffer = file_size - sizeof(header_size) - header_size;
  TensorFile result;
  const std::vector<TensorEntry> entries = ParseEntries(path, header, buffer, result.metadata);
  for (const TensorEntry& e : entries) {
    StoredTensor& tensor = result.tensors.emplace_back();
    tensor.name = e.name;
    tensor.shape = e.shape;
    tensor.values.resize((e.end - e.begin) / sizeof(float));
    if (tensor.values.empty()) continue;
    if (!in.read(reinterpret_cast<char*>(tensor.values.data()), static_cast<std::streamsize>(e.end - e.begin))) {
      Fail(path, "truncated in tensor '" + e.name + "'");
    }
    const auto bad =
        std::find_if(tensor.values.begin(), tensor.values.end(), [](float v) { return !std::isfinite(v); });
    if (bad != tensor.values.end()) {
      Fail(path, "tensor '" + e.name + "' holds " + std::to_string(*bad) + " at index " +
                     std::to_string(bad - tensor.values.begin()));
    }
  }
  return result;
}

void WriteTensorFileAtomically(const fs::path& path, const TensorFile& file) {
  nlohmann::json header = nlohmann::json::object();
  if (!file.metadata.empty()) header["__metadata__"] = file.metadata;
  uint64_t offset = 0;
  for (const StoredTensor& tensor : file.tensors) {
    int64_t count = 1;
    for (const int64_t n : tensor.shape) count *= n;
    CHECK_EQ(count, static_cast<int64_t>(tensor.values.size())) << "tensor '" << tensor.name << "'";
    CHECK(!header.contains(tensor.name)) << "tensor '" << tensor.name << "' twice";
    const uint64_t bytes = tensor.values.size() * sizeof(float);
    header[tensor.name] = {{"dtype", "F32"}, {"shape", tensor.shape}, {"data_offsets", {offset, offset + bytes}}};
    offset += bytes;
  }
  std::string text = header.dump();
  text.resize((text.size() + 7) / 8 * 8, ' ');
  const uint64_t header_size = text.size();
  WriteAtomically(path, [&](const fs::path& temporary) {
    FileSink out(temporary, path);
    out.Write(&header_size, sizeof(header_size));
    out.Write(text);
    for (const StoredTensor& tensor : file.tensors) {
      if (!tensor.values.empty()) out.Write(tensor.values.data(), tensor.values.size() * sizeof(float));
    }
    out.Close();
  });
}

}  // namespace gcasp
