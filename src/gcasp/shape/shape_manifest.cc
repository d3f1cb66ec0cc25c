#include "gcasp/shape/shape_manifest.h"

#include <nlohmann/json.hpp>
#include <stdexcept>

#include "gcasp/core/file_util.h"
#include "gcasp/core/json_file.h"
#include "gcasp/core/json_number.h"

namespace gcasp {
namespace fs = std::filesystem;

void CheckModelManifestVersion(const fs::path& dir, int version, int current) {
  const fs::path manifest_path = dir / "manifest.json";
  if (version == 1) {
    // The models root that holds the folder: the command's argument.
    const fs::path parent = manifest_path.lexically_normal().parent_path().parent_path();
    throw std::runtime_error(manifest_path.string() + ": version 1 (libtorch weights): `gcasp model upgrade --models " +
                             (parent.empty() ? "." : parent.string()) + "` converts it to version " +
                             std::to_string(current));
  }
  if (version != current) {
    throw std::runtime_error(manifest_path.string() + ": version " + std::to_string(version) +
                             ", this build reads version " + std::to_string(current));
  }
}

void ShapeModelArchitecture::Check() const {
  if (latent_dim < 1) throw std::invalid_argument("ShapeModelArchitecture.latent_dim must be >= 1");
  if (num_spheres != 64 && num_spheres != 128 && num_spheres != 256 && num_spheres != 512) {
    throw std::invalid_argument("ShapeModelArchitecture.num_spheres must be 64, 128, 256 or 512");
  }
  if (fine_depth < 2) throw std::invalid_argument("ShapeModelArchitecture.fine_depth must be >= 2");
  if (fine_width < 8) throw std::invalid_argument("ShapeModelArchitecture.fine_width must be >= 8");
  if (coarse_depth < 1) throw std::invalid_argument("ShapeModelArchitecture.coarse_depth must be >= 1");
  if (coarse_width < 8) throw std::invalid_argument("ShapeModelArchitecture.coarse_width must be >= 8");
}

ShapeModelManifest ReadShapeModelManifest(const fs::path& dir) {
  const fs::path manifest_path = dir / "manifest.json";
  if (!fs::exists(manifest_path)) throw std::runtime_error(manifest_path.string() + ": no model manifest");
  nlohmann::json manifest = ReadJsonFile(manifest_path);
  auto fail = [&](const std::string& what) { throw std::runtime_error(manifest_path.string() + ": " + what); };
  ShapeModelManifest result;
  ShapeModelArchitecture& architecture = result.architecture;
  ShapeModelProvenance& provenance = result.provenance;
  try {
    if (manifest.at("format").get<std::string>() != kShapeModelManifestFormat) {
      fail("format is not " + std::string(kShapeModelManifestFormat));
    }
    CheckModelManifestVersion(dir, JsonInteger<int>(manifest, "version", ""), kShapeModelManifestVersion);
    const auto name = manifest.at("category").get<std::string>();
    const auto parsed = CategoryFromName(name);
    if (!parsed) fail("unknown category '" + name + "'");
    result.category = *parsed;
    const auto& a = manifest.at("architecture");
    architecture.latent_dim = JsonInteger<int>(a, "latent_dim", "architecture");
    architecture.num_spheres = JsonInteger<int>(a, "num_spheres", "architecture");
    architecture.fine_depth = JsonInteger<int>(a, "fine_depth", "architecture");
    architecture.fine_width = JsonInteger<int>(a, "fine_width", "architecture");
    architecture.coarse_depth = JsonInteger<int>(a, "coarse_depth", "architecture");
    architecture.coarse_width = JsonInteger<int>(a, "coarse_width", "architecture");
    // A plain file name: a path out of the folder could name anything, /dev/zero too (whose sha256 never ends).
    const std::string file = manifest.at("weights").at("file").get<std::string>();
    if (file.empty() || file == "." || file == ".." || fs::path(file) != fs::path(file).filename()) {
      fail("weights.file '" + file + "' is not a file name in the model's folder");
    }
    result.weights = dir / file;
    result.weights_sha256 = manifest.at("weights").at("sha256").get<std::string>();
    result.training_shape_ids = manifest.at("training_shapes").get<std::vector<std::string>>();
    const auto& t = manifest.at("training");
    provenance.training_command = t.at("command").get<std::string>();
    provenance.data_command = t.at("data_command").get<std::string>();
    provenance.seed = JsonInteger<uint64_t>(t, "seed", "training");
    provenance.epochs = JsonInteger<int>(t, "epochs", "training");
    provenance.training_seconds = t.at("seconds").get<double>();
    for (const auto& [key, value] : t.at("final_losses").items()) {
      provenance.final_losses.emplace_back(key, value.get<double>());
    }
    provenance.notes = t.value("notes", "");
  } catch (const nlohmann::json::exception& e) {
    fail(std::string("bad manifest: ") + e.what());
  }
  try {
    architecture.Check();
  } catch (const std::invalid_argument& e) {
    fail(e.what());
  }
  return result;
}

}  // namespace gcasp
