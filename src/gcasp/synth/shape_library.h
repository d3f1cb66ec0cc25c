// Generating a library of procedural shapes: per shape a NOCS-normalised
// watertight mesh, its parameters and signed-distance training samples, in
// the layout of NOCS's obj_models/<split>/ folders:
//   <output_dir>/<synset>/<model_id>/model.obj     mesh, NOCS frame
//   <output_dir>/<synset>/<model_id>/params.json   category, variant, seed,
//       parameters, metric diagonal (m), NOCS size, mesh check
//   <output_dir>/<synset>/<model_id>/sdf_samples.bin   (see sdf_sampling.h)
//   <output_dir>/index.json                        every shape, one line each
// model_id is "<category>-<variant>-<seed>".
#pragma once

#include <cstdint>
#include <filesystem>
#include <string>
#include <vector>

#include "gcasp/core/category.h"
#include "gcasp/mesh/mesh_check.h"
#include "gcasp/synth/sdf_sampling.h"
#include "gcasp/synth/shape_families.h"

namespace gcasp {

struct ShapeLibraryOptions {
  std::filesystem::path output_dir = "outputs/shapes";
  // Categories to generate (default: all six).
  std::vector<Category> categories = {Category::kBottle, Category::kBowl,   Category::kCamera,
                                      Category::kCan,    Category::kLaptop, Category::kMug};
  // Shapes per category; >= 1.
  int count_per_category = 300;
  // Shape i of a category has seed first_seed + i.
  uint64_t first_seed = 0;
  ShapeMeshOptions mesh;
  // Write sdf_samples.bin (the bulk of the time and space).
  bool write_sdf_samples = true;
  SdfSamplingOptions sdf;
  // Run the CGAL checks (including self-intersection) on each mesh.
  bool check_meshes = true;

  void Check() const;
};

struct ShapeRecord {
  Category category = Category::kBottle;
  std::string model_id;
  std::string variant;
  uint64_t seed = 0;
  double metric_diagonal_m = 0.0;
  int num_faces = 0;
  MeshCheck check;
  // Empty when the shape was written; else why it failed.
  std::string error;
};

// The id of shape `seed` of a family variant.
std::string ShapeModelId(Category category, const std::string& variant, uint64_t seed);

// Generates (or, where model.obj and params.json already exist, skips) the
// shapes. One failing shape is reported and the rest go on. Writes every
// file atomically.
std::vector<ShapeRecord> GenerateShapeLibrary(const ShapeLibraryOptions& options);

}  // namespace gcasp
