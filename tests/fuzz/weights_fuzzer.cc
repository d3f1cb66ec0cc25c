// A network's weights file: the input is the file, read as a safetensors file (core/tensor_file.h) as both model
// loaders read theirs once its sha256 matched the manifest's (shape/weights_file.cc then only maps names to
// tensors). gcasp's own parser, without libtorch: every rejection must be an error naming the file.
#include <cstdint>
#include <cstdio>
#include <cstdlib>

#include "fuzz_util.h"
#include "gcasp/core/tensor_file.h"

namespace {

// The seeds of corpus/weights (GCASP_FUZZ_WRITE_SEEDS=DIR weights_fuzzer writes them there and exits): two
// tensors with metadata, a scalar and an empty tensor, none.
void WriteSeeds(const std::filesystem::path& dir) {
  gcasp::TensorFile two;
  two.metadata = {{"format", "pt"}};
  two.tensors.push_back({"w", {4, 3}, {0, 1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 11}});
  two.tensors.push_back({"b", {4}, {1, 1, 1, 1}});
  gcasp::WriteTensorFileAtomically(dir / "valid.safetensors", two);
  gcasp::TensorFile odd;
  odd.tensors.push_back({"scalar", {}, {2.5f}});
  odd.tensors.push_back({"empty", {0, 7}, {}});
  gcasp::WriteTensorFileAtomically(dir / "scalar_and_empty.safetensors", odd);
  gcasp::WriteTensorFileAtomically(dir / "empty.safetensors", {});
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
  const std::filesystem::path path = gcasp::fuzz::ScratchDir() / "weights.safetensors";
  gcasp::fuzz::WriteFile(path, gcasp::fuzz::AsText(data, size));
  try {
    const gcasp::TensorFile file = gcasp::ReadTensorFile(path);
    size_t values = 0;
    for (const gcasp::StoredTensor& tensor : file.tensors) {
      int64_t count = 1;
      for (const int64_t n : tensor.shape) count *= n;
      if (count != static_cast<int64_t>(tensor.values.size())) std::abort();  // a shape the values do not fill
      values += tensor.values.size();
    }
    if (values * sizeof(float) > size) std::abort();  // more values than the file's bytes
  } catch (const std::runtime_error& e) {
    gcasp::fuzz::CheckNamesFile(e, path);
  }
  return 0;
}
