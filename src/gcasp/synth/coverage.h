// How well the procedural shape families cover real objects: each real
// object of ../shared/data (NOCS's ShapeNet models, REAL275 scans and point
// clouds, scanned YCB objects) is normalised to the NOCS frame (box centred,
// diagonal 1) and compared, by chamfer distance (the SPD convention of
// eval/chamfer.h, on surface samples), with every generated shape of its
// category; the nearest one and its distance are reported.
//
// Real scans need not share the NOCS axes (YCB meshes are z-up, some lie on
// their side), so the orientation is searched: the minimum over the 24
// axis-aligned rotations, refined for categories that are not symmetric
// about y by a yaw sweep about y (a mug handle need not point along an
// axis). The rotation found maps the object's file frame to the NOCS axes.
//
// Real sources read under CoverageOptions::data_dir:
//   nocs/obj_models/{train,val}/<synset>/<id>/model.obj   ShapeNet, NOCS frame
//   nocs/obj_models/real_train/<name>.obj                 REAL275 scans, metres
//   nocs/obj_models/real_train_points/<name>.ply          1024 points, NOCS frame
//   ycb/<name>/*.obj                                      YCB scans, metres
// REAL275 categories come from the file names (bottle3_scene5 -> bottle),
// YCB categories from YcbCategory (the others are skipped).
#pragma once

#include <cstdint>
#include <filesystem>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "gcasp/core/category.h"
#include "gcasp/core/sim3.h"
#include "gcasp/mesh/triangle_mesh.h"

namespace gcasp {

struct CoverageOptions {
  // Root of the real data: holds nocs/obj_models/ and ycb/.
  std::filesystem::path data_dir = "../shared/data";
  // Which real sources to read.
  bool use_shapenet = true;
  bool use_real_scans = true;
  bool use_real_points = true;
  bool use_ycb = true;
  // Only real objects of these categories (empty: all six).
  std::vector<Category> categories;
  // Only real objects whose name contains this (empty: all).
  std::string name_filter;

  // Generated shapes: read from this shape library (<dir>/<synset>/<id>/
  // model.obj, as `gcasp synth shapes` writes it); empty: generate them here.
  std::filesystem::path library_dir;
  // Shapes per category: generated with seeds first_seed, first_seed + 1,
  // ... (GenerateShape's variant draw), or at most this many read from the
  // library (by name); >= 1.
  int count_per_category = 200;
  uint64_t first_seed = 0;
  // Marching-cubes resolution of shapes generated here; >= 32.
  int resolution = 80;

  // Surface samples per shape for the reported chamfer distance; >= 64.
  int num_samples = 2048;
  // Samples of the coarse pass that ranks every (shape, rotation) pair
  // (brute-force nearest neighbours); 16 <= num_coarse_samples <= num_samples.
  int num_coarse_samples = 512;
  // Best (shape, rotation) pairs of the coarse pass evaluated with all
  // samples (plus the best pair of each variant); >= 1.
  int num_candidates = 24;
  // Yaw sweep about y for categories not symmetric about y: offsets in
  // (-45°, 45°] in steps of this many degrees on top of each candidate's
  // axis-aligned rotation, ranked on the coarse samples; 0: off; else in
  // (0, 45].
  double yaw_step_deg = 5.0;
  // Seed of the surface sampling (deterministic results).
  uint64_t seed = 0;

  // Throws std::invalid_argument naming the field.
  void Check() const;
};

// A real object in its file's frame, before normalisation.
struct RealObject {
  std::string name;  // e.g. "ycb/mug", "real_train/mug2_scene3_norm"
  Category category = Category::kBottle;
  // "shapenet", "real_scan", "real_points" or "ycb".
  std::string source;
  std::filesystem::path path;
  // A mesh (empty for point clouds) ...
  TriangleMesh mesh;
  // ... or the points of a point cloud (empty for meshes).
  Eigen::Matrix3Xd points;
};

// The category of a YCB object by its folder name, or nothing for objects
// outside the six categories. mug, blue_cup (a cup with a handle) -> mug;
// bowl -> bowl; bleach_cleanser, shampoo, YcbMustardBottle -> bottle;
// YcbMasterChefCan, YcbTomatoSoupCan, YcbPottedMeatCan -> can (the potted
// meat tin is rectangular: a can by use, not by the NOCS shape).
std::optional<Category> YcbCategory(const std::string& folder_name);

// Reads the real objects of `options` (sources, categories, name filter).
// Throws std::runtime_error naming the file when one cannot be read.
std::vector<RealObject> ReadRealObjects(const CoverageOptions& options);

// A generated shape to compare against: its id and surface samples in the
// NOCS frame.
struct GeneratedSample {
  Category category = Category::kBottle;
  std::string model_id;  // ShapeModelId, or the library folder name
  std::string variant;   // empty when unknown (library without params.json)
  uint64_t seed = 0;
  Eigen::Matrix3Xd samples;  // 3 x num_samples, NOCS frame
};

struct CoverageMatch {
  std::string name, source;
  std::filesystem::path path;
  Category category = Category::kBottle;
  // The smallest chamfer distance (NOCS units squared; x 1e3 for the usual
  // report) and the generated shape attaining it.
  double chamfer = 0.0;
  // Its two one-sided terms (chamfer is their sum): large real_to_generated
  // means the real object has parts the shape lacks (a missing feature of
  // the family); large generated_to_real, the reverse (e.g. holes in a scan).
  double real_to_generated = 0.0, generated_to_real = 0.0;
  std::string model_id, variant;
  uint64_t seed = 0;
  // The real object's file frame -> the NOCS frame (box centred, diagonal
  // 1); its rotation is the orientation found.
  Sim3d nocs_from_file;
  // Index of the axis-aligned rotation (AxisAlignedRotations) and the yaw
  // about y applied after it, degrees.
  int axis_rotation = 0;
  double yaw_deg = 0.0;
  // Nearest distance per family variant (where known).
  std::map<std::string, double> chamfer_per_variant;
  // The real object in the NOCS frame under that rotation (a mesh, or for a
  // point cloud its points) and the nearest generated shape's mesh, for
  // pictures.
  TriangleMesh real_nocs;
  Eigen::Matrix3Xd real_points_nocs;
  TriangleMesh nearest_mesh;
};

struct CoverageResult {
  std::vector<CoverageMatch> matches;
  // Generated shapes compared per category.
  std::map<Category, int> num_generated;
  // Real objects not compared, with why (e.g. a YCB object outside the
  // categories).
  std::vector<std::string> skipped;
};

// The 24 proper rotations that map coordinate axes to coordinate axes;
// index 0 is the identity.
const std::vector<Eigen::Matrix3d>& AxisAlignedRotations();

// Finds the nearest of `generated` (all of `real`'s category) to `real`
// over the rotation search of `options`. Throws std::invalid_argument when
// no generated shape has the category.
CoverageMatch MatchRealObject(const RealObject& real, const std::vector<GeneratedSample>& generated,
                              const CoverageOptions& options);

// Generates (or reads from options.library_dir) the shapes of `category`
// and samples their surfaces.
std::vector<GeneratedSample> MakeGeneratedSamples(Category category, const CoverageOptions& options);

// The mesh of a generated shape (regenerated, or read from the library).
TriangleMesh GeneratedMesh(const GeneratedSample& shape, const CoverageOptions& options);

// Reads the real objects, builds the generated shapes of their categories,
// matches each. Logs progress.
CoverageResult RunCoverage(const CoverageOptions& options);

// The report: options, per category the generated count and the mean/max
// distance, per object name, category, source, chamfer x 1e3, nearest
// model id and variant, rotation (matrix, axis index, yaw), per-variant
// distances x 1e3.
std::string CoverageReportJson(const CoverageResult& result, const CoverageOptions& options);

}  // namespace gcasp
