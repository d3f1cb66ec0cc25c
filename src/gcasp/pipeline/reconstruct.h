// `gcasp reconstruct`: the whole job per frame of a dataset (NOCS layout or
// a capture folder): segment → estimate → 48³ mesh per object
// (frame_pipeline.h) → posed scene → export and render against the observed
// depth (qa/render_qa.h). Under <output_dir>/<frame folder>/ (the frame's
// name made safe by FrameOutputPath, core/output_path.h: it never leaves
// the output folder nor lands on the run's own files):
//   scene.glb, scene.ply, objects/*.ply, overlay.png, depth_residual.png
//   result.json   the frame's objects as `gcasp render` writes them, each
//                 also with camera_from_object (4×4, metres; its scale is
//                 the box diagonal), size_m (metric box extents along the
//                 object's x, y, z), nocs_size, latent, timings_ms; the
//                 instances without an answer and why; the ground truth
//                 when the data has it; the settings it was made with
//                 (settings_key) and the input (input_fingerprint: a hash
//                 of Dataset::FrameFingerprint);
//                 mask_source (given, detections, found) and, for found
//                 instances, each object's class_scores and box_px and
//                 under "found" the frame's plane and the rejected
//                 candidates with their reasons.
// result.json is written last, so a frame is complete exactly when its
// result.json exists (and has the shape ResultJsonProblem checks); every
// file is written under a temporary name and renamed. <output_dir>/run.json
// lists every frame of the dataset and the settings key of the last run, so
// that the report leaves out frames that are gone from the dataset and says
// when frames of other settings are mixed in. The run's summary, predictions and index.html are made from the
// result files by WriteReconstructionReport (reconstruct_report.h).
#pragma once

#include <filesystem>
#include <nlohmann/json_fwd.hpp>
#include <optional>
#include <string>
#include <vector>

#include "gcasp/detect/find_instances.h"
#include "gcasp/io/dataset.h"
#include "gcasp/pipeline/estimate_dataset.h"
#include "gcasp/pipeline/frame_pipeline.h"
#include "gcasp/qa/render_qa.h"

namespace gcasp {

// Frames k, k + n, k + 2n, ... of a dataset (0 <= k < n).
struct Shard {
  int index = 0;
  int count = 1;
};

// SLURM_ARRAY_TASK_ID and SLURM_ARRAY_TASK_COUNT when both are set (with
// SLURM_ARRAY_TASK_MIN, when set, subtracted from the id); nullopt when
// not set. Throws std::invalid_argument naming the variable when one is
// malformed or the id is outside the count.
std::optional<Shard> ShardFromSlurmEnvironment();

struct ReconstructOptions {
  // Results go to <output_dir>/<frame name>/.
  std::filesystem::path output_dir;
  // Primitive labels: the network's, or (for synthetic data with ground
  // truth and meshes, the estimator's ceiling) the oracle's, with z* per
  // mesh from the cache file `oracle_cache` when given (estimate_dataset.h).
  LabelSource labels = LabelSource::kNetwork;
  OracleLabelOptions oracle;
  std::filesystem::path oracle_cache;
  // The dataset's root, where the oracle finds the ground-truth meshes
  // (obj_models/); needed with oracle labels only.
  std::filesystem::path data_dir;
  // Models: shape models root and segmentation network folder.
  std::filesystem::path models_root = DefaultShapeModelsRoot();
  std::filesystem::path segmentation_model = DefaultSegmentationModelDir();
  // Instances: given, found, or auto (found where a frame has none given);
  // found ones with `find` and the classifier of `classifier_model`.
  InstanceSource instances = InstanceSource::kAuto;
  FindInstancesOptions find;
  std::filesystem::path classifier_model = DefaultClassifierModelDir();
  // Observation, estimation and meshing (the mesh resolution is
  // pipeline.estimate.mesh.resolution, 48 by default).
  FramePipelineOptions pipeline;
  // Export, render and picture settings (its output_dir is ignored).
  RenderQaOptions render;
  Shard shard;
  // Redo frames whose complete result exists for the same settings.
  bool force = false;
  // At most this many frames of the shard (0: all); >= 0.
  int max_frames = 0;

  // Throws std::invalid_argument naming the field.
  void Check() const;
};

// The lock file of a frame, <output_dir>/<frame name>/.lock (file_lock.h):
// held by the process reconstructing the frame.
inline constexpr const char* kFrameLockFile = ".lock";

struct ReconstructRunSummary {
  int num_frames = 0;     // in the shard (after max_frames)
  int num_done = 0;       // reconstructed in this run
  int num_skipped = 0;    // complete from an earlier run with the same settings
  int num_locked = 0;     // left to another process that held the frame's lock
  int num_failed = 0;     // could not be read or rendered (result.json says why)
  int num_objects = 0;    // annotated instances in the frames done
  int num_estimated = 0;  // of those, with an answer
  // The signal (SIGINT, SIGTERM) that stopped the run before its last frame
  // (core/interrupt.h), 0 when none did.
  int stop_signal = 0;
  // The frames the run got to (done, skipped, locked or failed) before it stopped.
  int num_handled() const { return num_done + num_skipped + num_locked + num_failed; }
};

// The run manifest in the output folder (reconstruct.h's first comment).
inline constexpr const char* kRunFile = "run.json";

// The key result.json records of the settings and weights a frame was made
// with; a frame is skipped when its result.json holds the same key.
std::string ReconstructSettingsKey(const ReconstructOptions& options, const PipelineModels& models);

// Reconstructs the shard's frames of `dataset`. A frame whose complete
// result was made with the same settings from the same input is skipped; a
// damaged result.json (not JSON, or not the shape of a result) is named in
// a warning and redone. A frame that fails is written as failed
// (result.json with "ok": false and the error) and the others go on. A stop
// request (core/interrupt.h) ends the run between frames, with stop_signal
// set. A frame whose lock another process holds is left to it.
// Throws std::runtime_error when a model cannot be loaded (they are all
// loaded first, so that nothing runs with a missing one), and
// FileWriteError when a file cannot be written (a full disk): the frame
// then has no result.json, so a later run redoes it.
ReconstructRunSummary Reconstruct(const Dataset& dataset, const ReconstructOptions& options);

// What ReconstructFrame did: the objects, the render's agreement, and the
// wall time of its halves (estimate: observe, segment, shape, pose, mesh
// of every object; scene: render, agreement, exports, pictures, result).
struct ReconstructedFrame {
  // The instances found in the depth, when they were (options.instances).
  std::optional<FoundInstances> found;
  FrameReconstruction objects;
  FrameRenderResult render;
  double estimate_ms = 0.0, scene_ms = 0.0;
};

// The per-frame step of Reconstruct (for tests and the bench): observes,
// estimates, meshes, renders and writes the frame's files, result.json
// last; finds the instances first where options.instances says so. Throws
// std::runtime_error for a frame without instance masks under kGiven
// (saying what is needed), and what the stages throw for a frame that
// cannot be done.
ReconstructedFrame ReconstructFrame(const FrameData& data, PipelineModels& models, Renderer& renderer,
                                    const ReconstructOptions& options, const std::string& settings_key,
                                    const InstanceLabeller& labeller = {}, const std::string& input_fingerprint = "");

// The frame with the instances the per-frame job observes: its own
// (given), or those found in the depth where options.instances says so
// (mask_source "found", `found` set when not null). Throws
// std::runtime_error for a frame without instance masks where they must be
// given, saying what is needed.
FrameData FrameWithInstances(const FrameData& data, PipelineModels& models, const ReconstructOptions& options,
                             std::optional<FoundInstances>* found = nullptr);

// The hash result.json keeps of Dataset::FrameFingerprint's text (16 hex digits).
std::string InputFingerprintKey(const std::string& fingerprint);

// What is wrong with the shape of a result.json's value (the name, ok and
// objects it must have, each object an object with a category), or nullopt
// when it is a result. The report and the resume check both use it.
std::optional<std::string> ResultJsonProblem(const nlohmann::json& result);

}  // namespace gcasp
