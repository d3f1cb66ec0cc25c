#include "gcasp/pipeline/estimate_dataset.h"

#include <algorithm>
#include <map>
#include <memory>
#include <nlohmann/json.hpp>
#include <numeric>
#include <random>
#include <stdexcept>

#include "gcasp/core/backproject.h"
#include "gcasp/core/file_util.h"
#include "gcasp/core/json_file.h"
#include "gcasp/core/logging.h"
#include "gcasp/core/nocs.h"
#include "gcasp/core/progress.h"
#include "gcasp/core/statistics.h"
#include "gcasp/detect/classifier_examples.h"
#include "gcasp/eval/box_iou.h"
#include "gcasp/eval/pose_error.h"
#include "gcasp/geometry/similarity.h"
#include "gcasp/io/nocs_dataset.h"
#include "gcasp/pipeline/records_json.h"
#include "gcasp/scene/model_lookup.h"
#include "gcasp/shape/shape_eval.h"

namespace gcasp {
namespace fs = std::filesystem;

void DatasetEstimateOptions::Check() const {
  if (data_dir.empty()) throw std::invalid_argument("DatasetEstimateOptions.data_dir is empty");
  oracle.Check();
  estimate.Check();
  starts.Check();
  oracle_fit.Check();
  observe.Check();
  depth_refine.Check();
  shape_refine.Check();
  support_plane.Check();
  if (min_points < 1) throw std::invalid_argument("DatasetEstimateOptions.min_points must be >= 1");
  if (oracle_surface_points < 100)
    throw std::invalid_argument("DatasetEstimateOptions.oracle_surface_points must be >= 100");
  if (max_frames < 0) throw std::invalid_argument("DatasetEstimateOptions.max_frames must be >= 0");
  if (chamfer_points < 100) throw std::invalid_argument("DatasetEstimateOptions.chamfer_points must be >= 100");
  find.Check();
  if (!(found_match_iou > 0 && found_match_iou <= 1))
    throw std::invalid_argument("DatasetEstimateOptions.found_match_iou must be in (0, 1]");
  if (labels == LabelSource::kOracle && instances == InstanceSource::kFound) {
    throw std::invalid_argument(
        "DatasetEstimateOptions.instances: oracle labels need given instances (the ground truth's), not found ones");
  }
}

namespace {

constexpr const char* kOracleCacheFormat = "gcasp-oracle-latents/1";

// The cache's key of one z*: mesh, model weights and fit settings.
std::string OracleKey(const fs::path& mesh, const std::string& weights_sha256, const DatasetEstimateOptions& o) {
  return mesh.lexically_normal().string() + "|" + weights_sha256 + "|" + std::to_string(o.oracle_fit.iterations) + "x" +
         std::to_string(o.oracle_fit.points_per_iteration) + "/" + std::to_string(o.oracle_surface_points) + "/" +
         std::to_string(o.seed);
}

// A cached z* and, when it was measured, its chamfer distance (with that
// many points).
struct CachedLatent {
  std::vector<float> z;
  double chamfer = -1.0;
  int chamfer_points = 0;
};

std::map<std::string, CachedLatent> ReadOracleCache(const fs::path& path) {
  std::map<std::string, CachedLatent> cache;
  if (path.empty() || !fs::exists(path)) return cache;
  try {
    const nlohmann::json j = ReadJsonFile(path);
    if (j.value("format", "") != kOracleCacheFormat) {
      LOG(WARNING) << path.string() << ": not a " << kOracleCacheFormat << " file; ignored (will be rewritten)";
      return cache;
    }
    for (const auto& e : j.at("entries")) {
      cache[e.at("key").get<std::string>()] = {e.at("z").get<std::vector<float>>(), e.value("chamfer", -1.0),
                                               e.value("chamfer_points", 0)};
    }
  } catch (const std::exception& e) {
    LOG(WARNING) << path.string() << ": unreadable oracle cache (" << e.what() << "); ignored (will be rewritten)";
    cache.clear();
  }
  return cache;
}

void WriteOracleCache(const fs::path& path, const std::map<std::string, CachedLatent>& cache) {
  nlohmann::json entries = nlohmann::json::array();
  for (const auto& [key, value] : cache) {
    entries.push_back(
        {{"key", key}, {"z", value.z}, {"chamfer", value.chamfer}, {"chamfer_points", value.chamfer_points}});
  }
  WriteTextAtomically(path, nlohmann::json{{"format", kOracleCacheFormat}, {"entries", entries}}.dump() + "\n");
}

// What one ReadDatasetObservations did for the oracle: z* taken from the
// training latents, the cache or fitted, and the fits by mesh content.
struct OracleRun {
  int trained = 0, cached = 0, fitted = 0;
  // z* fitted in this run by the mesh file's sha256 and the fit settings.
  std::map<std::string, LatentCode> fitted_by_content;
  int measured = 0;  // chamfer distances computed (the cache is rewritten when > 0)
};

// The index of a ground-truth object's shape among the model's training
// shapes (its model is "<synset>/<shape id>"), or -1.
int TrainingShapeIndex(const ShapeModel& model, const std::string& object_model) {
  const std::string id = object_model.substr(object_model.rfind('/') + 1);
  const auto& ids = model.training_shape_ids();
  const auto found = std::find(ids.begin(), ids.end(), id);
  return found == ids.end() ? -1 : static_cast<int>(found - ids.begin());
}

// The oracle's z* of one mesh: the shape's own training latent when the
// model was trained on it, else from the cache or fitted to the mesh.
OracleShape MakeOracleShape(const CategoryModel& cm, const fs::path& model_path, const ObjectPose& gt,
                            const DatasetEstimateOptions& options, std::map<std::string, CachedLatent>& cache,
                            ObjectModelCache& meshes, OracleRun& counts) {
  OracleShape shape;
  shape.mesh_path = model_path;
  const int trained = options.use_training_latents ? TrainingShapeIndex(cm.model, gt.model) : -1;
  if (trained >= 0 && !options.measure_shape) {
    // Neither the mesh nor the chamfer are needed.
    shape.z = cm.model.TrainingLatent(trained);
    shape.spheres = cm.decoder.Spheres(shape.z);
    ++counts.trained;
    return shape;
  }
  shape.mesh_in_object = meshes.Load(model_path).mesh_in_object;
  if (options.labels == LabelSource::kNetwork && trained < 0) {
    // The network's labels need no z*: only the mesh, for the chamfer
    // distance of the estimate (z*'s own chamfer stays unmeasured).
    return shape;
  }
  const std::string key =
      OracleKey(model_path, cm.model.provenance().weights_sha256, options) + (trained >= 0 ? "/trained" : "");
  auto cached = cache.find(key);
  if (cached != cache.end() && static_cast<int>(cached->second.z.size()) == cm.decoder.latent_dim()) {
    shape.z = Eigen::Map<const LatentCode>(cached->second.z.data(), cm.decoder.latent_dim());
    ++counts.cached;
  } else if (trained >= 0) {
    shape.z = cm.model.TrainingLatent(trained);
    ++counts.trained;
  } else if (const auto same = counts.fitted_by_content.find(Sha256OfFile(model_path) + key.substr(key.find('|')));
             same != counts.fitted_by_content.end()) {
    // The same mesh under another path (a synthetic dataset's CAMERA and
    // Real splits each have a copy): the fit is the same.
    shape.z = same->second;
    ++counts.cached;
  } else {
    std::mt19937_64 surface_rng(options.seed + StableHash(model_path.filename().string()));
    const Eigen::Matrix3Xf surface =
        shape.mesh_in_object.SampleSurface(options.oracle_surface_points, surface_rng).cast<float>();
    shape.z = FitLatentToSurface(cm.model, surface, options.oracle_fit).z;
    counts.fitted_by_content[Sha256OfFile(model_path) + key.substr(key.find('|'))] = shape.z;
    ++counts.fitted;
  }
  CachedLatent& entry = cache[key];
  entry.z.assign(shape.z.data(), shape.z.data() + shape.z.size());
  if (options.measure_shape) {
    if (entry.chamfer < 0 || entry.chamfer_points != options.chamfer_points) {
      ShapeEvalOptions eval_options;
      eval_options.chamfer_points = options.chamfer_points;
      eval_options.mesh = options.estimate.mesh;
      const ShapeReconstruction r = CompareWithReference(cm.model, shape.z, shape.mesh_in_object, eval_options);
      entry.chamfer = r.error.empty() ? r.chamfer : -1.0;
      entry.chamfer_points = options.chamfer_points;
      ++counts.measured;
    }
    shape.chamfer = entry.chamfer;
  }
  shape.spheres = cm.decoder.Spheres(shape.z);
  return shape;
}

// Whether a mug's handle is seen in `in_object` (observed object
// coordinates, NOCS frame: centred on the box, handle towards +x): NOCS
// counts a mug whose handle is hidden as symmetric about y
// (gt_handle_visibility). The body is round and the handle thin, so the
// body's diameter is the box's depth in z and the body ends at
// x_min + depth; the handle is seen when at least 10 points lie beyond
// that by 0.02 or more.
bool MugHandleSeen(const Eigen::Matrix3Xd& in_object, const TriangleMesh& mesh_in_object) {
  const Eigen::Vector3d lower = mesh_in_object.vertices.rowwise().minCoeff();
  const Eigen::Vector3d upper = mesh_in_object.vertices.rowwise().maxCoeff();
  const double body_ends = lower.x() + (upper.z() - lower.z());
  int on_handle = 0;
  for (Eigen::Index i = 0; i < in_object.cols(); ++i) on_handle += in_object(0, i) > body_ends + 0.02;
  return on_handle >= 10;
}

// Ground truth of a frame that has a NOCS coordinate map but no ground-truth
// file (REAL275 training frames): per instance, the similarity that maps the
// map's object coordinates onto the back-projected depth (RANSAC-Umeyama,
// 1 cm inliers), the NOCS size from the instance's model, and for mugs
// whether the handle is seen (MugHandleSeen). Instances without a model or
// a fit go to `problems`.
std::vector<ObjectPose> GroundTruthFromCoordMap(const FrameData& data, const fs::path& root, ObjectModelCache& meshes,
                                                std::vector<std::string>& problems) {
  std::vector<ObjectPose> poses;
  for (const InstanceAnnotation& instance : data.frame.instances) {
    const BackprojectedPoints points = BackprojectInstance(data.frame, instance.instance_id);
    Eigen::Matrix3Xd in_object(3, static_cast<Eigen::Index>(points.pixels.size()));
    Eigen::Matrix3Xd in_camera(3, in_object.cols());
    Eigen::Index n = 0;
    for (size_t i = 0; i < points.pixels.size(); ++i) {
      const cv::Vec3f c = data.nocs_coord.at<cv::Vec3f>(points.pixels[i].y(), points.pixels[i].x());
      if (c[0] == 0.0f && c[1] == 0.0f && c[2] == 0.0f) continue;
      in_object.col(n) = ObjectFromNocsColor(Eigen::Vector3d(c[0], c[1], c[2]));
      in_camera.col(n++) = points.points_in_camera.col(static_cast<Eigen::Index>(i));
    }
    const std::string what = data.frame.name + " instance " + std::to_string(instance.instance_id);
    ObjectPose pose;
    pose.instance_id = instance.instance_id;
    pose.category = instance.category;
    pose.model = instance.model;
    const auto fit = n >= 30 ? EstimateSim3Ransac(in_object.leftCols(n), in_camera.leftCols(n), {}) : std::nullopt;
    const auto model_path = FindObjectModel(root, data.frame.name, pose);
    if (!fit || !model_path) {
      problems.push_back(what + ": no ground truth from the coord map (" +
                         (!fit ? std::to_string(n) + " coordinates, no fit" : "no model for '" + instance.model + "'") +
                         ")");
      continue;
    }
    pose.camera_from_object = fit->target_from_source;
    const ObjectModel& model = meshes.Load(*model_path);
    pose.nocs_size = model.normalization.nocs_size;
    if (pose.category == Category::kMug) {
      pose.handle_visible = MugHandleSeen(in_object.leftCols(n), model.mesh_in_object);
    }
    poses.push_back(pose);
  }
  return poses;
}

}  // namespace

struct OracleShapes::Impl {
  DatasetEstimateOptions options;
  PipelineModels& models;
  std::map<std::string, CachedLatent> cache;
  OracleRun counts;
  std::map<fs::path, int> of_mesh;
  ObjectModelCache meshes;
  std::vector<OracleShape> shapes;
};

OracleShapes::OracleShapes(const DatasetEstimateOptions& options, PipelineModels& models)
    : impl_(new Impl{options, models, ReadOracleCache(options.oracle_cache), {}, {}, {}, {}}) {}

OracleShapes::~OracleShapes() = default;

int OracleShapes::ShapeFor(const std::string& frame_name, const ObjectPose& gt) {
  Impl& m = *impl_;
  const CategoryModel& cm = m.models.Shape(gt.category);
  const auto model_path = FindObjectModel(m.options.data_dir, frame_name, gt);
  if (!model_path) throw std::runtime_error("no mesh for model '" + gt.model + "' (the oracle needs it)");
  const auto found = m.of_mesh.find(*model_path);
  if (found != m.of_mesh.end()) return found->second;
  if (m.options.training_shapes_only && TrainingShapeIndex(cm.model, gt.model) < 0) {
    throw std::runtime_error("'" + gt.model + "' is not a training shape of the model (training_shapes_only)");
  }
  m.shapes.push_back(MakeOracleShape(cm, *model_path, gt, m.options, m.cache, m.meshes, m.counts));
  return m.of_mesh[*model_path] = static_cast<int>(m.shapes.size()) - 1;
}

const OracleShape& OracleShapes::shape(int index) const { return impl_->shapes.at(static_cast<size_t>(index)); }

std::vector<OracleShape> OracleShapes::TakeShapes() { return std::move(impl_->shapes); }

ObjectModelCache& OracleShapes::meshes() { return impl_->meshes; }

void OracleShapes::Finish() {
  const Impl& m = *impl_;
  if (!m.options.oracle_cache.empty() && m.counts.fitted + m.counts.measured > 0) {
    WriteOracleCache(m.options.oracle_cache, m.cache);
  }
  LOG(INFO) << "oracle z*: " << m.of_mesh.size() << " meshes (" << m.counts.trained << " training latents, "
            << m.counts.cached << " from the cache, " << m.counts.fitted << " fitted)";
}

LabelledPoints OracleLabelsFor(const ObservedPoints& points, const ObjectPose& ground_truth, const OracleShape& shape,
                               const OracleLabelOptions& options) {
  LabelledPoints out;
  out.points_in_camera = points.points_in_camera;
  out.labels =
      OracleLabels(points.points_in_camera, points.on_object, ground_truth.camera_from_object, shape.spheres, options);
  return out;
}

namespace {

// Whether the frame's objects are observed through found instances (never
// with oracle labels: they need each object's own ground truth).
bool ObservesFound(const DatasetEstimateOptions& options, const RgbdFrame& frame) {
  return options.labels != LabelSource::kOracle && FindsInstances(options.instances, frame);
}

// The frame with the instances to observe: its own, or (`found` set) the
// found ones.
FrameData ObservedFrame(const FrameData& data, const DatasetEstimateOptions& options, PipelineModels& models,
                        std::optional<FoundInstances>& found) {
  if (!ObservesFound(options, data.frame)) return data;
  found = FindInstances(data.frame, models.Classifier(), options.find);
  FrameData observed = data;
  UseFoundInstances(*found, observed);
  return observed;
}

// A found instance as the object observed through it.
void ObserveAsFound(const FoundInstance& f, ObservedObject& object) {
  object.mask_source = "found";
  object.instance_id = f.candidate.id;
  object.category = f.category;
  object.class_probability = f.score;
}

// The objects of a frame to observe: its ground truth through its own
// instances, or (`found` not null) each through the found instance that
// covers it, and the found instances that cover none.
std::vector<ObservedObject> FrameObjects(const FrameData& data, const FoundInstances* found,
                                         const DatasetEstimateOptions& options) {
  std::vector<CandidateMatch> matches;  // by found instance: the ground truth it covers
  if (found) matches = MatchFoundInstances(*found, data.frame, options.found_match_iou);
  std::vector<ObservedObject> out;
  for (const ObjectPose& gt : data.ground_truth) {
    ObservedObject object;
    object.ground_truth = gt;
    object.instance_id = gt.instance_id;
    object.category = gt.category;
    if (found) {
      object.mask_source = "found";
      const auto it = std::find_if(matches.begin(), matches.end(),
                                   [&](const CandidateMatch& m) { return m.instance_id == gt.instance_id; });
      if (it == matches.end()) {
        object.reason = "not found (no found instance covers it at mask IoU >= " +
                        std::to_string(options.found_match_iou).substr(0, 4) + ")";
      } else {
        ObserveAsFound(found->instances[static_cast<size_t>(it - matches.begin())], object);
        object.found_iou = it->iou;
      }
    }
    out.push_back(std::move(object));
  }
  for (size_t k = 0; found && k < found->instances.size(); ++k) {
    if (matches[k].instance_id != kNoInstance) continue;
    ObservedObject object;
    object.has_ground_truth = false;
    ObserveAsFound(found->instances[k], object);
    out.push_back(std::move(object));
  }
  return out;
}

}  // namespace

DatasetObservations ReadDatasetObservations(const DatasetEstimateOptions& options) {
  options.Check();
  NocsReadOptions read;
  read.read_coord = options.ground_truth_from_coord;
  read.read_imperfect_mask = options.observe.use_imperfect_masks;
  const NocsDataset dataset(options.data_dir, read);
  DatasetObservations out;
  out.models =
      std::make_shared<PipelineModels>(options.models_root, options.segmentation_model, options.classifier_model);
  OracleShapes oracle(options, *out.models);

  const size_t n_frames =
      options.max_frames > 0 ? std::min<size_t>(options.max_frames, dataset.NumFrames()) : dataset.NumFrames();
  Progress progress("frames", n_frames);
  for (size_t f = 0; f < n_frames; ++f) {
    const std::string& name = dataset.FrameName(f);
    FrameData data;
    try {
      data = dataset.ReadFrame(f);
    } catch (const std::exception& e) {
      out.problems.push_back(e.what());
      progress.Advance();
      continue;
    }
    for (const auto& p : data.problems) out.problems.push_back(p);
    if (data.ground_truth.empty() && options.ground_truth_from_coord && !data.nocs_coord.empty()) {
      data.ground_truth = GroundTruthFromCoordMap(data, options.data_dir, oracle.meshes(), out.problems);
    }
    if (data.ground_truth.empty()) {
      out.problems.push_back(name + ": no ground truth; the oracle needs it (frame skipped)");
      progress.Advance();
      continue;
    }
    const size_t frame_index = out.frames.size();
    std::optional<FoundInstances> found;
    const FrameData observed = ObservedFrame(data, options, *out.models, found);
    RgbdFrame depth;
    if (options.refine != RefineMode::kNone || options.find_support_planes) {
      depth.name = name;
      depth.intrinsics = data.frame.intrinsics;
      depth.depth_m = data.frame.depth_m;
      depth.instance_ids = ObservedInstanceIds(observed, options.observe);  // the support plane's window
    }
    EvalFrame eval;
    eval.name = name;
    for (ObservedObject& object : FrameObjects(data, found ? &*found : nullptr, options)) {
      object.frame_index = frame_index;
      const ObjectPose& gt = object.ground_truth;
      if (object.has_ground_truth) {
        eval.gt_categories.push_back(gt.category);
        eval.gt_camera_from_object.push_back(gt.camera_from_object.ToMatrix());
        eval.gt_sizes.push_back(gt.nocs_size);
        eval.gt_handle_visible.push_back(gt.handle_visible);
      }
      if (!object.reason.empty()) {
        out.objects.push_back(std::move(object));
        continue;
      }
      try {
        if (object.has_ground_truth) object.oracle_shape = oracle.ShapeFor(name, gt);  // z*, once per mesh
        object.points = ObserveInstance(observed, object.instance_id, options.observe,
                                        ObservationSeed(options.seed, name, object.instance_id));
        if (options.find_support_planes) {
          object.support_plane = FindSupportPlane(depth, object.instance_id, options.support_plane).plane;
        }
      } catch (const std::exception& e) {
        object.reason = e.what();
        out.problems.push_back(name + " instance " + std::to_string(object.instance_id) + ": " + e.what());
      }
      out.objects.push_back(std::move(object));
    }
    out.frames.push_back(std::move(eval));
    out.frame_names.push_back(name);
    if (options.refine != RefineMode::kNone) out.depth_frames.push_back(std::move(depth));
    progress.Advance(1, name);
  }
  oracle.Finish();
  out.oracle_shapes = oracle.TakeShapes();
  return out;
}

DatasetEstimateResult EstimateObservations(const DatasetObservations& observations,
                                           const DatasetEstimateOptions& options, int max_frames) {
  options.Check();
  if (max_frames < 0) throw std::invalid_argument("EstimateObservations: max_frames must be >= 0");
  const size_t n_frames =
      max_frames > 0 ? std::min<size_t>(max_frames, observations.frames.size()) : observations.frames.size();
  DatasetEstimateResult result;
  result.frames.assign(observations.frames.begin(), observations.frames.begin() + static_cast<long>(n_frames));
  result.frame_names.assign(observations.frame_names.begin(),
                            observations.frame_names.begin() + static_cast<long>(n_frames));
  result.problems = observations.problems;
  FramePipelineOptions pipeline;
  pipeline.observe = options.observe;
  pipeline.estimate = options.estimate;
  pipeline.min_points = options.min_points;
  pipeline.refine = options.refine;
  pipeline.depth_refine = options.depth_refine;
  pipeline.shape_refine = options.shape_refine;
  pipeline.starts = options.starts;
  pipeline.support_plane = options.support_plane;
  if (options.refine != RefineMode::kNone && observations.depth_frames.size() != observations.frames.size()) {
    throw std::invalid_argument("EstimateObservations: a refinement needs observations read with one (their depth)");
  }
  // Load (and check) the network first: a network made for other shape
  // models fails the run, not every object.
  if (options.labels == LabelSource::kNetwork) observations.models->Segmentation();
  for (size_t i = 0; i < observations.objects.size(); ++i) {
    const ObservedObject& object = observations.objects[i];
    if (object.frame_index >= n_frames) break;
    const ObjectPose& gt = object.ground_truth;
    ObjectRecord record;
    record.frame = observations.frame_names[object.frame_index];
    record.instance_id = object.has_ground_truth ? gt.instance_id : object.instance_id;
    record.category = object.category;
    if (object.has_ground_truth) record.gt_category = gt.category;
    record.model = gt.model;
    record.mask_source = object.mask_source;
    record.found_iou = object.found_iou;
    record.num_points = static_cast<int>(object.points.points_in_camera.cols());
    if (!object.reason.empty() || (object.has_ground_truth && object.oracle_shape < 0)) {
      record.reason = object.reason;
      result.objects.push_back(std::move(record));
      continue;
    }
    const OracleShape* oracle =
        object.has_ground_truth ? &observations.oracle_shapes.at(static_cast<size_t>(object.oracle_shape)) : nullptr;
    if (oracle) record.oracle_chamfer = oracle->chamfer;
    std::optional<LabelledPoints> oracle_labels;
    if (options.labels == LabelSource::kOracle) {
      OracleLabelOptions oracle_options = options.oracle;
      oracle_options.seed = options.oracle.seed + i;
      oracle_labels = OracleLabelsFor(object.points, gt, *oracle, oracle_options);
    }
    pipeline.estimate.random_shape_seed = options.estimate.random_shape_seed + i;
    const ObjectReconstruction reconstruction = EstimateObservedObject(
        {object.instance_id, object.category, gt.model}, object.points, *observations.models, pipeline,
        oracle_labels ? &*oracle_labels : nullptr,
        observations.depth_frames.empty() ? nullptr : &observations.depth_frames[object.frame_index]);
    if (!reconstruction.estimate) {
      record.reason = reconstruction.reason;
      result.objects.push_back(std::move(record));
      continue;
    }
    const ObjectEstimate& e = *reconstruction.estimate;
    record.summary = e.summary;
    record.refine = reconstruction.refine;
    record.support_plane = reconstruction.support_plane;
    record.support_plane_reason = reconstruction.support_plane_reason;
    record.score = e.score * object.class_probability;
    EvalFrame& eval = result.frames[object.frame_index];
    eval.pred_categories.push_back(object.category);
    eval.pred_camera_from_object.push_back(e.camera_from_object.ToMatrix());
    eval.pred_sizes.push_back(e.size);
    eval.pred_scores.push_back(record.score);
    if (object.has_ground_truth && object.category == gt.category) {
      const PoseError error = ComputePoseError(e.camera_from_object.ToMatrix(), gt.camera_from_object.ToMatrix(),
                                               gt.category, gt.handle_visible);
      record.rotation_error_deg = error.rotation_deg;
      record.translation_error_cm = error.translation_cm;
      record.iou_exact =
          SymmetricNocsBoxIoU(e.camera_from_object.ToMatrix(), gt.camera_from_object.ToMatrix(), e.size, gt.nocs_size,
                              gt.category, gt.category, gt.handle_visible, IouMode::kExact);
      if (options.measure_shape && !e.mesh.Empty()) {
        record.chamfer = SurfaceChamfer(e.mesh, oracle->mesh_in_object, options.chamfer_points, options.seed);
      }
    }
    result.objects.push_back(std::move(record));
  }
  return result;
}

DatasetEstimateResult EstimateDataset(const DatasetEstimateOptions& options) {
  return EstimateObservations(ReadDatasetObservations(options), options);
}

EstimateTimings SummarizeEstimates(const std::vector<ObjectRecord>& objects) {
  EstimateTimings t;
  std::vector<double> ms;
  double iterations = 0;
  for (const ObjectRecord& r : objects) {
    if (!r.reason.empty()) continue;
    ms.push_back(1e3 * (r.summary.shape_seconds + r.summary.pose_seconds + (r.refine ? r.refine->seconds : 0.0)));
    iterations += r.summary.shape.ransac_total_iterations > 0 ? r.summary.shape.ransac_total_iterations
                                                              : r.summary.shape.iterations;
  }
  t.num_estimated = static_cast<int>(ms.size());
  if (!ms.empty()) {
    t.median_ms = Median(ms);
    t.mean_iterations = iterations / static_cast<double>(ms.size());
  }
  return t;
}

std::string ObjectRecordsJson(const DatasetEstimateResult& result) {
  nlohmann::json objects = nlohmann::json::array();
  for (const ObjectRecord& r : result.objects) {
    nlohmann::json j = {{"frame", r.frame}, {"instance_id", r.instance_id}, {"category", std::string(Name(r.category))},
                        {"model", r.model}, {"mask_source", r.mask_source}, {"num_points", r.num_points}};
    if (r.gt_category) {
      j["gt_category"] = std::string(Name(*r.gt_category));
    } else {
      j["false_object"] = true;
    }
    if (r.found_iou >= 0) j["found_iou"] = r.found_iou;
    if (!r.reason.empty()) {
      j["no_answer"] = r.reason;
    } else {
      j["score"] = r.score;
      j["summary"] = {
          {"shape_iterations", r.summary.shape.iterations},   {"shape_initial_loss", r.summary.shape.initial_loss},
          {"shape_final_loss", r.summary.shape.final_loss},   {"shape_stop_reason", r.summary.shape.stop_reason},
          {"ransac_iterations", r.summary.ransac_iterations}, {"inliers", r.summary.num_inliers},
          {"inlier_rmse_m", r.summary.inlier_rmse_m},         {"shape_seconds", r.summary.shape_seconds},
          {"pose_seconds", r.summary.pose_seconds},           {"mesh_seconds", r.summary.mesh_seconds}};
      if (r.refine) j["refine"] = RefineSummaryJson(*r.refine);
      AddSupportPlaneJson(r.support_plane, r.support_plane_reason, j);
    }
    if (r.rotation_error_deg >= 0) {
      j["rotation_error_deg"] = r.rotation_error_deg;
      j["translation_error_cm"] = r.translation_error_cm;
      j["iou_exact"] = r.iou_exact;
    }
    if (r.chamfer >= 0) j["chamfer_x1e3"] = r.chamfer * 1e3;
    if (r.oracle_chamfer >= 0) j["oracle_chamfer_x1e3"] = r.oracle_chamfer * 1e3;
    objects.push_back(j);
  }
  nlohmann::json out = {{"objects", objects}, {"problems", result.problems}};
  return out.dump(1) + "\n";
}

}  // namespace gcasp
