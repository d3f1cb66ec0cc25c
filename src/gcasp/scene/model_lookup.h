// Where an annotated object's mesh is, and how it is brought into the
// object's NOCS frame. The one place that knows the obj_models layout of
// the NOCS dataset, which gcasp's synthetic datasets use as well:
//   <root>/obj_models/<split>/<synset>/<model_id>/model.obj  (+ bbox.txt)
//       ShapeNet models, already NOCS-normalised (CAMERA frames; model
//       name "synset/model_id", split = the frame's split: train, val)
//   <root>/obj_models/real_<split>/<name>.obj  (+ <name>.txt)
//       scanned REAL275 models in metres, centred; <name>.txt holds their
//       box extents (REAL frames; model name "<name>")
#pragma once

#include <filesystem>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include "gcasp/core/frame.h"
#include "gcasp/core/nocs.h"
#include "gcasp/mesh/triangle_mesh.h"

namespace gcasp {

// The mesh file of `object` (its ObjectPose::model) seen in frame
// `frame_name` (e.g. "CAMERA/val/00000/0000") of the dataset at
// `dataset_root`. Looks in the frame's split first, then in every other
// obj_models/ folder. Nothing when the object has no model name or no file
// exists.
std::optional<std::filesystem::path> FindObjectModel(const std::filesystem::path& dataset_root,
                                                     const std::string& frame_name, const ObjectPose& object);

struct ObjectModel {
  std::filesystem::path path;
  // The mesh in the NOCS frame: centred on its box, divided by its box
  // diagonal (identity for models that are already normalised).
  TriangleMesh mesh_in_object;
  // What was applied to the file's coordinates.
  NocsNormalization normalization;
  // Disagreements with the sidecar file (bbox.txt / <name>.txt) beyond 1 %,
  // each naming the file; the mesh's own box wins.
  std::vector<std::string> warnings;
};

// Reads a model (any format ReadMesh reads) and normalises it. Throws
// std::runtime_error naming the file.
ObjectModel LoadObjectModel(const std::filesystem::path& path);

// Loads each model once (by path); frames of a dataset share models.
class ObjectModelCache {
 public:
  // LoadObjectModel on first use; the reference stays valid.
  const ObjectModel& Load(const std::filesystem::path& path);
  size_t size() const { return models_.size(); }

 private:
  std::map<std::filesystem::path, ObjectModel> models_;
};

}  // namespace gcasp
