// manifest.json of the segmentation network's folder (segment/segmentation_manifest.h): what SegmentationModel::Load
// reads before the weights.
#include <cstdint>

#include "fuzz_util.h"
#include "gcasp/segment/segmentation_manifest.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  const std::filesystem::path dir = gcasp::fuzz::ScratchDir() / "segmentation";
  gcasp::fuzz::WriteFile(dir / "manifest.json", gcasp::fuzz::AsText(data, size));
  try {
    const gcasp::SegmentationManifest manifest = gcasp::ReadSegmentationManifest(dir);
  } catch (const std::runtime_error& e) {
    gcasp::fuzz::CheckNamesFile(e, dir / "manifest.json");
  }
  return 0;
}
