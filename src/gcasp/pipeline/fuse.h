// Fusion of a static capture's frames into one scene (`gcasp reconstruct
// --fuse`). Every frame's objects, as the per-frame pipeline made them
// (frame_pipeline.h), are placed in the capture's world by the frame's
// world_from_camera (FrameData; estimated from the frames where the capture
// has none: motion/camera_motion.h), associated across frames by category and
// place, and refined once more against every frame that sees them: one z
// and one world pose per object (RefineShapeToViews, refine/shape_refine.h),
// then one 48³ mesh. A frame whose points the fused object does not explain
// (the object moved, or the frame's answer was of something else) is left
// out and said, not averaged in.
//
// Written by FuseCaptures under <output_dir>/fused/<scene folder>/ (the
// capture's frames share one folder; a NOCS scene folder's frames another):
//   scene.json   objects[]: category, world_from_object (4x4, metres; its
//                scale is the box diagonal), size_m, nocs_size, latent, the
//                frames that see it (instance, the frame's own answer, how
//                much of its points the fused shape explains, used or why
//                not) and the refinement's summary; frames[]: each frame's
//                world_from_camera (estimated: also the given one, where
//                the data has it, and camera_error, the estimate's error
//                relative to the first frame) and how well the fused scene
//                agrees with its depth; problems[].
//   scene.glb    the fused objects and every frame's camera as nodes, in
//                the frame of the folder's first placed camera
//                (scene_export.h: viewers open it as that camera saw it;
//                scene.json gives each camera's world_from_camera).
//   <frame folder>/overlay.png, depth_residual.png, result.json: every
//                frame rendered from the fused scene against its own depth.
// and <output_dir>/fused/predictions.json: per frame, the fused objects in
// its camera (gcasp eval's format), for comparison with the frames' own.
#pragma once

#include <cstdint>
#include <filesystem>
#include <string>
#include <vector>

#include "gcasp/core/frame.h"
#include "gcasp/core/sim3.h"
#include "gcasp/io/dataset.h"
#include "gcasp/mesh/triangle_mesh.h"
#include "gcasp/motion/camera_motion.h"
#include "gcasp/pipeline/frame_pipeline.h"
#include "gcasp/pipeline/reconstruct.h"
#include "gcasp/refine/shape_refine.h"

namespace gcasp {

// Where the frames' camera poses come from.
enum class CameraPoseSource {
  kGiven,      // the dataset's (world_from_camera); a frame without one is left out
  kEstimated,  // the camera path from the frames' colour and depth (motion/camera_motion.h)
  kAuto,       // given where every frame of the folder has one, estimated otherwise
};
const char* Name(CameraPoseSource source);
// "given", "estimated" or "auto"; throws std::invalid_argument naming the valid ones.
CameraPoseSource ParseCameraPoseSource(const std::string& name);

struct FuseOptions {
  // The frames' camera poses, and how they are estimated where they are.
  CameraPoseSource camera_poses = CameraPoseSource::kAuto;
  CameraMotionOptions motion;
  // Two frames' objects are one when their categories agree and their box
  // centres lie within this share of the smaller box diagonal in the
  // world; > 0.
  double max_centre_distance_share = 0.5;
  // Objects seen in fewer frames are left out of the scene, with the
  // reason (one frame's false find); >= 1.
  int min_views = 1;
  // Starts of the fused refinement: the frames' own answers, those with
  // the most on-object points first, this many; the lowest fused cost is
  // kept; >= 1.
  int max_starts = 2;
  // A frame whose on-object points lie within inlier_distance_m of the
  // fused surface for less than min_view_inlier_share of them is left out
  // and the object refined again without it; in [0, 1], > 0.
  double min_view_inlier_share = 0.4;
  double inlier_distance_m = 0.01;
  // The refinement over all frames (max_points is per frame).
  ShapeRefineOptions refine;

  // Throws std::invalid_argument naming the field.
  void Check() const;
};

// One frame of a fusion: the frame as its objects were observed (depth and
// masks) and what the per-frame pipeline made of it. Frames without
// data->world_from_camera cannot be placed and are said so.
struct FuseFrame {
  const FrameData* data = nullptr;
  const FrameReconstruction* objects = nullptr;
};

// One frame's view of a fused object.
struct FusedView {
  std::string frame;
  int32_t instance_id = kNoInstance;
  int num_points = 0;
  // The frame's own answer, placed in the world, and its score.
  Sim3d world_from_object_single;
  double score = 0.0;
  // Share of its on-object points within inlier_distance_m of the fused
  // surface.
  double inlier_share = 0.0;
  // Fitted; false with the reason when left out.
  bool used = true;
  std::string reason;
  // Chamfer distance of the frame's own shape to the ground truth's mesh
  // (NOCS frame), where FuseCaptures finds it; -1: not measured.
  double chamfer_single = -1.0;
};

struct FusedObject {
  Category category = Category::kBottle;
  LatentCode z;
  Sim3d world_from_object;
  // NOCS box extents of the fused shape (diagonal ~1).
  Eigen::Vector3d nocs_size = Eigen::Vector3d::Zero();
  TriangleMesh mesh_in_object;
  std::vector<FusedView> views;
  // The refinement over the used views (hypothesis: the start kept, 0 the
  // frame's answer with the most points, 1 the next).
  DepthRefineSummary summary;
  // Chamfer distance of the fused shape to the ground truth's mesh (that of
  // the instance its views see), where FuseCaptures finds it; -1: not
  // measured.
  double chamfer = -1.0;

  int NumUsedViews() const;
  // The fused pose in frame `frame`'s camera.
  Sim3d CameraFromObject(const Sim3d& world_from_camera) const {
    return world_from_camera.Inverse() * world_from_object;
  }
};

struct FusedScene {
  std::vector<FusedObject> objects;
  // The frames placed in the world, in the order given, and their poses.
  std::vector<std::string> frames;
  std::vector<Sim3d> world_from_camera;
  // Frames not placed, objects left out, views that disagree.
  std::vector<std::string> problems;
  double seconds = 0.0;
};

// Fuses the frames' objects (see the first comment). Frames without a
// world_from_camera and objects without an estimate take no part (said in
// problems). Throws std::invalid_argument for bad options and
// std::runtime_error when a shape model cannot be loaded.
FusedScene FuseFrames(const std::vector<FuseFrame>& frames, PipelineModels& models, const FuseOptions& options,
                      const LatentMeshOptions& mesh);

struct FuseRunSummary {
  int num_scenes = 0;   // scene folders (a capture: one) fused
  int num_frames = 0;   // frames placed in them
  int num_objects = 0;  // fused objects written
  int num_failed = 0;   // scene folders that could not be fused (logged)
};

// For each scene folder of `dataset` (the shard's frames; frames are
// grouped by the folder of their name): runs the per-frame pipeline on its
// frames (as Reconstruct does, with `options`), fuses them and writes the
// files of the first comment, every file atomically. One folder that fails
// does not stop the others. Where the dataset has ground truth with its
// meshes (options.data_dir), the fused and the frames' own shapes are
// measured against them (chamfer distances in scene.json).
FuseRunSummary FuseCaptures(const Dataset& dataset, const ReconstructOptions& options, const FuseOptions& fuse);

}  // namespace gcasp
