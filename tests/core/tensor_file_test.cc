// Safetensors files (core/tensor_file.h): what the writer writes the reader reads back bit for bit, the layout is
// the format's (another writer's layout reads too), and each rule of the format broken gives
// an error naming the file and the rule.
#include "gcasp/core/tensor_file.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <fstream>
#include <limits>

#include "gcasp/core/file_util.h"
#include "support/test_data.h"

namespace gcasp {
namespace {

namespace fs = std::filesystem;
using ::testing::HasSubstr;

class TensorFileTest : public ::testing::Test {
 protected:
  void SetUp() override { dir_ = testing::MakeTempDir("tensor_file"); }
  void TearDown() override { fs::remove_all(dir_); }

  // A file of the 8-byte size of `header`, `header` and `data`.
  fs::path Write(const std::string& name, const std::string& header, const std::string& data) {
    const uint64_t size = header.size();
    std::string bytes(reinterpret_cast<const char*>(&size), sizeof(size));
    bytes += header + data;
    WriteTextAtomically(dir_ / name, bytes);
    return dir_ / name;
  }
  // The error ReadTensorFile gives, without the "<path>: " it must start with.
  std::string ErrorOf(const fs::path& path) {
    try {
      ReadTensorFile(path);
    } catch (const std::runtime_error& e) {
      const std::string what = e.what();
      EXPECT_EQ(what.rfind(path.string() + ": ", 0), 0u) << what;
      return what.substr(std::min(what.size(), path.string().size() + 2));
    }
    return "no error";
  }
  static std::string Floats(std::initializer_list<float> values) {
    return std::string(reinterpret_cast<const char*>(std::data(values)), values.size() * sizeof(float));
  }

  fs::path dir_;
};

TEST_F(TensorFileTest, WhatIsWrittenReadsBackBitForBit) {
  TensorFile file;
  file.metadata = {{"format", "pt"}};
  file.tensors.push_back({"w", {2, 3}, {1.5f, -0.0f, 1e-38f, 3.0f, std::numeric_limits<float>::max(), 7.25f}});
  file.tensors.push_back({"b", {3}, {0.1f, 0.2f, 0.3f}});
  file.tensors.push_back({"empty", {0, 4}, {}});
  file.tensors.push_back({"scalar", {}, {42.0f}});
  WriteTensorFileAtomically(dir_ / "t.safetensors", file);
  const TensorFile read = ReadTensorFile(dir_ / "t.safetensors");
  EXPECT_EQ(read.metadata, file.metadata);
  ASSERT_EQ(read.tensors.size(), 4u);
  for (size_t i = 0; i < 4; ++i) {
    const StoredTensor& a = file.tensors[i];
    const auto it = std::find_if(read.tensors.begin(), read.tensors.end(), [&](auto& t) { return t.name == a.name; });
    ASSERT_NE(it, read.tensors.end()) << a.name;
    EXPECT_EQ(it->shape, a.shape) << a.name;
    ASSERT_EQ(it->values.size(), a.values.size()) << a.name;
    const size_t bytes = a.values.size() * sizeof(float);
    EXPECT_TRUE(bytes == 0 || std::memcmp(it->values.data(), a.values.data(), bytes) == 0) << a.name;
  }
  // The layout: the header's size, then a JSON object padded with spaces to a multiple of 8 bytes.
  const std::string bytes = ReadTextFile(dir_ / "t.safetensors");
  uint64_t header_size = 0;
  std::memcpy(&header_size, bytes.data(), 8);
  EXPECT_EQ(header_size % 8, 0u);
  EXPECT_EQ(bytes.size(), 8 + header_size + (6 + 3 + 1) * sizeof(float));
  EXPECT_EQ(bytes[8], '{');
  EXPECT_THAT(bytes.substr(8, header_size), HasSubstr(R"("w":{"data_offsets":[0,24],"dtype":"F32","shape":[2,3]})"));
}

// A file as other writers lay it out (the format's README): the header's keys in another order than the tensors'
// bytes, the header padded with spaces, no metadata.
TEST_F(TensorFileTest, ReadsTheFormatsLayoutInAnyKeyOrder) {
  const std::string header =
      R"({"b":{"dtype":"F32","shape":[1],"data_offsets":[16,20]},"w":{"dtype":"F32","shape":[2,2],"data_offsets":[0,16]}})";
  const fs::path path =
      Write("other.safetensors", header + std::string((8 - header.size() % 8) % 8, ' '), Floats({1, 2, 3, 4, 0.5f}));
  const TensorFile read = ReadTensorFile(path);
  ASSERT_EQ(read.tensors.size(), 2u);
  EXPECT_EQ(read.tensors[0].name, "w");  // in the order of their bytes
  EXPECT_EQ(read.tensors[0].shape, (std::vector<int64_t>{2, 2}));
  EXPECT_EQ(read.tensors[0].values, (std::vector<float>{1, 2, 3, 4}));
  EXPECT_EQ(read.tensors[1].name, "b");
  EXPECT_EQ(read.tensors[1].values, (std::vector<float>{0.5f}));
  EXPECT_TRUE(read.metadata.empty());
}

TEST_F(TensorFileTest, EachRuleBrokenIsNamed) {
  const std::string w = R"("w":{"dtype":"F32","shape":[2],"data_offsets":[0,8]})";
  EXPECT_EQ(ErrorOf(Write("short", "", "")), "safetensors header does not start with '{'");
  WriteTextAtomically(dir_ / "tiny", "abc");
  EXPECT_EQ(ErrorOf(dir_ / "tiny"), "shorter than a safetensors file's 8-byte header size");
  EXPECT_EQ(ErrorOf(dir_), "not a regular file");
  std::string huge(8, '\xff');
  WriteTextAtomically(dir_ / "huge", huge + "{}");
  EXPECT_EQ(ErrorOf(dir_ / "huge"), "safetensors header of 18446744073709551615 bytes in a file of 10");
  EXPECT_EQ(ErrorOf(Write("array", "[1]", "")), "safetensors header does not start with '{'");
  EXPECT_THAT(ErrorOf(Write("json", "{\"w\":", "")), HasSubstr("safetensors header is not JSON: "));
  EXPECT_EQ(ErrorOf(Write("twice", "{" + w + "," + w + "}", Floats({1, 2}))),
            "safetensors header has the key 'w' twice");
  EXPECT_EQ(ErrorOf(Write("f16", R"({"w":{"dtype":"F16","shape":[4],"data_offsets":[0,8]}})", Floats({1, 2}))),
            "tensor 'w' has dtype \"F16\"; gcasp's weights are F32");
  EXPECT_EQ(ErrorOf(Write("extra", R"({"w":{"dtype":"F32","shape":[2],"data_offsets":[0,8],"x":1}})", Floats({1, 2}))),
            "tensor 'w' is not an object of dtype, shape and data_offsets");
  EXPECT_EQ(ErrorOf(Write("neg", R"({"w":{"dtype":"F32","shape":[-2],"data_offsets":[0,8]}})", Floats({1, 2}))),
            "tensor 'w': a size of its shape is not a non-negative integer");
  EXPECT_EQ(ErrorOf(Write("big", R"({"w":{"dtype":"F32","shape":[4294967296,4294967296],"data_offsets":[0,8]}})",
                          Floats({1, 2}))),
            "tensor 'w': shape [4294967296,4294967296] has more values than a file can hold");
  EXPECT_EQ(ErrorOf(Write("size", R"({"w":{"dtype":"F32","shape":[3],"data_offsets":[0,8]}})", Floats({1, 2}))),
            "tensor 'w': data_offsets [0,8] do not hold the 3 values of shape [3]");
  EXPECT_EQ(ErrorOf(Write("past", R"({"w":{"dtype":"F32","shape":[4],"data_offsets":[0,16]}})", Floats({1, 2}))),
            "tensor 'w': data_offsets [0,16] outside the data's 8 bytes");
  EXPECT_EQ(ErrorOf(Write("gap", "{" + w + "}", Floats({1, 2, 3}))), "the tensors cover 8 of the data's 12 bytes");
  EXPECT_EQ(
      ErrorOf(Write("overlap", "{" + w + R"(,"v":{"dtype":"F32","shape":[1],"data_offsets":[4,8]}})", Floats({1, 2}))),
      "tensor 'v' starts at byte 4 of the data, not at 8 (a gap or an overlap)");
  EXPECT_EQ(ErrorOf(Write("meta", "{" + w + R"(,"__metadata__":{"epochs":3}})", Floats({1, 2}))),
            "__metadata__ 'epochs' is not a string");
  EXPECT_EQ(ErrorOf(Write("nan", "{" + w + "}", Floats({1, std::nanf("")}))), "tensor 'w' holds nan at index 1");
}

}  // namespace
}  // namespace gcasp
