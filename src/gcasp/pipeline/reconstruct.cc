#include "gcasp/pipeline/reconstruct.h"

#include <algorithm>
#include <chrono>
#include <cstdlib>
#include <nlohmann/json.hpp>
#include <stdexcept>

#include "gcasp/core/file_lock.h"
#include "gcasp/core/file_util.h"
#include "gcasp/core/interrupt.h"
#include "gcasp/core/json_file.h"
#include "gcasp/core/logging.h"
#include "gcasp/core/output_path.h"
#include "gcasp/core/progress.h"
#include "gcasp/pipeline/records_json.h"
#include "gcasp/scene/scene.h"

namespace gcasp {
namespace fs = std::filesystem;

namespace {

// A non-negative integer environment variable, or nullopt when unset.
std::optional<int> EnvironmentInt(const char* name) {
  const char* value = std::getenv(name);
  if (!value || !*value) return std::nullopt;
  char* end = nullptr;
  const long v = std::strtol(value, &end, 10);
  if (*end != '\0' || v < 0 || v > 1000000) {
    throw std::invalid_argument(std::string(name) + "='" + value + "' is not a non-negative integer");
  }
  return static_cast<int>(v);
}

// The frame's scene: every estimated object with its decoded mesh (its box
// when the mesh is empty), posed by its estimate.
Scene EstimatedScene(const FrameData& data, const FrameReconstruction& objects) {
  Scene scene;
  scene.frame_name = data.frame.name;
  scene.intrinsics = data.frame.intrinsics;
  for (const ObjectReconstruction& o : objects.objects) {
    if (!o.estimate) continue;
    const ObjectEstimate& e = *o.estimate;
    SceneObject object;
    object.pose.instance_id = o.instance.instance_id;
    object.pose.category = o.instance.category;
    object.pose.camera_from_object = e.camera_from_object;
    object.pose.nocs_size = e.size;
    object.pose.score = PredictionScore(data, o);
    object.mesh_in_object = e.mesh.Empty() ? BoxMesh(e.size) : e.mesh;
    object.mesh_source = e.mesh.Empty() ? "box" : "estimate";
    scene.objects.push_back(std::move(object));
  }
  return scene;
}

nlohmann::json ClassScoresJson(const ClassScores& scores) {
  nlohmann::json j = nlohmann::json::object();
  for (int c = 0; c < kNumClasses; ++c) j[ClassName(c)] = scores.probability[static_cast<size_t>(c)];
  return j;
}

nlohmann::json BoxJson(const cv::Rect& box) { return {box.x, box.y, box.width, box.height}; }

// What result.json says of found instances: the plane, the candidates
// rejected and why, the time taken.
nlohmann::json FoundInstancesJson(const FoundInstances& found) {
  nlohmann::json rejected = nlohmann::json::array();
  for (const ClassifiedCandidate& r : found.rejected) {
    nlohmann::json c = {{"box_px", BoxJson(r.candidate.box)},
                        {"num_pixels", r.candidate.num_pixels},
                        {"extent_m", r.candidate.extent_m},
                        {"reason", r.candidate.reason}};
    if (r.scores) c["class_scores"] = ClassScoresJson(*r.scores);
    rejected.push_back(c);
  }
  nlohmann::json j = {{"rejected_candidates", rejected},
                      {"timings_ms", {{"candidates", found.candidates_ms}, {"classify", found.classify_ms}}}};
  if (found.plane) {
    j["plane"] = {{"normal_in_camera", VectorJson(found.plane->normal_in_camera)}, {"offset_m", found.plane->offset_m}};
  } else {
    j["plane"] = nullptr;
    j["plane_reason"] = found.plane_reason;
  }
  return j;
}

// result.json: the render's per-object agreement (FrameResultJson) with
// each object's estimate, the instances without one, the ground truth and
// the settings key; where the instances were found, their class scores and
// the candidates rejected.
std::string ReconstructionResultJson(const FrameData& data, const FrameReconstruction& objects,
                                     const FrameRenderResult& render, const std::string& settings_key,
                                     const std::string& input_fingerprint, double total_ms,
                                     const std::optional<FoundInstances>& found) {
  nlohmann::json j = nlohmann::json::parse(FrameResultJson(render));
  // The class scores of a found instance, by instance id.
  const auto scores_of = [&](int32_t id) -> const FoundInstance* {
    if (!found) return nullptr;
    for (const FoundInstance& f : found->instances)
      if (f.candidate.id == id) return &f;
    return nullptr;
  };
  size_t k = 0;
  nlohmann::json no_answer = nlohmann::json::array();
  for (const ObjectReconstruction& o : objects.objects) {
    if (!o.estimate) {
      no_answer.push_back({{"instance_id", o.instance.instance_id},
                           {"category", std::string(Name(o.instance.category))},
                           {"num_points", o.num_points},
                           {"reason", o.reason}});
      if (const FoundInstance* f = scores_of(o.instance.instance_id)) {
        no_answer.back()["class_scores"] = ClassScoresJson(f->scores);
      }
      continue;
    }
    const ObjectEstimate& e = *o.estimate;
    nlohmann::json& out = j["objects"].at(k++);
    out["camera_from_object"] = MatrixJson(e.camera_from_object.ToMatrix());
    out["size_m"] = VectorJson(e.camera_from_object.scale * e.size);
    out["nocs_size"] = VectorJson(e.size);
    out["latent"] = std::vector<float>(e.z.data(), e.z.data() + e.z.size());
    out["num_points"] = o.num_points;
    out["mask_score"] = o.instance.score;
    out["mask_source"] = data.mask_source;
    if (const FoundInstance* f = scores_of(o.instance.instance_id)) {
      out["class_scores"] = ClassScoresJson(f->scores);
      out["box_px"] = BoxJson(f->candidate.box);
    }
    out["timings_ms"] = {{"observe", o.observe_ms}, {"segment", o.segment_ms}, {"shape", o.shape_ms},
                         {"pose", o.pose_ms},       {"refine", o.refine_ms},   {"mesh", o.mesh_ms}};
    if (o.refine) out["refine"] = RefineSummaryJson(*o.refine);
    AddSupportPlaneJson(o.support_plane, o.support_plane_reason, out);
    out["summary"] = {{"shape_iterations", e.summary.shape.iterations},
                      {"shape_stop_reason", e.summary.shape.stop_reason},
                      {"ransac_iterations", e.summary.ransac_iterations},
                      {"inliers", e.summary.num_inliers},
                      {"inlier_rmse_m", e.summary.inlier_rmse_m}};
  }
  j["no_answer"] = no_answer;
  j["mask_source"] = data.mask_source;
  if (found) j["found"] = FoundInstancesJson(*found);
  nlohmann::json truth = nlohmann::json::array();
  for (const ObjectPose& gt : data.ground_truth) {
    truth.push_back({{"instance_id", gt.instance_id},
                     {"category", std::string(Name(gt.category))},
                     {"camera_from_object", MatrixJson(gt.camera_from_object.ToMatrix())},
                     {"nocs_size", VectorJson(gt.nocs_size)},
                     {"handle_visible", gt.handle_visible}});
  }
  if (!data.ground_truth.empty()) j["ground_truth"] = truth;
  j["problems"] = objects.problems;
  j["settings_key"] = settings_key;
  if (!input_fingerprint.empty()) j["input_fingerprint"] = input_fingerprint;
  j["total_ms"] = total_ms;
  return j.dump(1) + "\n";
}

// The oracle's labels of an instance from its frame's ground truth.
InstanceLabeller OracleLabeller(OracleShapes& shapes, const OracleLabelOptions& options) {
  return [&shapes, options](const FrameData& data, const InstanceAnnotation& instance, const ObservedPoints& points,
                            std::string* reason) -> std::optional<LabelledPoints> {
    const auto gt = std::find_if(data.ground_truth.begin(), data.ground_truth.end(),
                                 [&](const ObjectPose& p) { return p.instance_id == instance.instance_id; });
    if (gt == data.ground_truth.end()) {
      *reason = "no ground truth for this instance (the oracle's labels need it)";
      return std::nullopt;
    }
    try {
      OracleLabelOptions o = options;
      o.seed = ObservationSeed(options.seed, data.frame.name, instance.instance_id);
      return OracleLabelsFor(points, *gt, shapes.shape(shapes.ShapeFor(data.frame.name, *gt)), o);
    } catch (const std::runtime_error& e) {
      *reason = e.what();
      return std::nullopt;
    }
  };
}

// Whether <dir>/result.json holds a complete result of frame `name` made
// with `key` from the input of `fingerprint`; with `say_why`, logs why a
// result that exists is not taken.
bool HasCompleteResult(const fs::path& dir, const std::string& name, const std::string& key,
                       const std::string& fingerprint, bool say_why) {
  const fs::path path = dir / "result.json";
  if (!fs::exists(path)) return false;
  nlohmann::json j;
  try {
    j = ReadJsonFile(path);
  } catch (const std::exception& e) {
    LOG_IF(WARNING, say_why) << e.what() << "; the frame is redone";
    return false;
  }
  if (const std::optional<std::string> problem = ResultJsonProblem(j)) {
    LOG_IF(WARNING, say_why) << path.string() << ": damaged result (" << *problem << "); the frame is redone";
    return false;
  }
  const auto text = [&](const char* field) {
    return j.contains(field) && j[field].is_string() ? j[field].get<std::string>() : std::string();
  };
  if (!j["ok"].get<bool>() || text("settings_key") != key || text("name") != name) return false;
  if (text("input_fingerprint") != fingerprint) {
    LOG_IF(INFO, say_why) << name << ": its input changed since " << path.string() << " was made; the frame is redone";
    return false;
  }
  return true;
}

void WriteFailedResult(const fs::path& dir, const std::string& name, const std::string& error, const std::string& key,
                       const std::string& fingerprint) {
  const nlohmann::json j = {{"name", name},        {"ok", false},
                            {"error", error},      {"objects", nlohmann::json::array()},
                            {"settings_key", key}, {"input_fingerprint", fingerprint}};
  WriteTextAtomically(dir / "result.json", j.dump(1) + "\n");
}

}  // namespace

std::string InputFingerprintKey(const std::string& fingerprint) {
  char hex[17];
  std::snprintf(hex, sizeof(hex), "%016llx", static_cast<unsigned long long>(StableHash(fingerprint)));
  return hex;
}

std::optional<std::string> ResultJsonProblem(const nlohmann::json& j) {
  if (!j.is_object()) return std::string("not a JSON object but ") + j.type_name();
  if (!j.contains("name") || !j["name"].is_string()) return std::string("no \"name\" text");
  if (!j.contains("ok") || !j["ok"].is_boolean()) return std::string("no \"ok\" true or false");
  if (!j.contains("objects") || !j["objects"].is_array()) return std::string("no \"objects\" list");
  for (size_t k = 0; k < j["objects"].size(); ++k) {
    const nlohmann::json& o = j["objects"][k];
    if (!o.is_object() || !o.contains("category") || !o["category"].is_string() ||
        !CategoryFromName(o["category"].get<std::string>())) {
      return "objects[" + std::to_string(k) + "] is not an object with a NOCS category";
    }
  }
  for (const char* list : {"no_answer", "ground_truth", "problems"}) {
    if (j.contains(list) && !j[list].is_array()) return "\"" + std::string(list) + "\" is not a list";
  }
  for (const char* field : {"frame", "found"}) {
    if (j.contains(field) && !j[field].is_object()) return "\"" + std::string(field) + "\" is not an object";
  }
  return std::nullopt;
}

std::optional<Shard> ShardFromSlurmEnvironment() {
  const std::optional<int> id = EnvironmentInt("SLURM_ARRAY_TASK_ID");
  const std::optional<int> count = EnvironmentInt("SLURM_ARRAY_TASK_COUNT");
  if (!id || !count) return std::nullopt;
  const int min = EnvironmentInt("SLURM_ARRAY_TASK_MIN").value_or(0);
  const Shard shard{*id - min, *count};
  if (shard.count < 1 || shard.index < 0 || shard.index >= shard.count) {
    throw std::invalid_argument("SLURM_ARRAY_TASK_ID=" + std::to_string(*id) + " (min " + std::to_string(min) +
                                ") is outside SLURM_ARRAY_TASK_COUNT=" + std::to_string(*count) +
                                " (gcasp reconstruct needs a dense array, e.g. --array=0-3)");
  }
  return shard;
}

void ReconstructOptions::Check() const {
  if (output_dir.empty()) throw std::invalid_argument("ReconstructOptions.output_dir is empty");
  pipeline.Check();
  render.Check();
  if (shard.count < 1) throw std::invalid_argument("ReconstructOptions.shard.count must be >= 1");
  if (shard.index < 0 || shard.index >= shard.count) {
    throw std::invalid_argument("ReconstructOptions.shard.index must be in [0, shard.count)");
  }
  if (max_frames < 0) throw std::invalid_argument("ReconstructOptions.max_frames must be >= 0");
  oracle.Check();
  find.Check();
  if (labels == LabelSource::kOracle && instances == InstanceSource::kFound) {
    throw std::invalid_argument("ReconstructOptions: oracle labels need the given instances (--instances given)");
  }
  if (labels == LabelSource::kOracle && data_dir.empty()) {
    throw std::invalid_argument("ReconstructOptions.data_dir is empty (oracle labels need the ground-truth meshes)");
  }
}

namespace {

// The refinement's mode and the options it uses.
nlohmann::json RefineSettings(const FramePipelineOptions& o) {
  nlohmann::json settings = {Name(o.refine)};
  if (o.refine == RefineMode::kPose) {
    const DepthRefineOptions& r = o.depth_refine;
    settings.push_back({r.max_iterations, r.max_points, r.huber_m, r.max_distance_m, r.free_space_samples,
                        r.free_space_weight, r.free_space_margin_m, r.refine_rotation, r.refine_scale, r.try_turns,
                        r.turn_cost_ratio, r.seed});
  } else if (o.refine == RefineMode::kJoint) {
    const ShapeRefineOptions& r = o.shape_refine;
    settings.push_back({r.max_iterations, r.relative_tolerance, r.max_points, r.huber_m, r.max_distance_m,
                        r.free_space_samples, r.free_space_weight, r.free_space_margin_m, r.free_space_extent,
                        r.refine_latent, r.refine_pose, r.latent_components, r.latent_prior_weight,
                        r.translation_prior_m, r.log_scale_prior, r.seed});
    if (r.free_space_ray_samples > 0) settings.push_back({r.free_space_ray_samples, r.free_space_ray_depth_m});
    if (r.support_weight > 0) settings.push_back({r.support_weight});
    const PoseStartOptions& s = o.starts;
    if (s.upright || s.lying || s.half_turn) {
      settings.push_back({"starts", s.upright, s.min_tilt_deg, s.max_tilt_deg, s.lying, s.half_turn, s.cost_ratio});
    }
  }
  return settings;
}

// Where the instances come from and, when they may be found, how.
nlohmann::json InstanceSettings(const ReconstructOptions& o) {
  nlohmann::json settings = {Name(o.instances)};
  if (o.instances == InstanceSource::kGiven) return settings;
  const CandidateOptions& c = o.find.candidates;
  settings.push_back({o.find.min_score,        c.plane_stride_px,    c.plane_inlier_distance_m,
                      c.plane_max_iterations,  c.max_planes,         c.min_plane_share,
                      c.min_plane_up,          c.fill_holes,         c.min_height_m,
                      c.height_quadratic,      c.max_height_m,       c.min_depth_jump_m,
                      c.depth_jump_relative,   c.seam_offset_px,     c.seam_angle_deg,
                      c.merge_below_px,        c.seam_zone_px,       c.min_joined_border,
                      c.min_joined_share,      c.min_pixels,         c.min_extent_m,
                      c.max_extent_m,          c.max_border_share,   c.max_off_plane_m,
                      c.max_base_height_m,     c.min_table_rise_m,   c.weak_height_share,
                      c.weak_reach_px,         o.find.join_by_class, o.find.min_join_border_px,
                      o.find.max_join_gap_m,   c.plane_region_share, c.colour_edge,
                      o.find.colour_split_edge});
  return settings;
}

}  // namespace

std::string ReconstructSettingsKey(const ReconstructOptions& o, const PipelineModels& models) {
  const ObjectEstimateOptions& e = o.pipeline.estimate;
  const SupportPlaneOptions& sp = o.pipeline.support_plane;
  nlohmann::json settings = {
      {"observe", {o.pipeline.observe.use_imperfect_masks, o.pipeline.observe.max_points_per_object}},
      {"min_points", o.pipeline.min_points},
      {"labels",
       {o.labels == LabelSource::kOracle ? "oracle" : "network", o.oracle.flip_fraction, o.oracle.dust_fraction,
        o.oracle.seed}},
      {"seed", o.pipeline.seed},
      {"primitives",
       {e.primitives.min_points_per_label, e.primitives.min_labels, e.primitives.min_points,
        e.primitives.min_confidence, e.primitives.outlier_radius_relative}},
      {"shape",
       {static_cast<int>(e.shape_source), e.shape.num_descriptors, e.shape.iterations, e.shape.learning_rate,
        e.shape.latent_weight, e.shape.relative_tolerance, e.shape.ransac_hypotheses, e.shape.seed}},
      {"ransac", {e.ransac.max_iterations, e.inlier_threshold_relative, e.ransac.seed}},
      {"mesh", {e.decode_mesh, e.mesh.resolution, e.mesh.thin_offset_cells}},
      {"refine", RefineSettings(o.pipeline)},
      // Always: the plane is looked for by the refinement's contact and
      // starts and by a gravity-frame network, whatever the refinement.
      {"support_plane",
       {sp.window_scale, sp.mask_clearance_px, sp.stride_px, sp.min_points, sp.inlier_distance_m, sp.max_iterations,
        sp.min_inlier_share, sp.max_share_behind}},
      {"render", {o.render.write_glb, o.render.write_ply, o.render.write_images, o.render.residual.range_m}},
      {"instances", InstanceSettings(o)},
      {"weights", models.WeightsKey()}};
  nlohmann::json sizes = nlohmann::json::object();
  for (const auto& [category, range] : o.pipeline.plausible_size_m) sizes[std::string(Name(category))] = range;
  settings["plausible_size_m"] = sizes;
  char hex[17];
  std::snprintf(hex, sizeof(hex), "%016llx", static_cast<unsigned long long>(StableHash(settings.dump())));
  return hex;
}

namespace {

// ReconstructFrame after its instances are known: estimates, renders and
// writes the frame's files, result.json last.
void EstimateAndRender(const FrameData& data, PipelineModels& models, Renderer& renderer,
                       const ReconstructOptions& options, const std::string& settings_key,
                       const std::string& input_fingerprint, const InstanceLabeller& labeller,
                       std::chrono::steady_clock::time_point start, ReconstructedFrame& out) {
  out.objects = ReconstructFrameObjects(data, models, options.pipeline, labeller);
  out.estimate_ms = MillisecondsSince(start);
  const auto scene_start = std::chrono::steady_clock::now();
  const Scene scene = EstimatedScene(data, out.objects);
  RenderQaOptions render = options.render;
  render.output_dir = options.output_dir;
  render.write_result_json = false;
  render.outline_masks = data.mask_source == "found";
  FrameData with_problems = data;
  with_problems.problems = out.objects.problems;
  out.render = RenderFrame(with_problems, scene, renderer, render);
  WriteTextAtomically(options.output_dir / FrameOutputPath(data.frame.name) / "result.json",
                      ReconstructionResultJson(data, out.objects, out.render, settings_key, input_fingerprint,
                                               MillisecondsSince(start), out.found));
  out.scene_ms = MillisecondsSince(scene_start);
}

}  // namespace

FrameData FrameWithInstances(const FrameData& data, PipelineModels& models, const ReconstructOptions& options,
                             std::optional<FoundInstances>* found) {
  if (FindsInstances(options.instances, data.frame)) {
    FrameData found_data = data;
    found_data.problems.clear();  // the dataset's mask problems do not apply to found masks
    FoundInstances instances = FindInstances(data.frame, models.Classifier(), options.find);
    UseFoundInstances(instances, found_data);
    if (!instances.plane) {
      found_data.problems.push_back(data.frame.name + ": no support plane (" + instances.plane_reason +
                                    "); candidates from depth jumps alone");
    }
    if (found != nullptr) *found = std::move(instances);
    return found_data;
  }
  if (data.frame.instances.empty()) {
    throw std::runtime_error(data.frame.name + ": no instance masks with a category" +
                             (data.problems.empty() ? std::string() : " (" + data.problems.front() + ")") +
                             "; reconstruct needs them: a mask and instances per frame "
                             "(capture.json, NOCS _mask.png "
                             "+ _meta.txt) or a detector's results (--detections FILE, COCO "
                             "format), or --instances found (or auto) to find them in the depth");
  }
  return data;
}

ReconstructedFrame ReconstructFrame(const FrameData& data, PipelineModels& models, Renderer& renderer,
                                    const ReconstructOptions& options, const std::string& settings_key,
                                    const InstanceLabeller& labeller, const std::string& input_fingerprint) {
  const auto start = std::chrono::steady_clock::now();
  ReconstructedFrame out;
  const FrameData observed = FrameWithInstances(data, models, options, &out.found);
  EstimateAndRender(observed, models, renderer, options, settings_key, input_fingerprint, labeller, start, out);
  return out;
}

namespace {

// <output_dir>/run.json: every frame of the dataset (shard and max_frames
// aside) and the settings key; says so when the folder holds a run of
// other settings, whose frames this run redoes.
void WriteRunManifest(const Dataset& dataset, const fs::path& output_dir, const std::string& key) {
  const fs::path path = output_dir / kRunFile;
  if (fs::exists(path)) {
    try {
      const nlohmann::json old = ReadJsonFile(path);
      const std::string old_key = old.is_object() ? old.value("settings_key", "") : "";
      if (!old_key.empty() && old_key != key) {
        LOG(WARNING) << output_dir.string() << " holds a run with other settings (key " << old_key << ", now " << key
                     << "): its frames are redone; those this run does not reach (other shards, --max-frames) keep "
                        "the old settings, and the report says how many";
      }
    } catch (const std::exception& e) {
      LOG(WARNING) << e.what() << "; it is rewritten";
    }
  }
  nlohmann::json frames = nlohmann::json::array();
  for (size_t i = 0; i < dataset.NumFrames(); ++i) frames.push_back(dataset.FrameName(i));
  const nlohmann::json run = {{"format", "gcasp-reconstruct-run/1"},
                              {"dataset", dataset.Describe()},
                              {"settings_key", key},
                              {"frames", frames}};
  WriteTextAtomically(path, run.dump(1) + "\n");
}

// What Reconstruct loads once and uses for every frame.
struct RunContext {
  const Dataset& dataset;
  const ReconstructOptions& options;
  PipelineModels& models;
  Renderer& renderer;
  const InstanceLabeller& labeller;
  const std::string& key;
};

// Frame i of Reconstruct: skipped when complete, left to a process that
// holds its lock, else reconstructed or written as failed.
void ReconstructDatasetFrame(const RunContext& run, size_t i, ReconstructRunSummary& summary, Progress& progress) {
  const std::string& name = run.dataset.FrameName(i);
  const fs::path dir = run.options.output_dir / FrameOutputPath(name);
  const std::string fingerprint = InputFingerprintKey(run.dataset.FrameFingerprint(i));
  if (!run.options.force && HasCompleteResult(dir, name, run.key, fingerprint, false)) {
    ++summary.num_skipped;
    progress.Advance(1, name + " (done before)");
    return;
  }
  // One process per frame: shards and other runs on the same folder leave
  // a frame another process holds to it. The result is checked again under
  // the lock, since that process may have finished the frame meanwhile.
  const std::optional<FileLock> lock = FileLock::TryLock(dir / kFrameLockFile);
  if (!lock) {
    LOG(WARNING) << name << ": skipped, another process is reconstructing it (" << (dir / kFrameLockFile).string()
                 << " is held)";
    ++summary.num_locked;
    progress.Advance(1, name + " (another process)");
    return;
  }
  if (!run.options.force && HasCompleteResult(dir, name, run.key, fingerprint, true)) {
    ++summary.num_skipped;
    progress.Advance(1, name + " (done before)");
    return;
  }
  // What a killed run left: its temporaries (not those of scene.glb.js,
  // which `gcasp report` writes under its own lock), and an old result
  // that would mark the frame complete while its files are being replaced.
  for (const char* stem : {"scene.tmp", "overlay.tmp", "depth_residual.tmp", "result.tmp"}) {
    RemoveStaleTemporaries(dir, stem);
  }
  RemoveStaleTemporaries(dir / "objects");
  std::error_code ignored;
  fs::remove(dir / "result.json", ignored);
  try {
    const FrameData data = run.dataset.ReadFrame(i);
    const ReconstructedFrame result =
        ReconstructFrame(data, run.models, run.renderer, run.options, run.key, run.labeller, fingerprint);
    ++summary.num_done;
    summary.num_objects += static_cast<int>(result.objects.objects.size());
    summary.num_estimated += static_cast<int>(result.render.objects.size());
  } catch (const FileWriteError&) {
    throw;  // a full disk fails every frame after it: the run stops, naming the file
  } catch (const std::exception& e) {
    LOG(ERROR) << name << ": " << e.what();
    WriteFailedResult(dir, name, e.what(), run.key, fingerprint);
    ++summary.num_failed;
  }
  progress.Advance(1, name);
}

// The models every frame needs, loaded first so that nothing runs with a missing one.
void LoadModels(const ReconstructOptions& options, PipelineModels& models) {
  for (const CategoryInfo& c : AllCategories()) models.Shape(c.category);
  if (options.labels == LabelSource::kNetwork) models.Segmentation();
  if (options.instances == InstanceSource::kFound) {
    models.Classifier();
  } else if (options.instances == InstanceSource::kAuto) {
    try {
      models.Classifier();
    } catch (const std::runtime_error& e) {
      LOG(WARNING) << "no object classifier (" << e.what() << "): frames without masks will fail";
    }
  }
}

}  // namespace

ReconstructRunSummary Reconstruct(const Dataset& dataset, const ReconstructOptions& options) {
  options.Check();
  PipelineModels models(options.models_root, options.segmentation_model, options.classifier_model);
  LoadModels(options, models);
  const std::string key = ReconstructSettingsKey(options, models);
  std::unique_ptr<OracleShapes> oracle;
  InstanceLabeller labeller;
  if (options.labels == LabelSource::kOracle) {
    DatasetEstimateOptions d;
    d.data_dir = options.data_dir;
    d.models_root = options.models_root;
    d.labels = LabelSource::kOracle;
    d.oracle_cache = options.oracle_cache;
    d.measure_shape = false;
    oracle = std::make_unique<OracleShapes>(d, models);
    labeller = OracleLabeller(*oracle, options.oracle);
  }
  std::vector<size_t> frames;
  for (size_t i = static_cast<size_t>(options.shard.index); i < dataset.NumFrames();
       i += static_cast<size_t>(options.shard.count)) {
    if (options.max_frames > 0 && frames.size() >= static_cast<size_t>(options.max_frames)) break;
    frames.push_back(i);
  }
  WriteRunManifest(dataset, options.output_dir, key);
  ReconstructRunSummary summary;
  summary.num_frames = static_cast<int>(frames.size());
  Renderer renderer;
  Progress progress("reconstruct", frames.size());
  const RunContext run{dataset, options, models, renderer, labeller, key};
  for (const size_t i : frames) {
    if ((summary.stop_signal = StopSignal()) != 0) break;
    ReconstructDatasetFrame(run, i, summary, progress);
  }
  if (oracle) oracle->Finish();
  return summary;
}

}  // namespace gcasp
