// The manifest.json of a shape model folder (ShapeModel::Save writes it, ShapeModel::Load reads it), read
// without libtorch: tests/fuzz links this file alone.
#pragma once

#include <filesystem>
#include <string>
#include <vector>

#include "gcasp/core/category.h"
#include "gcasp/shape/shape_model.h"

namespace gcasp {

inline constexpr const char* kShapeModelManifestFormat = "gcasp-shape-model";
// Version 2: the weights in a safetensors file (version 1: a libtorch archive; `gcasp model upgrade` converts).
inline constexpr int kShapeModelManifestVersion = 2;
inline constexpr const char* kShapeModelWeightsFile = "weights.safetensors";

struct ShapeModelManifest {
  Category category = Category::kBottle;
  ShapeModelArchitecture architecture;  // checked
  // The weights file: a file name in the model's folder (never a path out of it).
  std::filesystem::path weights;
  std::string weights_sha256;
  std::vector<std::string> training_shape_ids;
  // As written; its weights_sha256 is left empty (Load sets it once the weights match).
  ShapeModelProvenance provenance;
};

// Reads and checks <dir>/manifest.json. Throws std::runtime_error naming the file and the field when it is
// missing, not JSON, of another format or version, or has a missing, mistyped or out-of-range field.
ShapeModelManifest ReadShapeModelManifest(const std::filesystem::path& dir);

// The part of both manifest readers (this one and segment/segmentation_manifest.cc) that checks the format version
// of the manifest in `dir`: throws std::runtime_error "<dir>/manifest.json: version ..." unless `version` is
// `current`, for version 1 (libtorch weights) with the `gcasp model upgrade` command that converts it.
void CheckModelManifestVersion(const std::filesystem::path& dir, int version, int current);

}  // namespace gcasp
