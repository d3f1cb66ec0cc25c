// The per-frame job every command shares: for each annotated instance of a
// frame, observe (its masked depth as points) → label (the segmentation
// network, or labels the caller brings: the oracle's) → estimate (shape,
// pose, size; estimate/object_estimator.h) → mesh (g_f on the 48³ grid).
// `gcasp reconstruct` renders and exports what comes out (reconstruct.h);
// `gcasp estimate` scores it (estimate_dataset.h). Neither has a copy of a
// stage: they call the functions below.
#pragma once

#include <Eigen/Core>
#include <array>
#include <chrono>
#include <cstdint>
#include <filesystem>
#include <functional>
#include <map>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "gcasp/core/frame.h"
#include "gcasp/core/resources.h"
#include "gcasp/detect/object_classifier.h"
#include "gcasp/estimate/object_estimator.h"
#include "gcasp/io/dataset.h"
#include "gcasp/refine/depth_refine.h"
#include "gcasp/refine/shape_refine.h"
#include "gcasp/refine/support_plane.h"
#include "gcasp/segment/segmentation_model.h"
#include "gcasp/shape/shape_model.h"
#include "gcasp/shape/sphere_decoder.h"

namespace gcasp {

// A stable 64-bit FNV-1a hash of a string: seeds that depend on a frame's
// name, not on the order frames are processed in (shards give the same
// results as one process).
uint64_t StableHash(const std::string& text);

// Wall time since `start`, milliseconds (the stages' timings).
double MillisecondsSince(std::chrono::steady_clock::time_point start);

// The seed of one instance's point draw: `seed` with its frame and id.
uint64_t ObservationSeed(uint64_t seed, const std::string& frame_name, int32_t instance_id);

struct ObserveOptions {
  // Use the frame's imperfect masks where it has them (as a detector's
  // would be: background enters the object's points); else the exact ones.
  bool use_imperfect_masks = true;
  // At most this many points per object, drawn at random (0: all); >= 0.
  int max_points_per_object = 3000;

  // Throws std::invalid_argument naming the field.
  void Check() const;
};

// One instance's observed points and which of them the exact mask puts on
// the object (all of them when the frame has no imperfect masks).
struct ObservedPoints {
  Eigen::Matrix3Xd points_in_camera;
  std::vector<char> on_object;
};

// The instance ids of the masks the objects are observed through: the
// imperfect ones when options ask for them and the data has them.
const cv::Mat& ObservedInstanceIds(const FrameData& data, const ObserveOptions& options);

// Back-projects the valid depth of instance `instance_id`'s mask and draws
// at most max_points_per_object of its points with `seed`.
ObservedPoints ObserveInstance(const FrameData& data, int32_t instance_id, const ObserveOptions& options,
                               uint64_t seed);

// Where a frame's instances come from.
enum class InstanceSource {
  kGiven,  // the frame's masks (or --detections); a frame without them fails
  kFound,  // found in the depth and named by the classifier (find_instances.h), masks or not
  kAuto,   // given where the frame has any, found otherwise
};
const char* Name(InstanceSource source);
// "given", "found" or "auto"; throws std::invalid_argument naming the valid ones.
InstanceSource ParseInstanceSource(const std::string& name);
// Whether the instances of `frame` are to be found (kFound, or kAuto on a
// frame without any).
bool FindsInstances(InstanceSource source, const RgbdFrame& frame);

// A category's shape model, its Eigen g_c and its latents' Gaussian.
struct CategoryModel {
  ShapeModel model;
  SphereDecoder decoder;
  LatentPrior prior;
};

// The networks of the pipeline: the shape model of each category (loaded
// when first asked for) and the segmentation network (loaded when first
// asked for, and checked against the shape models its labels name).
// Not thread-safe.
class PipelineModels {
 public:
  PipelineModels(std::filesystem::path models_root, std::filesystem::path segmentation_dir,
                 std::filesystem::path classifier_dir = DefaultClassifierModelDir());

  // Throws std::runtime_error when the model cannot be loaded.
  const CategoryModel& Shape(Category category);
  // Throws std::runtime_error when the network cannot be loaded or was
  // trained for other shape models than those under models_root (checked
  // for every category loaded so far and every one loaded later).
  const SegmentationModel& Segmentation();
  // The object classifier of frames without masks (loaded when first asked
  // for). Throws std::runtime_error when it cannot be loaded.
  const ObjectClassifier& Classifier();
  // The categories loaded so far.
  const std::map<Category, std::shared_ptr<const CategoryModel>>& shapes() const { return shapes_; }
  // The sha256 of every shape model loaded so far and of the network (when
  // loaded), "<category>:<sha>" joined: what a cached result depends on.
  std::string WeightsKey() const;

 private:
  void CheckSegmentationFor(Category category) const;

  std::filesystem::path models_root_, segmentation_dir_, classifier_dir_;
  std::map<Category, std::shared_ptr<const CategoryModel>> shapes_;
  std::unique_ptr<SegmentationModel> segmentation_;
  std::unique_ptr<ObjectClassifier> classifier_;
};

// Points with a primitive label each (kDustLabel for dust) and, from the
// network, a confidence each (empty: all 1).
struct LabelledPoints {
  Eigen::Matrix3Xd points_in_camera;
  std::vector<int> labels;
  std::vector<float> confidences;
};

// The network's labels of the observed points (on its own draw of them);
// `up_in_camera` as SegmentationModel::Segment takes it.
LabelledPoints SegmentPoints(const SegmentationModel& network, Category category,
                             const Eigen::Matrix3Xd& points_in_camera, const Eigen::Vector3d* up_in_camera = nullptr);

// What the pipeline made of one instance.
struct ObjectReconstruction {
  InstanceAnnotation instance;
  int num_points = 0;
  // Empty with `reason` when there is no answer (too few points or
  // primitives, a failed RANSAC, a model that cannot be loaded).
  std::optional<ObjectEstimate> estimate;
  std::string reason;
  // The observed points the labels put on the object (not dust), in the
  // camera's frame: what the refinement fits, and what a fusion of several
  // frames fits again (pipeline/fuse.h). Empty without an estimate.
  Eigen::Matrix3Xd on_object_points_in_camera;
  // The refinement against the depth, when it ran (options.refine).
  std::optional<DepthRefineSummary> refine;
  // The plane the joint refinement held the object on, or why there was
  // none (not looked for: both empty).
  std::optional<SupportPlane> support_plane;
  std::string support_plane_reason;
  // Wall time of each stage, milliseconds (mesh: within the estimate).
  double observe_ms = 0.0, segment_ms = 0.0, shape_ms = 0.0, pose_ms = 0.0, mesh_ms = 0.0, refine_ms = 0.0;
};

// What is refined against the observed depth after the estimate.
enum class RefineMode {
  kNone,   // the estimate as it is
  kPose,   // rotation, translation and scale of the decoded mesh (refine/depth_refine.h)
  kJoint,  // z with rotation, translation and scale through g_f (refine/shape_refine.h)
};
const char* Name(RefineMode mode);
// "none", "pose" or "joint"; throws std::invalid_argument naming the valid ones.
RefineMode ParseRefineMode(const std::string& name);

// Starting poses of the joint refinement besides the estimate's. Each is
// refined as the estimate is, and the one of lowest refined cost is kept: a
// start replaces the estimate's only below cost_ratio of its cost. The
// refinement summary's `hypothesis` names the kept start: 0 the estimate,
// 2 the upright one, 4, 6, 8, 10 the lying ones (+x, -x, +z, -z), each odd
// number the half turn of the even one before it.
struct PoseStartOptions {
  // The estimate set upright on its support plane (its y axis turned onto
  // the plane's normal by the smallest rotation), when the two are between
  // min_tilt_deg and max_tilt_deg apart; needs a plane.
  bool upright = false;
  double min_tilt_deg = 5.0;
  double max_tilt_deg = 60.0;
  // The estimate laid on its side: turned by +-90 degrees about its x and
  // its z axes, when its y is within max_tilt_deg of the plane's normal;
  // needs a plane.
  bool lying = false;
  // The estimate (and the upright and lying starts) turned by 180 degrees
  // about its y axis, for the categories without a symmetry axis about y.
  bool half_turn = false;
  // Another start replaces the estimate's only when its refined cost is
  // below this share of the estimate's; in (0, 1].
  double cost_ratio = 0.9;

  // Throws std::invalid_argument naming the field.
  void Check() const;
};

// The starting poses made from the estimate `camera_from_object` (itself
// first), each with its number in PoseStartOptions' numbering.
std::vector<std::pair<int, Sim3d>> PoseStarts(const Sim3d& camera_from_object, Category category,
                                              const SupportPlane* plane, const PoseStartOptions& options);

struct FramePipelineOptions {
  ObserveOptions observe;
  ObjectEstimateOptions estimate;
  // Objects with fewer observed points get no answer; >= 1.
  int min_points = 30;
  // Refinement against the depth: kPose refines the decoded mesh's pose
  // (needs estimate.decode_mesh) with depth_refine; kJoint refines z and
  // the pose with shape_refine, then decodes the mesh of the refined z.
  // kJoint by default: what the measurements say (docs/method.md, "Refinement").
  RefineMode refine = RefineMode::kJoint;
  DepthRefineOptions depth_refine;
  ShapeRefineOptions shape_refine;
  // kJoint: the starting poses besides the estimate's.
  PoseStartOptions starts;
  // kJoint's support plane, looked for when shape_refine.support_weight > 0
  // or the starts need it (and for the up of a gravity-frame network).
  SupportPlaneOptions support_plane;
  // Seeds the points' draw (with the frame's name and the instance id).
  uint64_t seed = 0;
  // The largest metric extent of its box an object of each category can
  // have, [min, max] in metres; an estimate outside it gets no answer, with
  // the reason (wrong depth units or a mask over two objects make such
  // sizes). A category without an entry is not checked. Each 0 < min < max.
  std::map<Category, std::array<double, 2>> plausible_size_m = DefaultPlausibleSizes();

  // Generous bounds around the NOCS objects' sizes (a mug 8 to 15 cm, a
  // laptop 25 to 50 cm).
  static std::map<Category, std::array<double, 2>> DefaultPlausibleSizes();
  // Throws std::invalid_argument naming the field.
  void Check() const;
};

// Why an estimate's size is implausible (plausible_size_m), or nullopt when
// it is plausible or its category has no range.
std::optional<std::string> ImplausibleSizeReason(Category category, const ObjectEstimate& estimate,
                                                 const FramePipelineOptions& options);

// Labels (`labels` when given, else the network's), estimates, meshes and
// refines one observed object; `frame` (may be null) gives the refinement
// its free-space term. Bad options throw std::invalid_argument; everything
// else that goes wrong is the object's `reason`.
ObjectReconstruction EstimateObservedObject(const InstanceAnnotation& instance, const ObservedPoints& points,
                                            PipelineModels& models, const FramePipelineOptions& options,
                                            const LabelledPoints* labels = nullptr, const RgbdFrame* frame = nullptr);

// An estimated object's score as the predictions rank it: the estimate's,
// times the classifier's probability where the mask was found in the depth
// (FrameData::mask_source "found").
double PredictionScore(const FrameData& data, const ObjectReconstruction& object);

struct FrameReconstruction {
  std::string name;
  // One per annotated instance of the frame, by increasing id.
  std::vector<ObjectReconstruction> objects;
  // The frame's own problems (FrameData::problems) and each object's
  // reason, naming the frame and instance.
  std::vector<std::string> problems;
};

// Labels that replace the network's for one instance of a frame (the
// oracle's: gcasp reconstruct --labels oracle); nullopt with `reason` set
// when there are none (the instance then has no answer).
using InstanceLabeller = std::function<std::optional<LabelledPoints>(
    const FrameData& data, const InstanceAnnotation& instance, const ObservedPoints& points, std::string* reason)>;

// Observes and estimates every annotated instance of the frame with the
// network's labels, or the labeller's when one is given. One object that
// fails does not stop the others.
FrameReconstruction ReconstructFrameObjects(const FrameData& data, PipelineModels& models,
                                            const FramePipelineOptions& options, const InstanceLabeller& labeller = {});

}  // namespace gcasp
