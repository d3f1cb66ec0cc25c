// A network's weights file (shape/weights_file.h): the input is the file, read as an archive of two tensors ("w",
// float [4, 3]; "b", float [4]), as both model loaders read theirs once its sha256 matched the manifest's. libtorch
// parses it (a zip of pickled records); gcasp must turn every rejection into an error naming the file.
#include <cstdint>
#include <cstdio>
#include <cstdlib>

#include "fuzz_util.h"
#include "gcasp/shape/weights_file.h"

namespace {

// The seeds of corpus/weights (GCASP_FUZZ_WRITE_SEEDS=DIR weights_fuzzer writes them there and exits): the two
// tensors, one of another shape, one of another type, one missing, none.
void WriteSeeds(const std::filesystem::path& dir) {
  std::filesystem::create_directories(dir);
  auto write = [&](const char* name, const gcasp::NamedTensors& tensors) {
    torch::serialize::OutputArchive archive;
    for (const auto& [key, tensor] : tensors) archive.write(key, tensor);
    archive.save_to((dir / name).string());
  };
  const torch::Tensor w = torch::arange(12, torch::kFloat32).view({4, 3}), b = torch::ones({4});
  write("valid.pt", {{"w", w}, {"b", b}});
  write("other_shape.pt", {{"w", w.view({3, 4})}, {"b", b}});
  write("other_type.pt", {{"w", w.to(torch::kFloat64)}, {"b", b}});
  write("missing.pt", {{"w", w}});
  write("empty.pt", {});
}

}  // namespace

extern "C" int LLVMFuzzerInitialize(int*, char***) {
  if (const char* dir = std::getenv("GCASP_FUZZ_WRITE_SEEDS")) {
    WriteSeeds(dir);
    std::exit(0);
  }
  return 0;
}

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  const std::filesystem::path path = gcasp::fuzz::ScratchDir() / "weights.pt";
  gcasp::fuzz::WriteFile(path, gcasp::fuzz::AsText(data, size));
  static const gcasp::NamedTensors tensors = {{"w", torch::zeros({4, 3})}, {"b", torch::zeros({4})}};
  try {
    gcasp::ReadWeightsArchive(path, tensors);
  } catch (const std::runtime_error& e) {
    gcasp::fuzz::CheckNamesFile(e, path);
  }
  return 0;
}
