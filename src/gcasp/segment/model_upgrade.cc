#include "gcasp/segment/model_upgrade.h"

#include <glog/logging.h>

#include <map>
#include <nlohmann/json.hpp>
#include <stdexcept>

#include "gcasp/core/file_util.h"
#include "gcasp/core/json_file.h"
#include "gcasp/segment/segmentation_manifest.h"
#include "gcasp/segment/segmentation_model.h"
#include "gcasp/shape/shape_manifest.h"
#include "gcasp/shape/shape_model.h"
#include "gcasp/shape/weights_file.h"

namespace gcasp {
namespace fs = std::filesystem;

namespace {

struct Folder {
  fs::path dir;
  std::string manifest_text;  // as read, put back if the upgrade fails
  nlohmann::json manifest;
  bool segmentation = false;
  fs::path archive;  // the version-1 weights, once Convert has read the manifest
};

// The model folders of `root` (itself, its subfolders and theirs), shape models first (the segmentation network's
// upgrade needs theirs).
std::vector<Folder> FindFolders(const fs::path& root) {
  if (!fs::is_directory(root)) throw std::runtime_error(root.string() + ": not a folder of models");
  std::vector<fs::path> dirs;
  if (fs::exists(root / "manifest.json")) dirs.push_back(root);
  for (auto it = fs::recursive_directory_iterator(root); it != fs::recursive_directory_iterator(); ++it) {
    if (it.depth() >= 1) it.disable_recursion_pending();  // <root>/<kind>/<model>/ at the deepest
    if (it->is_directory() && fs::exists(it->path() / "manifest.json")) dirs.push_back(it->path());
  }
  std::sort(dirs.begin(), dirs.end());
  std::vector<Folder> folders;
  for (const fs::path& dir : dirs) {
    const fs::path path = dir / "manifest.json";
    std::string text = ReadTextFile(path);
    nlohmann::json manifest = ParseJsonFile(path, text);
    Folder folder{dir, std::move(text), std::move(manifest), false, {}};
    const nlohmann::json format =
        folder.manifest.is_object() ? folder.manifest.value("format", nlohmann::json()) : nlohmann::json();
    if (format == kSegmentationManifestFormat) {
      folder.segmentation = true;
    } else if (format != kShapeModelManifestFormat) {
      throw std::runtime_error(path.string() + ": not a gcasp model manifest (format " + format.dump() + ")");
    }
    folders.push_back(std::move(folder));
  }
  std::stable_sort(folders.begin(), folders.end(),
                   [](const Folder& a, const Folder& b) { return !a.segmentation && b.segmentation; });
  return folders;
}

// Converts one version-1 folder's weights and rewrites its manifest (not yet checked by loading).
ModelUpgrade Convert(Folder& folder, const std::map<std::string, std::string>& shape_sha_after) {
  const fs::path manifest_path = folder.dir / "manifest.json";
  nlohmann::json& manifest = folder.manifest;
  try {
    const std::string file = manifest.at("weights").at("file").get<std::string>();
    folder.archive = folder.dir / fs::path(file).filename();
    ModelUpgrade upgrade{folder.dir, manifest.at("weights").at("sha256").get<std::string>(), ""};
    if (Sha256OfFile(folder.archive) != upgrade.old_sha256) {
      throw std::runtime_error(folder.archive.string() + ": sha256 differs from the manifest's " + upgrade.old_sha256);
    }
    const char* weights_file = folder.segmentation ? kSegmentationWeightsFile : kShapeModelWeightsFile;
    ConvertLibtorchWeights(folder.archive, folder.dir / weights_file);
    upgrade.new_sha256 = Sha256OfFile(folder.dir / weights_file);
    manifest["version"] = folder.segmentation ? kSegmentationManifestVersion : kShapeModelManifestVersion;
    manifest["weights"] = {
        {"file", weights_file}, {"sha256", upgrade.new_sha256}, {"converted_from_sha256", upgrade.old_sha256}};
    std::string notes = manifest.at("training").value("notes", "");
    notes += std::string(notes.empty() ? "" : " ") + "Weights converted from the libtorch archive " + file +
             " (sha256 " + upgrade.old_sha256 + ") by `gcasp model upgrade`.";
    manifest["training"]["notes"] = notes;
    if (folder.segmentation) {
      for (auto& [category, sha] : manifest.at("shape_models_sha256").items()) {
        const auto it = shape_sha_after.find(sha.get<std::string>());
        if (it != shape_sha_after.end()) sha = it->second;
      }
    }
    return upgrade;
  } catch (const nlohmann::json::exception& e) {
    throw std::runtime_error(manifest_path.string() + ": bad manifest: " + e.what());
  }
}

// Loads the upgraded folder as the commands do; puts the old manifest back and removes the new weights when that
// fails, removes the archive when it does not.
void CheckOrRollBack(const Folder& folder) {
  const fs::path manifest_path = folder.dir / "manifest.json";
  WriteTextAtomically(manifest_path, folder.manifest.dump(2) + "\n");
  try {
    if (folder.segmentation) {
      SegmentationModel::Load(folder.dir);
    } else {
      ShapeModel::Load(folder.dir);
    }
  } catch (const std::exception&) {
    WriteTextAtomically(manifest_path, folder.manifest_text);
    fs::remove(folder.dir / (folder.segmentation ? kSegmentationWeightsFile : kShapeModelWeightsFile));
    throw;
  }
  fs::remove(folder.archive);
}

}  // namespace

ModelUpgradeSummary UpgradeModelFolders(const fs::path& models_root) {
  std::vector<Folder> folders = FindFolders(models_root);
  ModelUpgradeSummary summary;
  std::map<std::string, std::string> shape_sha_after;  // a converted shape model's sha256: before → after
  for (Folder& folder : folders) {
    const nlohmann::json weights = folder.manifest.value("weights", nlohmann::json::object());
    const nlohmann::json before =
        weights.is_object() ? weights.value("converted_from_sha256", nlohmann::json()) : nlohmann::json();
    if (!folder.segmentation && before.is_string() && weights.value("sha256", nlohmann::json()).is_string()) {
      shape_sha_after[before.get<std::string>()] = weights.at("sha256").get<std::string>();
    }
    if (folder.manifest.value("version", nlohmann::json()) != 1) {
      summary.current.push_back(folder.dir);
      continue;
    }
    ModelUpgrade upgrade = Convert(folder, shape_sha_after);
    CheckOrRollBack(folder);
    if (!folder.segmentation) shape_sha_after[upgrade.old_sha256] = upgrade.new_sha256;
    LOG(INFO) << "model upgrade: " << folder.dir.string() << ": " << folder.archive.filename().string() << " (sha256 "
              << upgrade.old_sha256 << ") -> " << upgrade.new_sha256;
    summary.upgraded.push_back(std::move(upgrade));
  }
  return summary;
}

}  // namespace gcasp
