#include "gcasp/pipeline/frame_pipeline.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <numbers>
#include <numeric>
#include <random>
#include <stdexcept>

#include "gcasp/core/backproject.h"
#include "gcasp/core/logging.h"
#include "gcasp/segment/primitive_labels.h"

namespace gcasp {
namespace fs = std::filesystem;

double MillisecondsSince(std::chrono::steady_clock::time_point start) {
  return std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
}

uint64_t StableHash(const std::string& text) {
  uint64_t h = 14695981039346656037ULL;
  for (unsigned char c : text) h = (h ^ c) * 1099511628211ULL;
  return h;
}

uint64_t ObservationSeed(uint64_t seed, const std::string& frame_name, int32_t instance_id) {
  return seed ^ StableHash(frame_name + "#" + std::to_string(instance_id));
}

void ObserveOptions::Check() const {
  if (max_points_per_object < 0) throw std::invalid_argument("ObserveOptions.max_points_per_object must be >= 0");
}

const cv::Mat& ObservedInstanceIds(const FrameData& data, const ObserveOptions& options) {
  return options.use_imperfect_masks && !data.imperfect_instance_ids.empty() ? data.imperfect_instance_ids
                                                                             : data.frame.instance_ids;
}

ObservedPoints ObserveInstance(const FrameData& data, int32_t instance_id, const ObserveOptions& options,
                               uint64_t seed) {
  options.Check();
  const cv::Mat& exact = data.frame.instance_ids;
  const cv::Mat& mask = ObservedInstanceIds(data, options);
  const cv::Mat selected = (mask == instance_id);
  BackprojectedPoints points = BackprojectDepth(data.frame.depth_m, data.frame.intrinsics, selected);
  ObservedPoints out;
  out.on_object.reserve(points.pixels.size());
  for (const auto& px : points.pixels) out.on_object.push_back(exact.at<int32_t>(px.y(), px.x()) == instance_id);
  const Eigen::Index n = points.points_in_camera.cols();
  if (options.max_points_per_object == 0 || n <= options.max_points_per_object) {
    out.points_in_camera = std::move(points.points_in_camera);
    return out;
  }
  std::vector<Eigen::Index> order(static_cast<size_t>(n));
  std::iota(order.begin(), order.end(), 0);
  std::mt19937_64 rng(seed);
  std::shuffle(order.begin(), order.end(), rng);
  order.resize(static_cast<size_t>(options.max_points_per_object));
  out.points_in_camera.resize(3, static_cast<Eigen::Index>(order.size()));
  std::vector<char> kept_on(order.size());
  for (size_t q = 0; q < order.size(); ++q) {
    out.points_in_camera.col(static_cast<Eigen::Index>(q)) = points.points_in_camera.col(order[q]);
    kept_on[q] = out.on_object[static_cast<size_t>(order[q])];
  }
  out.on_object = std::move(kept_on);
  return out;
}

PipelineModels::PipelineModels(fs::path models_root, fs::path segmentation_dir, fs::path classifier_dir)
    : models_root_(std::move(models_root)),
      segmentation_dir_(std::move(segmentation_dir)),
      classifier_dir_(std::move(classifier_dir)) {}

const ObjectClassifier& PipelineModels::Classifier() {
  if (!classifier_) classifier_ = std::make_unique<ObjectClassifier>(ObjectClassifier::Load(classifier_dir_));
  return *classifier_;
}

const CategoryModel& PipelineModels::Shape(Category category) {
  const auto found = shapes_.find(category);
  if (found != shapes_.end()) return *found->second;
  ShapeModel model = ShapeModel::Load(ShapeModelDir(models_root_, category));
  SphereDecoder decoder = SphereDecoder::FromModel(model);
  auto& slot = shapes_[category];
  LatentPrior prior = MakeLatentPrior(model);
  slot = std::make_shared<const CategoryModel>(CategoryModel{std::move(model), std::move(decoder), std::move(prior)});
  try {
    if (segmentation_) CheckSegmentationFor(category);
  } catch (...) {
    shapes_.erase(category);
    throw;
  }
  return *shapes_.at(category);
}

const SegmentationModel& PipelineModels::Segmentation() {
  if (!segmentation_) {
    segmentation_ = std::make_unique<SegmentationModel>(SegmentationModel::Load(segmentation_dir_));
    try {
      for (const auto& [category, cm] : shapes_) CheckSegmentationFor(category);
    } catch (...) {
      segmentation_.reset();
      throw;
    }
  }
  return *segmentation_;
}

void PipelineModels::CheckSegmentationFor(Category category) const {
  const auto& made_with = segmentation_->provenance().shape_models_sha256;
  const auto it = made_with.find(category);
  if (it == made_with.end() || it->second != shapes_.at(category)->model.provenance().weights_sha256) {
    throw std::runtime_error((segmentation_dir_ / "manifest.json").string() + ": trained for another " +
                             std::string(Name(category)) + " shape model than " +
                             ShapeModelDir(models_root_, category).string() +
                             " (its labels name that model's spheres); retrain it or use the models "
                             "it names");
  }
}

std::string PipelineModels::WeightsKey() const {
  std::string key;
  for (const auto& [category, cm] : shapes_) {
    key += std::string(Name(category)) + ":" + cm->model.provenance().weights_sha256 + ";";
  }
  if (segmentation_) key += "segment:" + segmentation_->provenance().weights_sha256;
  if (classifier_) key += ";classify:" + classifier_->provenance().weights_sha256;
  return key;
}

LabelledPoints SegmentPoints(const SegmentationModel& network, Category category,
                             const Eigen::Matrix3Xd& points_in_camera, const Eigen::Vector3d* up_in_camera) {
  const PointLabels labels = network.Segment(category, points_in_camera, up_in_camera);
  LabelledPoints out;
  out.points_in_camera.resize(3, static_cast<Eigen::Index>(labels.labels.size()));
  for (size_t i = 0; i < labels.labels.size(); ++i) {
    out.points_in_camera.col(static_cast<Eigen::Index>(i)) = points_in_camera.col(labels.source_index[i]);
  }
  out.labels = labels.labels;
  out.confidences = labels.confidences;
  return out;
}

const char* Name(RefineMode mode) {
  switch (mode) {
    case RefineMode::kNone:
      return "none";
    case RefineMode::kPose:
      return "pose";
    case RefineMode::kJoint:
      return "joint";
  }
  LOG(FATAL) << "unknown RefineMode " << static_cast<int>(mode);
}

RefineMode ParseRefineMode(const std::string& name) {
  for (const RefineMode mode : {RefineMode::kNone, RefineMode::kPose, RefineMode::kJoint}) {
    if (name == Name(mode)) return mode;
  }
  throw std::invalid_argument("unknown refinement '" + name + "' (none, pose or joint)");
}

void PoseStartOptions::Check() const {
  if (!(min_tilt_deg >= 0.0 && min_tilt_deg <= max_tilt_deg && max_tilt_deg <= 180.0)) {
    throw std::invalid_argument("PoseStartOptions.min_tilt_deg and max_tilt_deg must have 0 <= min <= max <= 180");
  }
  if (!(cost_ratio > 0.0 && cost_ratio <= 1.0)) {
    throw std::invalid_argument("PoseStartOptions.cost_ratio must be in (0, 1]");
  }
}

std::vector<std::pair<int, Sim3d>> PoseStarts(const Sim3d& camera_from_object, Category category,
                                              const SupportPlane* plane, const PoseStartOptions& options) {
  std::vector<std::pair<int, Sim3d>> starts = {{0, camera_from_object}};
  const Eigen::Vector3d up = camera_from_object.rotation * Eigen::Vector3d::UnitY();
  const Eigen::Vector3d normal = plane ? plane->normal_in_camera.normalized() : Eigen::Vector3d::Zero();
  const double tilt_deg = std::acos(std::clamp(up.dot(normal), -1.0, 1.0)) * 180.0 / std::numbers::pi;
  if (options.upright && plane != nullptr) {
    if (tilt_deg >= options.min_tilt_deg && tilt_deg <= options.max_tilt_deg) {
      Sim3d upright = camera_from_object;
      upright.rotation = (Eigen::Quaterniond::FromTwoVectors(up, normal) * camera_from_object.rotation).normalized();
      starts.emplace_back(2, upright);
    }
  }
  if (options.lying && plane != nullptr) {
    if (tilt_deg <= options.max_tilt_deg) {
      const Eigen::Vector3d axes[4] = {Eigen::Vector3d::UnitX(), -Eigen::Vector3d::UnitX(), Eigen::Vector3d::UnitZ(),
                                       -Eigen::Vector3d::UnitZ()};
      for (int k = 0; k < 4; ++k) {
        Sim3d lying = camera_from_object;
        lying.rotation =
            (camera_from_object.rotation * Eigen::Quaterniond(Eigen::AngleAxisd(std::numbers::pi / 2, axes[k])))
                .normalized();
        starts.emplace_back(4 + 2 * k, lying);
      }
    }
  }
  if (options.half_turn && Info(category).symmetry != Symmetry::kContinuousY) {
    const Eigen::Quaterniond half(Eigen::AngleAxisd(std::numbers::pi, Eigen::Vector3d::UnitY()));
    const size_t n = starts.size();
    for (size_t i = 0; i < n; ++i) {
      Sim3d turned = starts[i].second;
      turned.rotation = (turned.rotation * half).normalized();
      starts.emplace_back(starts[i].first + 1, turned);
    }
  }
  std::sort(starts.begin(), starts.end(), [](const auto& a, const auto& b) { return a.first < b.first; });
  return starts;
}

void FramePipelineOptions::Check() const {
  observe.Check();
  estimate.Check();
  depth_refine.Check();
  shape_refine.Check();
  support_plane.Check();
  starts.Check();
  if (min_points < 1) throw std::invalid_argument("FramePipelineOptions.min_points must be >= 1");
  if (refine == RefineMode::kPose && !estimate.decode_mesh) {
    throw std::invalid_argument("FramePipelineOptions.refine needs estimate.decode_mesh (it refines the mesh's pose)");
  }
  for (const auto& [category, range] : plausible_size_m) {
    if (!(range[0] > 0.0 && range[0] < range[1] && std::isfinite(range[1]))) {
      throw std::invalid_argument("FramePipelineOptions.plausible_size_m of " + std::string(Name(category)) +
                                  " must have 0 < min < max");
    }
  }
}

std::map<Category, std::array<double, 2>> FramePipelineOptions::DefaultPlausibleSizes() {
  return {{Category::kBottle, {0.04, 0.6}}, {Category::kBowl, {0.04, 0.6}},  {Category::kCamera, {0.03, 0.4}},
          {Category::kCan, {0.03, 0.4}},    {Category::kLaptop, {0.1, 0.8}}, {Category::kMug, {0.04, 0.4}}};
}

std::optional<std::string> ImplausibleSizeReason(Category category, const ObjectEstimate& estimate,
                                                 const FramePipelineOptions& options) {
  const auto range = options.plausible_size_m.find(category);
  if (range == options.plausible_size_m.end()) return std::nullopt;
  const double size_m = estimate.camera_from_object.scale * estimate.size.maxCoeff();
  if (size_m >= range->second[0] && size_m <= range->second[1]) return std::nullopt;
  char text[256];
  std::snprintf(text, sizeof(text),
                "implausible size: %.3g m across, a %s is %.3g to %.3g m (wrong depth units, depth_scale_m, or a "
                "mask over more than one object?)",
                size_m, std::string(Name(category)).c_str(), range->second[0], range->second[1]);
  return std::string(text);
}

namespace {

// The points the labels put on the object (not dust: the background an
// imperfect mask takes in would pull the shape onto the table).
Eigen::Matrix3Xd OnObjectPoints(const LabelledPoints& labels) {
  Eigen::Matrix3Xd on_object(3, labels.points_in_camera.cols());
  Eigen::Index n = 0;
  for (Eigen::Index i = 0; i < labels.points_in_camera.cols(); ++i) {
    if (labels.labels[static_cast<size_t>(i)] != kDustLabel) on_object.col(n++) = labels.points_in_camera.col(i);
  }
  return on_object.leftCols(n);
}

// Looks for the support plane of `out`'s instance once (the network's up
// and the refinement's plane are the same).
void FindObjectSupportPlane(const RgbdFrame& frame, const FramePipelineOptions& options, ObjectReconstruction& out) {
  if (out.support_plane || !out.support_plane_reason.empty()) return;
  SupportPlaneOrReason support = FindSupportPlane(frame, out.instance.instance_id, options.support_plane);
  out.support_plane = support.plane;
  out.support_plane_reason = std::move(support.reason);
}

// options.refine's refinement of `out.estimate` to its on-object points
// (decoded, for kJoint, after the refinement of z).
void RefineAgainstDepth(const CategoryModel& cm, const RgbdFrame* frame, const FramePipelineOptions& options,
                        ObjectReconstruction& out) {
  ObjectEstimate& e = *out.estimate;
  const uint64_t object_seed = static_cast<uint64_t>(out.instance.instance_id);
  if (options.refine == RefineMode::kPose && !e.mesh.Empty()) {
    DepthRefineOptions refine = options.depth_refine;
    refine.seed ^= object_seed;
    const DepthRefineResult refined = RefinePoseToDepth(e.mesh, e.camera_from_object, out.instance.category,
                                                        out.on_object_points_in_camera, frame, refine);
    e.camera_from_object = refined.camera_from_object;
    out.refine = refined.summary;
  } else if (options.refine == RefineMode::kJoint) {
    ShapeRefineOptions refine = options.shape_refine;
    refine.seed ^= object_seed;
    const auto start = std::chrono::steady_clock::now();
    if (frame != nullptr && (refine.support_weight > 0 || options.starts.upright || options.starts.lying)) {
      FindObjectSupportPlane(*frame, options, out);
    }
    const SupportPlane* plane = out.support_plane ? &*out.support_plane : nullptr;
    const Eigen::Matrix3Xd& on_object = out.on_object_points_in_camera;
    std::optional<ShapeRefineResult> best;
    for (const auto& [index, camera_from_object] :
         PoseStarts(e.camera_from_object, out.instance.category, plane, options.starts)) {
      ShapeRefineResult refined =
          RefineShapeToDepth(cm.model, cm.prior, e.z, camera_from_object, on_object, frame, plane, refine);
      refined.summary.hypothesis = index;
      const double bar =
          !best ? INFINITY
                : best->summary.final_cost * (best->summary.hypothesis == 0 ? options.starts.cost_ratio : 1.0);
      if (refined.summary.final_cost < bar) best = std::move(refined);
    }
    e.z = best->z;
    e.camera_from_object = best->camera_from_object;
    out.refine = best->summary;
    out.refine->seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    DecodeEstimateShape(cm.decoder, options.estimate.decode_mesh ? &cm.model : nullptr, options.estimate.mesh, e);
    out.mesh_ms = 1e3 * e.summary.mesh_seconds;
  }
  if (out.refine) out.refine_ms = 1e3 * out.refine->seconds;
}

}  // namespace

ObjectReconstruction EstimateObservedObject(const InstanceAnnotation& instance, const ObservedPoints& points,
                                            PipelineModels& models, const FramePipelineOptions& options,
                                            const LabelledPoints* labels, const RgbdFrame* frame) {
  options.Check();
  ObjectReconstruction out;
  out.instance = instance;
  out.num_points = static_cast<int>(points.points_in_camera.cols());
  if (out.num_points < options.min_points) {
    out.reason = std::to_string(out.num_points) + " observed points (fewer than " + std::to_string(options.min_points) +
                 ": too little valid depth in its mask)";
    return out;
  }
  try {
    const CategoryModel& cm = models.Shape(instance.category);
    LabelledPoints network_labels;
    if (!labels) {
      const auto start = std::chrono::steady_clock::now();
      const SegmentationModel& network = models.Segmentation();
      // A gravity-frame network takes the support plane's normal as up.
      if (frame != nullptr && network.architecture().axes == CloudAxes::kGravity) {
        FindObjectSupportPlane(*frame, options, out);
      }
      network_labels = SegmentPoints(network, instance.category, points.points_in_camera,
                                     out.support_plane ? &out.support_plane->normal_in_camera : nullptr);
      out.segment_ms = MillisecondsSince(start);
      labels = &network_labels;
    }
    ObjectEstimateOptions estimate_options = options.estimate;
    // The joint refinement changes z: its mesh is decoded once, after it.
    if (options.refine == RefineMode::kJoint) estimate_options.decode_mesh = false;
    ObjectEstimateOrReason estimate = EstimateObject(instance.category, cm.decoder, &cm.model, labels->points_in_camera,
                                                     labels->labels, estimate_options, labels->confidences);
    if (!estimate.estimate) {
      out.reason = estimate.reason;
      return out;
    }
    out.estimate = std::move(estimate.estimate);
    const ObjectEstimateSummary& s = out.estimate->summary;
    out.shape_ms = 1e3 * s.shape_seconds;
    out.pose_ms = 1e3 * s.pose_seconds;
    out.mesh_ms = 1e3 * s.mesh_seconds;
    out.on_object_points_in_camera = OnObjectPoints(*labels);
    RefineAgainstDepth(cm, frame, options, out);
  } catch (const std::exception& e) {
    out.reason = e.what();
  }
  return out;
}

double PredictionScore(const FrameData& data, const ObjectReconstruction& object) {
  CHECK(object.estimate) << "PredictionScore of an object without an estimate";
  return data.mask_source == "found" ? object.estimate->score * object.instance.score : object.estimate->score;
}

FrameReconstruction ReconstructFrameObjects(const FrameData& data, PipelineModels& models,
                                            const FramePipelineOptions& options, const InstanceLabeller& labeller) {
  options.Check();
  FrameReconstruction out;
  out.name = data.frame.name;
  out.problems = data.problems;
  // The frame as the refinement sees it: with the masks the points came from.
  RgbdFrame observed = data.frame;
  observed.instance_ids = ObservedInstanceIds(data, options.observe);
  for (const InstanceAnnotation& instance : data.frame.instances) {
    const auto start = std::chrono::steady_clock::now();
    const ObservedPoints points = ObserveInstance(data, instance.instance_id, options.observe,
                                                  ObservationSeed(options.seed, data.frame.name, instance.instance_id));
    const double observe_ms = MillisecondsSince(start);
    ObjectReconstruction object;
    std::optional<LabelledPoints> labels;
    std::string reason;
    if (labeller) labels = labeller(data, instance, points, &reason);
    if (labeller && !labels) {
      object.instance = instance;
      object.num_points = static_cast<int>(points.points_in_camera.cols());
      object.reason = reason;
    } else {
      object = EstimateObservedObject(instance, points, models, options, labels ? &*labels : nullptr, &observed);
    }
    object.observe_ms = observe_ms;
    if (object.estimate) {
      if (std::optional<std::string> why = ImplausibleSizeReason(instance.category, *object.estimate, options)) {
        object.estimate.reset();
        object.reason = *why;
      }
    }
    if (!object.estimate) {
      out.problems.push_back(data.frame.name + " instance " + std::to_string(instance.instance_id) + " (" +
                             std::string(Name(instance.category)) + "): " + object.reason);
    }
    out.objects.push_back(std::move(object));
  }
  return out;
}

const char* Name(InstanceSource source) {
  switch (source) {
    case InstanceSource::kGiven:
      return "given";
    case InstanceSource::kFound:
      return "found";
    case InstanceSource::kAuto:
      return "auto";
  }
  return "?";
}

InstanceSource ParseInstanceSource(const std::string& name) {
  if (name == "given") return InstanceSource::kGiven;
  if (name == "found") return InstanceSource::kFound;
  if (name == "auto") return InstanceSource::kAuto;
  throw std::invalid_argument("unknown instance source '" + name + "' (given, found or auto)");
}

bool FindsInstances(InstanceSource source, const RgbdFrame& frame) {
  return source == InstanceSource::kFound || (source == InstanceSource::kAuto && frame.instances.empty());
}

}  // namespace gcasp
