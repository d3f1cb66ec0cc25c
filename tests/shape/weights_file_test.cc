// Weights files (internal header shape/weights_file.h): a network's tensors saved and read back exactly, each
// mismatch with the architecture named, and the libtorch archives of older model folders converted.
#include "gcasp/shape/weights_file.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "gcasp/core/tensor_file.h"
#include "support/test_data.h"

namespace gcasp {
namespace {

namespace fs = std::filesystem;
using ::testing::HasSubstr;

class WeightsFileTest : public ::testing::Test {
 protected:
  void SetUp() override { dir_ = testing::MakeTempDir("weights_file"); }
  void TearDown() override { fs::remove_all(dir_); }

  // The error ReadWeights gives for `tensors` (zero tensors of the shapes asked for: w [4, 3], b [4]).
  std::string ErrorOf(const fs::path& path) {
    const NamedTensors tensors = {{"w", torch::zeros({4, 3})}, {"b", torch::zeros({4})}};
    try {
      ReadWeights(path, tensors);
    } catch (const std::runtime_error& e) {
      return e.what();
    }
    return "no error";
  }
  fs::path Write(const std::string& name, const std::vector<StoredTensor>& tensors) {
    WriteTensorFileAtomically(dir_ / name, TensorFile{tensors, {}});
    return dir_ / name;
  }

  fs::path dir_;
};

TEST_F(WeightsFileTest, SavedTensorsReadBackExactly) {
  torch::manual_seed(3);
  const NamedTensors saved = {{"w", torch::randn({4, 3})}, {"b", torch::randn({4})}};
  SaveWeights(dir_ / "weights.safetensors", saved);
  const NamedTensors read = {{"w", torch::zeros({4, 3})}, {"b", torch::zeros({4})}};
  ReadWeights(dir_ / "weights.safetensors", read);
  EXPECT_TRUE(torch::equal(read[0].second, saved[0].second));
  EXPECT_TRUE(torch::equal(read[1].second, saved[1].second));
}

TEST_F(WeightsFileTest, EachMismatchWithTheArchitectureIsNamed) {
  const StoredTensor w{"w", {4, 3}, std::vector<float>(12, 1.0f)}, b{"b", {4}, std::vector<float>(4, 2.0f)};
  EXPECT_EQ(ErrorOf(Write("ok", {w, b})), "no error");
  const fs::path missing = Write("missing", {w});
  EXPECT_EQ(ErrorOf(missing), missing.string() + ": tensor 'b' missing");
  const fs::path other = Write("other", {{"w", {3, 4}, w.values}, b});
  EXPECT_EQ(ErrorOf(other), other.string() + ": tensor 'w' has shape [3, 4], the manifest's architecture needs [4, 3]");
  const fs::path extra = Write("extra", {w, b, {"c", {1}, {0.0f}}});
  EXPECT_EQ(ErrorOf(extra), extra.string() + ": tensor 'c' is not part of the manifest's architecture");
  std::ofstream(dir_ / "text") << "not weights";
  EXPECT_EQ(ErrorOf(dir_ / "text").rfind((dir_ / "text").string() + ": ", 0), 0u);
  EXPECT_THAT(ErrorOf(dir_ / "text"), HasSubstr("header"));
  EXPECT_THROW(LoadWeightsFile(dir_ / "ok", std::string(64, '0'), {}), std::runtime_error);
}

// The weights.pt of version-1 model folders: every tensor carried over bit for bit, in the archive's order.
TEST_F(WeightsFileTest, ConvertsALibtorchArchive) {
  torch::manual_seed(5);
  const NamedTensors tensors = {{"fine.0.weight", torch::randn({8, 3})}, {"latent_mu", torch::randn({2, 4})}};
  torch::serialize::OutputArchive archive;
  for (const auto& [name, tensor] : tensors) archive.write(name, tensor);
  archive.save_to((dir_ / "weights.pt").string());
  ConvertLibtorchWeights(dir_ / "weights.pt", dir_ / "weights.safetensors");
  const TensorFile file = ReadTensorFile(dir_ / "weights.safetensors");
  ASSERT_EQ(file.tensors.size(), 2u);
  const NamedTensors read = {{"fine.0.weight", torch::zeros({8, 3})}, {"latent_mu", torch::zeros({2, 4})}};
  ReadWeights(dir_ / "weights.safetensors", read);
  for (size_t i = 0; i < 2; ++i) EXPECT_TRUE(torch::equal(read[i].second, tensors[i].second)) << tensors[i].first;
  // Not an archive (a file the old reader's fuzzing found libtorch to throw torch::jit::ErrorReport on, too).
  for (const fs::path bad :
       {fs::path(GCASP_SOURCE_DIR) / "tests/fuzz/corpus/weights/regression-torchscript-error-report",
        dir_ / "weights.safetensors"}) {
    try {
      ConvertLibtorchWeights(bad, dir_ / "out.safetensors");
      ADD_FAILURE() << bad;
    } catch (const std::runtime_error& e) {
      EXPECT_EQ(std::string(e.what()).rfind(bad.string() + ": not a libtorch archive of float32 tensors: ", 0), 0u)
          << e.what();
    }
  }
  EXPECT_FALSE(fs::exists(dir_ / "out.safetensors"));
}

}  // namespace
}  // namespace gcasp
