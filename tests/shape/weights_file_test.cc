// Weights files (internal header shape/weights_file.h): what the weights fuzzer found must give an error naming
// the file, not another exception or an abort.
#include "gcasp/shape/weights_file.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "support/test_data.h"

namespace gcasp {
namespace {

namespace fs = std::filesystem;

const NamedTensors& FuzzerTensors() {  // those of tests/fuzz/weights_fuzzer.cc
  static const NamedTensors tensors = {{"w", torch::zeros({4, 3})}, {"b", torch::zeros({4})}};
  return tensors;
}

std::string ErrorOf(const fs::path& path) {
  try {
    ReadWeightsArchive(path, FuzzerTensors());
  } catch (const std::runtime_error& e) {
    return e.what();
  }
  return "";
}

// Found by tests/fuzz/weights_fuzzer in its first minute: an archive whose code/__torch__.py is not TorchScript
// makes libtorch throw torch::jit::ErrorReport, a std::exception that is not a c10::Error; it escaped the reader
// without the file's name.
TEST(WeightsFile, EveryRegressionInputOfTheFuzzerNamesTheFile) {
  const fs::path corpus = fs::path(GCASP_SOURCE_DIR) / "tests/fuzz/corpus/weights";
  int regressions = 0;
  for (const auto& entry : fs::directory_iterator(corpus)) {
    if (entry.path().filename().string().rfind("regression-", 0) != 0) continue;
    ++regressions;
    EXPECT_EQ(ErrorOf(entry.path()).rfind(entry.path().string() + ": ", 0), 0u) << entry.path();
  }
  EXPECT_GE(regressions, 1);
}

TEST(WeightsFile, ReadsTheTensorsAndNamesWhatIsWrong) {
  const fs::path corpus = fs::path(GCASP_SOURCE_DIR) / "tests/fuzz/corpus/weights";
  const NamedTensors tensors = {{"w", torch::zeros({4, 3})}, {"b", torch::zeros({4})}};
  ReadWeightsArchive(corpus / "valid.pt", tensors);
  EXPECT_TRUE(torch::equal(tensors[0].second, torch::arange(12, torch::kFloat32).view({4, 3})));
  EXPECT_TRUE(torch::equal(tensors[1].second, torch::ones({4})));
  EXPECT_EQ(ErrorOf(corpus / "missing.pt"), (corpus / "missing.pt").string() + ": tensor 'b' missing");
  EXPECT_EQ(ErrorOf(corpus / "other_shape.pt"), (corpus / "other_shape.pt").string() +
                                                    ": tensor 'w' has shape [3, 4] (Float), the manifest's "
                                                    "architecture needs [4, 3] (Float)");
  EXPECT_NE(ErrorOf(corpus / "other_type.pt").find("(Double), the manifest's architecture needs [4, 3] (Float)"),
            std::string::npos);
  const fs::path dir = testing::MakeTempDir("weights_file");
  std::ofstream(dir / "text.pt") << "not an archive";
  EXPECT_EQ(ErrorOf(dir / "text.pt").rfind((dir / "text.pt").string() + ": not a libtorch archive: ", 0), 0u);
  EXPECT_THROW(LoadWeightsFile(dir / "text.pt", std::string(64, '0'), FuzzerTensors()), std::runtime_error);
  fs::remove_all(dir);
}

}  // namespace
}  // namespace gcasp
