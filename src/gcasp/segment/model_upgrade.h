// Model folders written before manifest version 2, when the weights were a libtorch archive (weights.pt), rewritten
// in today's format: the same tensors as weights.safetensors (core/tensor_file.h), the manifest at version 2. In
// segment/ because it upgrades both kinds of model folder (shape/ and segment/) and the link between them.
#pragma once

#include <filesystem>
#include <string>
#include <vector>

namespace gcasp {

struct ModelUpgrade {
  std::filesystem::path dir;  // the model folder
  std::string old_sha256;     // of the libtorch archive
  std::string new_sha256;     // of weights.safetensors
};

struct ModelUpgradeSummary {
  std::vector<ModelUpgrade> upgraded;
  std::vector<std::filesystem::path> current;  // already at version 2, left as they are
};

// Upgrades every model folder of `models_root` (the folders with a manifest.json: `models_root` itself, its
// subfolders and theirs, as assets/models/shape/<category> and assets/models/segment) whose manifest is version 1. Per
// folder: the archive's sha256 is checked against the manifest's, its tensors are written as weights.safetensors, the
// manifest gets version 2, the new file and sha256, `weights.converted_from_sha256` and a sentence in its notes;
// the model is then loaded as every command loads it, and only then the archive removed (when loading fails, the
// old manifest is put back and the error thrown). The segmentation network's `shape_models_sha256` follows the
// shape models' conversion (found in their manifests, this run's or an earlier one's). Throws std::runtime_error
// naming the file when a manifest is not a gcasp model manifest or its archive differs from its sha256.
ModelUpgradeSummary UpgradeModelFolders(const std::filesystem::path& models_root);

}  // namespace gcasp
