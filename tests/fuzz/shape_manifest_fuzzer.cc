// manifest.json of a shape model folder (shape/shape_manifest.h): what ShapeModel::Load reads before the weights.
#include <cstdint>

#include "fuzz_util.h"
#include "gcasp/shape/shape_manifest.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  const std::filesystem::path dir = gcasp::fuzz::ScratchDir() / "shape";
  gcasp::fuzz::WriteFile(dir / "manifest.json", gcasp::fuzz::AsText(data, size));
  try {
    const gcasp::ShapeModelManifest manifest = gcasp::ReadShapeModelManifest(dir);
  } catch (const std::runtime_error& e) {
    gcasp::fuzz::CheckNamesFile(e, dir / "manifest.json");
  }
  return 0;
}
