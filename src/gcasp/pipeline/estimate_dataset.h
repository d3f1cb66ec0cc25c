// Shape, pose and size of every annotated object of a NOCS-layout dataset
// (`gcasp estimate`), with predictions in the benchmark's layout next to the
// ground truth, so that `gcasp eval` scores them.
//
// Labels: kNetwork, the segmentation network's (segment/); or kOracle (for
// synthetic frames with ground truth, the estimator's ceiling): each point in the object's (imperfect) mask gets the
// nearest sphere of g_c(z*) placed by the ground-truth pose, z* the shape's training latent or the latent fitted to the
// object's ground-truth mesh; points outside its exact mask are dust.
#pragma once

#include <Eigen/Core>
#include <filesystem>
#include <map>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "gcasp/core/frame.h"
#include "gcasp/core/resources.h"
#include "gcasp/detect/find_instances.h"
#include "gcasp/estimate/object_estimator.h"
#include "gcasp/estimate/oracle_labels.h"
#include "gcasp/eval/map.h"
#include "gcasp/mesh/triangle_mesh.h"
#include "gcasp/pipeline/frame_pipeline.h"
#include "gcasp/scene/model_lookup.h"
#include "gcasp/segment/segmentation_model.h"
#include "gcasp/shape/latent_fit.h"
#include "gcasp/shape/shape_model.h"
#include "gcasp/shape/sphere_decoder.h"

namespace gcasp {

enum class LabelSource { kOracle, kNetwork };

struct DatasetEstimateOptions {
  std::filesystem::path data_dir;
  // Shape models, <models_root>/<category>/ (the bundled ones by default).
  std::filesystem::path models_root = DefaultShapeModelsRoot();
  LabelSource labels = LabelSource::kOracle;
  OracleLabelOptions oracle;
  // kNetwork: the segmentation network's folder. Its labels must have been
  // made with the shape models under models_root (checked).
  std::filesystem::path segmentation_model = DefaultSegmentationModelDir();
  ObjectEstimateOptions estimate;
  // A frame with a NOCS coordinate map but no ground-truth file (REAL275
  // training frames) gets its ground truth from the map: per instance the
  // similarity from the map's object coordinates to the depth, the size
  // from its model.
  bool ground_truth_from_coord = true;
  // The objects' points (imperfect masks, at most 3000 points) and the
  // estimator's minimum of them; the points' draw is seeded with `seed`.
  ObserveOptions observe;
  int min_points = 30;
  // Refinement of each estimate against the depth (frame_pipeline.h); with
  // it the frames' depth is kept with the observations (free space). As
  // the pipeline's default: kJoint.
  RefineMode refine = RefineMode::kJoint;
  DepthRefineOptions depth_refine;
  ShapeRefineOptions shape_refine;
  PoseStartOptions starts;
  SupportPlaneOptions support_plane;
  // z* of the oracle: fit to this many surface points of the mesh (150
  // steps of 2048 points: z* is only used to place the labels' spheres).
  LatentFitOptions oracle_fit = {.iterations = 150, .points_per_iteration = 2048};
  int oracle_surface_points = 4000;
  // z* of an object whose shape the model was trained on (its model id is
  // one of the model's training shapes) is that shape's own training latent,
  // exact and free; only other shapes are fitted.
  bool use_training_latents = true;
  // Leave out (as a problem) every object whose shape is not a training
  // shape, instead of fitting its z* (training data needs no fits).
  bool training_shapes_only = false;
  // With kNetwork labels z* is taken only where it is free (training
  // shapes), not fitted.
  // A JSON file keeping z* (and its chamfer) per ground-truth mesh, model
  // weights and fit settings, read when present and rewritten with new
  // entries (empty: none). z* costs seconds per mesh; the estimate
  // milliseconds.
  std::filesystem::path oracle_cache;
  // Instances: the frames' own (every ground-truth object observed through
  // its mask), or found in the depth (find_instances.h, with `find` and the
  // classifier of classifier_model; kAuto: on frames without masks). Found
  // ones: each ground-truth object is observed through the found instance
  // that covers it (exact-mask IoU >= found_match_iou) as the category that
  // instance was given; an object none covers is recorded as not found; a
  // found instance that covers none is estimated too (a false object in the
  // predictions). Oracle labels need given instances (kFound is refused,
  // kAuto keeps every frame's own).
  InstanceSource instances = InstanceSource::kAuto;
  FindInstancesOptions find;
  std::filesystem::path classifier_model = DefaultClassifierModelDir();
  double found_match_iou = 0.5;
  // Find each object's support plane while reading (ObservedObject's
  // support_plane), as the pipeline does, without keeping the depth.
  bool find_support_planes = false;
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
  // The ground truth's instance id (the found instance's for a false object).
  int instance_id = 0;
  // The category it was estimated as (the ground truth's, or the found
  // instance's) and the ground truth's.
  Category category = Category::kBottle;
  std::optional<Category> gt_category;
  std::string model;
  // "given" or "found"; with found, the found mask's IoU with the ground
  // truth's (< 0: a false object, or not found).
  std::string mask_source = "given";
  double found_iou = -1.0;
  // Empty when estimated; else why not.
  std::string reason;
  int num_points = 0;
  ObjectEstimateSummary summary;
  // The refinement against the depth, when it ran.
  std::optional<DepthRefineSummary> refine;
  // Its support plane, or why it had none (both empty: not looked for).
  std::optional<SupportPlane> support_plane;
  std::string support_plane_reason;
  double score = 0.0;
  // Chamfer (SPD convention, NOCS units squared) of the estimated shape and
  // of z*'s decoded shape to the ground-truth mesh; negative when unmeasured.
  double chamfer = -1.0, oracle_chamfer = -1.0;
  // Against the ground truth (with its symmetry), when estimated: rotation
  // and translation errors and the exact box IoU.
  double rotation_error_deg = -1.0, translation_error_cm = -1.0, iou_exact = -1.0;
};

struct DatasetEstimateResult {
  // One per frame read: its ground truth and the predictions.
  std::vector<EvalFrame> frames;
  std::vector<std::string> frame_names;
  std::vector<ObjectRecord> objects;
  // Frames or objects that could not be processed, each naming the problem.
  std::vector<std::string> problems;
};

// Over the objects with an estimate: their number, the median milliseconds
// of shape + pose + refinement per object and the mean shape optimisation steps (with
// descriptor RANSAC, of all hypotheses); zeros when there are none.
struct EstimateTimings {
  int num_estimated = 0;
  double median_ms = 0.0;
  double mean_iterations = 0.0;
};
EstimateTimings SummarizeEstimates(const std::vector<ObjectRecord>& objects);

// The two halves of EstimateDataset, for running many estimator settings
// on the same observations (gcasp ablate).

// The oracle's z* of one ground-truth mesh.
struct OracleShape {
  std::filesystem::path mesh_path;
  LatentCode z;
  std::vector<Sphere> spheres;  // g_c(z*)
  TriangleMesh mesh_in_object;  // the ground truth, NOCS frame
  double chamfer = -1.0;        // of z*'s decoded shape to it; < 0: unmeasured
};

// One annotated object as observed: its points (the imperfect mask's, at
// most max_points_per_object; frame_pipeline.h, ObserveInstance).
struct ObservedObject {
  size_t frame_index = 0;  // into DatasetObservations::frames
  // The ground truth it is (false for a found instance that covers none).
  bool has_ground_truth = true;
  ObjectPose ground_truth;
  // What it is estimated as: the ground truth's instance and category, or
  // the found instance's.
  int32_t instance_id = 0;
  Category category = Category::kBottle;
  // "given" or "found"; found: the found mask's IoU with the ground truth
  // (< 0: none covers it, or it covers none).
  std::string mask_source = "given";
  double found_iou = -1.0;
  // Found: the classifier's probability of `category`, which scales the
  // prediction's score as the pipeline's does (PredictionScore); given: 1.
  double class_probability = 1.0;
  ObservedPoints points;
  int oracle_shape = -1;  // into oracle_shapes; < 0 with `reason`
  std::string reason;     // why it cannot be estimated
  // With options.find_support_planes: the plane found around the object
  // (empty where none was).
  std::optional<SupportPlane> support_plane;
};

struct DatasetObservations {
  std::vector<std::string> frame_names;
  std::vector<EvalFrame> frames;  // ground truth only
  // Per frame its depth and intrinsics (the rest empty), when read with a
  // refinement; else empty.
  std::vector<RgbdFrame> depth_frames;
  std::vector<ObservedObject> objects;
  std::vector<OracleShape> oracle_shapes;
  // The shape models of the categories read (and the network, loaded by
  // EstimateObservations when its labels are asked for): a cache shared by
  // every estimate over these observations.
  std::shared_ptr<PipelineModels> models;
  std::vector<std::string> problems;
};

// The oracle's z* of the ground-truth meshes of frames read one at a time,
// made once per mesh: the shape's own training latent, the cache's, or a
// fit (options.oracle_fit); shared by ReadDatasetObservations and
// `gcasp reconstruct --labels oracle`. Finish() writes the cache.
class OracleShapes {
 public:
  // Uses options' data_dir (meshes under its obj_models/), models_root,
  // oracle_cache, oracle_fit, use_training_latents, training_shapes_only,
  // measure_shape, chamfer_points, labels and seed.
  OracleShapes(const DatasetEstimateOptions& options, PipelineModels& models);
  ~OracleShapes();
  // The index of the z* of ground-truth object `gt` of frame `frame_name`.
  // Throws std::runtime_error naming the problem (no mesh; not a training
  // shape under training_shapes_only).
  int ShapeFor(const std::string& frame_name, const ObjectPose& gt);
  const OracleShape& shape(int index) const;
  std::vector<OracleShape> TakeShapes();
  // The meshes read so far (by path).
  ObjectModelCache& meshes();
  // Writes the cache when new entries went in, and logs the counts.
  void Finish();

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

// The oracle's labels of an instance's points: the nearest sphere of its
// z* under its ground-truth pose; dust off its exact mask (oracle_labels.h).
LabelledPoints OracleLabelsFor(const ObservedPoints& points, const ObjectPose& ground_truth, const OracleShape& shape,
                               const OracleLabelOptions& options);

// Reads the frames, the objects' points and the oracle's z* (fitting what
// the cache lacks). Throws std::runtime_error when the dataset or a needed
// model cannot be opened; a bad frame or object goes to `problems`.
DatasetObservations ReadDatasetObservations(const DatasetEstimateOptions& options);

// Labels (options.labels: the oracle's with options.oracle, or the
// network's), estimates (options.estimate) and, with
// options.measure_shape, the chamfer of each estimated shape. Uses the
// objects of the first `max_frames` frames (0: all).
DatasetEstimateResult EstimateObservations(const DatasetObservations& observations,
                                           const DatasetEstimateOptions& options, int max_frames = 0);

// Runs over the dataset (both halves); a frame or object that fails is
// reported in `problems` and the rest go on. Throws std::runtime_error when
// the dataset or a needed model cannot be opened.
DatasetEstimateResult EstimateDataset(const DatasetEstimateOptions& options);

// The per-object records as JSON (for PRED.objects.json).
std::string ObjectRecordsJson(const DatasetEstimateResult& result);

}  // namespace gcasp
