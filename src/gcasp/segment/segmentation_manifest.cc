#include "gcasp/segment/segmentation_manifest.h"

#include <algorithm>
#include <nlohmann/json.hpp>
#include <stdexcept>

#include "gcasp/core/file_util.h"
#include "gcasp/core/json_file.h"
#include "gcasp/core/json_number.h"
#include "gcasp/shape/shape_manifest.h"

namespace gcasp {
namespace fs = std::filesystem;

const char* Name(SegmentationKind kind) { return kind == SegmentationKind::kPointNet ? "pointnet" : "edgeconv"; }

SegmentationKind ParseSegmentationKind(const std::string& name) {
  if (name == "pointnet") return SegmentationKind::kPointNet;
  if (name == "edgeconv") return SegmentationKind::kEdgeConv;
  throw std::invalid_argument("unknown segmentation architecture '" + name + "' (pointnet or edgeconv)");
}

void SegmentationArchitecture::Check() const {
  if (num_points < 16) throw std::invalid_argument("SegmentationArchitecture.num_points must be >= 16");
  if (num_primitives < 4) throw std::invalid_argument("SegmentationArchitecture.num_primitives must be >= 4");
  if (width < 8) throw std::invalid_argument("SegmentationArchitecture.width must be >= 8");
  if (neighbours < 2 || neighbours > 64) {
    throw std::invalid_argument("SegmentationArchitecture.neighbours must be in [2, 64]");
  }
}

SegmentationManifest ReadSegmentationManifest(const fs::path& dir) {
  const fs::path manifest_path = dir / "manifest.json";
  if (!fs::exists(manifest_path)) throw std::runtime_error(manifest_path.string() + ": no segmentation model manifest");
  auto fail = [&](const std::string& what) { throw std::runtime_error(manifest_path.string() + ": " + what); };
  nlohmann::json manifest = ReadJsonFile(manifest_path);
  SegmentationManifest result;
  SegmentationArchitecture& architecture = result.architecture;
  SegmentationProvenance& provenance = result.provenance;
  try {
    if (manifest.at("format").get<std::string>() != kSegmentationManifestFormat) {
      fail("format is not " + std::string(kSegmentationManifestFormat));
    }
    CheckModelManifestVersion(dir, JsonInteger<int>(manifest, "version", ""), kSegmentationManifestVersion);
    const auto& a = manifest.at("architecture");
    architecture.kind = ParseSegmentationKind(a.at("kind").get<std::string>());
    architecture.num_points = JsonInteger<int>(a, "num_points", "architecture");
    architecture.num_primitives = JsonInteger<int>(a, "num_primitives", "architecture");
    architecture.width = JsonInteger<int>(a, "width", "architecture");
    architecture.neighbours = JsonInteger<int>(a, "neighbours", "architecture");
    // Networks saved before the field existed have view axes.
    if (a.contains("axes")) architecture.axes = ParseCloudAxes(a.at("axes").get<std::string>());
    architecture.Check();
    // A plain file name: a path out of the folder could name anything, /dev/zero too (whose sha256 never ends).
    const std::string file = manifest.at("weights").at("file").get<std::string>();
    if (file.empty() || file == "." || file == ".." || fs::path(file) != fs::path(file).filename()) {
      fail("weights.file '" + file + "' is not a file name in the network's folder");
    }
    result.weights = dir / file;
    result.weights_sha256 = manifest.at("weights").at("sha256").get<std::string>();
    for (const auto& [name, sha] : manifest.at("shape_models_sha256").items()) {
      provenance.shape_models_sha256[ParseCategory(name)] = sha.get<std::string>();
    }
    const auto& t = manifest.at("training");
    provenance.training_command = t.at("command").get<std::string>();
    provenance.data_command = t.at("data_command").get<std::string>();
    provenance.seed = JsonInteger<uint64_t>(t, "seed", "training");
    provenance.epochs = JsonInteger<int>(t, "epochs", "training");
    provenance.steps = JsonInteger<int64_t>(t, "steps", "training");
    provenance.training_seconds = t.at("seconds").get<double>();
    for (const auto& [name, value] : t.at("held_out").items())
      provenance.metrics.emplace_back(name, value.get<double>());
    provenance.notes = t.at("notes").get<std::string>();
    if (t.contains("categories")) {
      if (!t.at("categories").is_array()) fail("training.categories is not a list of category names");
      for (const auto& name : t.at("categories"))
        provenance.categories.push_back(ParseCategory(name.get<std::string>()));
      if (provenance.categories.empty()) fail("training.categories is empty (leave it out for all six)");
      if (!std::is_sorted(provenance.categories.begin(), provenance.categories.end()) ||
          std::adjacent_find(provenance.categories.begin(), provenance.categories.end()) !=
              provenance.categories.end()) {
        fail("training.categories is not in category order without repeats");
      }
    }
  } catch (const nlohmann::json::exception& e) {
    fail(std::string("bad manifest: ") + e.what());
  } catch (const std::invalid_argument& e) {
    fail(std::string("bad manifest: ") + e.what());
  }
  return result;
}

}  // namespace gcasp
