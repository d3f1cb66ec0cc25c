// Shape, pose and size of every annotated object of a NOCS-layout dataset
// (`gcasp estimate`), with predictions in the benchmark's layout next to the
// ground truth, so that `gcasp eval` scores them.
//
// Labels: kOracle (for synthetic frames with ground truth, the estimator's
// ceiling): each point in the object's (imperfect) mask gets the nearest
// sphere of g_c(z*) placed by the ground-truth pose, z* the latent fitted to
// the object's ground-truth mesh; points outside its exact mask are dust.
#pragma once

#include <filesystem>
#include <string>
#include <vector>

#include "gcasp/eval/map.h"
#include "gcasp/estimate/object_estimator.h"
#include "gcasp/estimate/oracle_labels.h"
#include "gcasp/shape/latent_fit.h"

namespace gcasp {

enum class LabelSource { kOracle };

struct DatasetEstimateOptions {
  std::filesystem::path data_dir;
  // Shape models, <models_root>/<category>/ (assets/models/shape).
  std::filesystem::path models_root = "assets/models/shape";
  LabelSource labels = LabelSource::kOracle;
  OracleLabelOptions oracle;
  ObjectEstimateOptions estimate;
  // Use the frames' imperfect masks where present (as a detector's would
  // be: background enters the object's points).
  bool use_imperfect_masks = true;
  // At most this many points per object, drawn at random (0: all); >= 0.
  int max_points_per_object = 3000;
  // z* of the oracle: fit to this many surface points of the mesh (150
  // steps of 2048 points: z* is only used to place the labels' spheres).
  LatentFitOptions oracle_fit = {.iterations = 150, .points_per_iteration = 2048};
  int oracle_surface_points = 4000;
  // Frames to process (0: all); >= 0.
  int max_frames = 0;
  // Chamfer distance of the estimated to the ground-truth shape (NOCS
  // frame), per object; costs a mesh per object.
  bool measure_shape = true;
  int chamfer_points = 4000;
  uint64_t seed = 0;

  // Throws std::invalid_argument naming the field.
  void Check() const;
};

struct ObjectRecord {
  std::string frame;
  int instance_id = 0;
  Category category = Category::kBottle;
  std::string model;
  // Empty when estimated; else why not.
  std::string reason;
  int num_points = 0;
  ObjectEstimateSummary summary;
  double score = 0.0;
  // Chamfer (SPD convention, NOCS units squared) of the estimated shape and
  // of z*'s decoded shape to the ground-truth mesh; negative when unmeasured.
  double chamfer = -1.0, oracle_chamfer = -1.0;
};

struct DatasetEstimateResult {
  // One per frame read: its ground truth and the predictions.
  std::vector<EvalFrame> frames;
  std::vector<std::string> frame_names;
  std::vector<ObjectRecord> objects;
  // Frames or objects that could not be processed, each naming the problem.
  std::vector<std::string> problems;
};

// Runs over the dataset; a frame or object that fails is reported in
// `problems` and the rest go on. Throws std::runtime_error when the dataset
// or a needed model cannot be opened.
DatasetEstimateResult EstimateDataset(const DatasetEstimateOptions& options);

// The per-object records as JSON (for PRED.objects.json).
std::string ObjectRecordsJson(const DatasetEstimateResult& result);

}  // namespace gcasp
