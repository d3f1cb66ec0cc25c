#include "gcasp/scene/model_lookup.h"

#include <algorithm>
#include <cmath>
#include <fstream>
#include <stdexcept>

#include "gcasp/core/format.h"
#include "gcasp/mesh/mesh_io.h"

namespace gcasp {
namespace fs = std::filesystem;
namespace {

std::vector<std::string> PathParts(const std::string& name) {
  std::vector<std::string> parts;
  for (const auto& part : fs::path(name)) parts.push_back(part.string());
  return parts;
}

// Reads whitespace-separated numbers; empty when the file cannot be read.
std::vector<double> ReadNumbers(const fs::path& path) {
  std::ifstream in(path);
  std::vector<double> numbers;
  double x = 0.0;
  while (in >> x) numbers.push_back(x);
  return numbers;
}

}  // namespace

std::optional<fs::path> FindObjectModel(const fs::path& dataset_root, const std::string& frame_name,
                                        const ObjectPose& object) {
  if (object.model.empty()) return std::nullopt;
  const fs::path models = dataset_root / "obj_models";
  if (!fs::is_directory(models)) return std::nullopt;
  const std::vector<std::string> parts = PathParts(frame_name);
  const bool real = !parts.empty() && parts[0] == "Real";
  const std::string split = parts.size() >= 2 ? parts[1] : "";
  // "synset/model_id" names a folder with model.obj; a plain name a file.
  const bool shapenet = object.model.find('/') != std::string::npos;
  auto candidate = [&](const fs::path& folder) {
    return shapenet ? folder / object.model / "model.obj" : folder / (object.model + ".obj");
  };
  if (!split.empty()) {
    const fs::path first = candidate(models / (real ? "real_" + split : split));
    if (fs::is_regular_file(first)) return first;
  }
  std::vector<fs::path> folders;
  for (const auto& entry : fs::directory_iterator(models)) {
    if (entry.is_directory()) folders.push_back(entry.path());
  }
  std::sort(folders.begin(), folders.end());
  for (const fs::path& folder : folders) {
    const fs::path path = candidate(folder);
    if (fs::is_regular_file(path)) return path;
  }
  return std::nullopt;
}

ObjectModel LoadObjectModel(const fs::path& path) {
  ObjectModel model;
  model.path = path;
  const TriangleMesh mesh = ReadMesh(path);
  try {
    model.normalization = ComputeNocsNormalization(mesh.vertices);
  } catch (const std::invalid_argument& e) {
    throw std::runtime_error(path.string() + ": " + e.what());
  }
  model.mesh_in_object = mesh.Transformed(model.normalization.nocs_from_model());

  // Sidecar files: bbox.txt (ShapeNet, NOCS frame: max corner, then min
  // corner) or <name>.txt (REAL, metric extents).
  const NocsNormalization& n = model.normalization;
  const Eigen::Vector3d model_extents = n.nocs_size * n.box_diagonal;
  const fs::path bbox = path.parent_path() / "bbox.txt";
  const fs::path extents_file = fs::path(path).replace_extension(".txt");
  std::optional<Eigen::Vector3d> sidecar_extents;
  fs::path sidecar;
  if (path.filename() == "model.obj" && fs::is_regular_file(bbox)) {
    const std::vector<double> v = ReadNumbers(bbox);
    if (v.size() == 6) {
      sidecar_extents = Eigen::Vector3d(v[0] - v[3], v[1] - v[4], v[2] - v[5]);
      sidecar = bbox;
    }
  } else if (fs::is_regular_file(extents_file)) {
    const std::vector<double> v = ReadNumbers(extents_file);
    if (v.size() == 3) {
      sidecar_extents = Eigen::Vector3d(v[0], v[1], v[2]);
      sidecar = extents_file;
    }
  }
  if (sidecar_extents) {
    constexpr double kTolerance = 0.01;  // relative to the box diagonal
    if ((*sidecar_extents - model_extents).cwiseAbs().maxCoeff() > kTolerance * n.box_diagonal) {
      model.warnings.push_back(sidecar.string() + ": box extents " + FormatVector(*sidecar_extents) +
                               " disagree with the mesh's " + FormatVector(model_extents) + " (" + path.string() +
                               "); using the mesh's");
    }
  }
  return model;
}

const ObjectModel& ObjectModelCache::Load(const fs::path& path) {
  if (auto it = models_.find(path); it != models_.end()) return it->second;
  return models_.emplace(path, LoadObjectModel(path)).first->second;
}

}  // namespace gcasp
