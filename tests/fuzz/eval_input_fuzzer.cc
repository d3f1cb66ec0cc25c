// The benchmark input of gcasp eval (eval/eval_input.h): frames of ground truth and predictions.
#include <cstdint>

#include "fuzz_util.h"
#include "gcasp/eval/eval_input.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  const std::filesystem::path path = gcasp::fuzz::ScratchDir() / "frames.json";
  gcasp::fuzz::WriteFile(path, gcasp::fuzz::AsText(data, size));
  try {
    const std::vector<gcasp::EvalFrame> frames = gcasp::ReadEvalFrames(path);
  } catch (const std::runtime_error& e) {
    gcasp::fuzz::CheckNamesFile(e, path);
  }
  return 0;
}
