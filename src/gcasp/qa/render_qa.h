// `gcasp render`: every frame of a dataset rendered with its objects (for
// now its ground truth; later the estimator's output) and compared with the
// observation. Per frame, under <output_dir>/<frame folder>/ (its name made
// safe, core/output_path.h):
//   scene.glb           the posed meshes, named nodes, camera (scene_export.h)
//   scene.ply           all meshes merged, coloured, camera frame (metres)
//   objects/<id>_<category>.ply   each mesh alone
//   overlay.png         shaded meshes, 3D boxes and axes over the colour image
//   depth_residual.png  rendered - observed depth, colour-coded, with a legend
//   result.json         per object and per frame: depth_mae_m, within_1cm,
//                       within_2cm, within_5cm, silhouette_iou (depth_compare.h)
// and <output_dir>/summary.json listing the frames.
#pragma once

#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "gcasp/eval/map.h"
#include "gcasp/io/dataset.h"
#include "gcasp/qa/depth_compare.h"
#include "gcasp/qa/overlay.h"
#include "gcasp/render/renderer.h"
#include "gcasp/scene/model_lookup.h"
#include "gcasp/scene/scene.h"
#include "gcasp/scene/scene_export.h"

namespace gcasp {

struct RenderQaOptions {
  // Results go to <output_dir>/<frame folder>/ (FrameOutputPath) and
  // <output_dir>/summary.json.
  std::filesystem::path output_dir = "outputs";
  // Which objects to render: "gt" (the dataset's ground truth, with its
  // meshes), or the path of a predictions file (gcasp eval's format with
  // frame names, as gcasp estimate and gcasp reconstruct write it; drawn as
  // boxes).
  std::string objects = "gt";
  // Render at most this many frames (0 = all); >= 0.
  int max_frames = 0;
  // Write scene.glb / scene.ply and objects/*.ply / overlay.png and
  // depth_residual.png.
  bool write_glb = true;
  bool write_ply = true;
  bool write_images = true;
  // Write result.json (a caller that adds to it writes its own, last).
  bool write_result_json = true;
  // An object whose mesh is not found is drawn as its box (else left out);
  // either way the frame's problems say so.
  bool box_when_mesh_missing = true;
  // Outline every instance's mask on the overlay (masks found in the depth,
  // so that a look shows what was found).
  bool outline_masks = false;
  // Rendering, pictures and export settings.
  RenderOptions render;
  OverlayOptions overlay;
  ResidualMapOptions residual;
  GlbExportOptions glb;

  // Throws std::invalid_argument naming the field.
  void Check() const;
};

struct ObjectRenderResult {
  DepthAgreement agreement;
  // Scene::ObjectName and where the mesh came from.
  std::string name;
  std::string mesh_source;
  double score = 1.0;
};

struct FrameRenderResult {
  std::string name;
  // False when the frame could not be read or rendered; `error` says why.
  bool ok = false;
  std::string error;
  std::vector<std::string> problems;
  std::vector<ObjectRenderResult> objects;
  // All objects pooled (silhouette: union of renders vs union of masks).
  DepthAgreement frame;
  // Render and read-back time, milliseconds.
  double render_ms = 0.0;
};

struct RenderQaSummary {
  std::vector<FrameRenderResult> frames;
  int num_failed_frames = 0;
  int num_objects = 0;
};

// The frame's ground-truth objects with their meshes (FindObjectModel under
// `dataset_root`, NOCS-normalised), or their boxes where no mesh is found
// (then a problem is added; left out when !box_when_mesh_missing).
Scene GroundTruthScene(const FrameData& data, const std::filesystem::path& dataset_root, ObjectModelCache& models,
                       bool box_when_mesh_missing, std::vector<std::string>* problems);

// The predicted objects of one frame (`predictions`: its pred_* lists) as
// boxes. Each is compared with the mask of the instance of its category
// whose mask's centroid is nearest to its projected centre (one prediction
// per instance); one with none gets no mask (and a problem).
Scene PredictedScene(const FrameData& data, const EvalFrame& predictions, std::vector<std::string>* problems);

// Renders `scene` (the scene of `data`'s frame), compares it with the
// observation and writes the frame's files. Object k of the scene is
// compared with the mask of its instance id.
FrameRenderResult RenderFrame(const FrameData& data, const Scene& scene, Renderer& renderer,
                              const RenderQaOptions& options);

// result.json of a frame.
std::string FrameResultJson(const FrameRenderResult& result);

// Renders every frame of `dataset` (rooted at `dataset_root`). A frame that
// fails is reported and the others go on. Every file is written atomically.
RenderQaSummary RenderDataset(const Dataset& dataset, const std::filesystem::path& dataset_root,
                              const RenderQaOptions& options);

}  // namespace gcasp
