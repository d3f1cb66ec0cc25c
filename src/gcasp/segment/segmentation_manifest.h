// The manifest.json of a segmentation network folder (SegmentationModel::Save writes it, ::Load reads it),
// read without libtorch: tests/fuzz links this file alone.
#pragma once

#include <filesystem>
#include <string>

#include "gcasp/segment/segmentation_model.h"

namespace gcasp {

inline constexpr const char* kSegmentationManifestFormat = "gcasp-segmentation-model";
// Version 2: the weights in a safetensors file (version 1: a libtorch archive; `gcasp model upgrade` converts).
inline constexpr int kSegmentationManifestVersion = 2;
inline constexpr const char* kSegmentationWeightsFile = "weights.safetensors";

struct SegmentationManifest {
  SegmentationArchitecture architecture;  // checked
  // The weights file: a file name in the network's folder (never a path out of it).
  std::filesystem::path weights;
  std::string weights_sha256;
  // As written; its weights_sha256 is left empty (Load sets it once the weights match).
  SegmentationProvenance provenance;
};

// Reads and checks <dir>/manifest.json. Throws std::runtime_error naming the file and the field when it is
// missing, not JSON, of another format or version, or has a missing, mistyped or out-of-range field.
SegmentationManifest ReadSegmentationManifest(const std::filesystem::path& dir);

}  // namespace gcasp
