// Synthetic tabletop RGB-D scenes in the layout of NOCS CAMERA / REAL275:
// 1-6 category objects and distractors on a table (mostly upright with a
// random yaw, some tilted or lying), cameras 0.3-1.5 m away looking down
// at 10-75 degrees with the CAMERA or REAL intrinsics, objects at real-world
// sizes. Rendered by ray casting (Embree): depth, instance mask, NOCS
// coordinate map and colour; a depth sensor model; imperfect masks.
//
// Written as (<part> = CAMERA or Real by the intrinsics, <split> the split):
//   <root>/<part>/<split>/<scene>/<frame>_{color,depth,mask,coord}.png, _meta.txt
//   <root>/<part>/<split>/<scene>/<frame>_mask_imperfect.png  (augmented masks)
//   <root>/<part>/<split>/<scene>/<frame>_depth_clean.png     (noise-free depth,
//                                                             when asked for)
//   <root>/gts/<split | real_split>/results_<...>_<scene>_<frame>.json
//   <root>/obj_models/<split | real_split>/<synset>/<model_id>/model.obj, params.json
//   <root>/synth_manifest.json
// Depth PNGs are uint16 millimetres; masks hold instance ids, 255 background;
// coord maps follow NOCS (RGB = x, y, 1 - z, each (coordinate + 0.5) * 255,
// stored BGR). Ground truth has gt_class_ids, gt_RTs (camera_from_object,
// [sR | t], s = metric box diagonal), gt_scales (NOCS box extents),
// handle_visibility, instance_ids, model_ids, variants, and the camera's
// pose camera_from_world (4x4; the table's top is y = 0, y up): with
// sequences, one world frame for all frames of a scene folder.
#pragma once

#include <cstdint>
#include <filesystem>
#include <memory>
#include <string>
#include <vector>

#include <opencv2/core/mat.hpp>

#include "gcasp/core/camera.h"
#include "gcasp/core/frame.h"
#include "gcasp/raycast/ray_caster.h"
#include "gcasp/synth/shape_families.h"

namespace gcasp {

struct SensorModelOptions {
  // Apply the model at all (false: noise-free, unquantised depth).
  bool enabled = true;
  // Axial noise sigma(z) = noise_base_m + noise_quadratic * (z - noise_z0_m)^2
  // (Nguyen et al. 2012's fit for structured-light sensors).
  double noise_base_m = 0.0012;
  double noise_quadratic = 0.0019;
  double noise_z0_m = 0.4;
  // Dropout at grazing angles: probability 0 below start, 1 above end.
  double grazing_start_deg = 70.0;
  double grazing_end_deg = 85.0;
  // Pixels next to a depth jump of more than edge_jump_m drop out with
  // probability edge_dropout.
  double edge_jump_m = 0.03;
  double edge_dropout = 0.5;
  // Up to this many elliptic holes per frame, radii in pixels.
  int max_holes = 3;
  double hole_radius_min_px = 2.0;
  double hole_radius_max_px = 14.0;
  // Valid range of the sensor; depth outside is 0.
  double min_depth_m = 0.15;
  double max_depth_m = 3.0;

  void Check() const;
};

struct MaskNoiseOptions {
  // Each instance's mask is dilated by 0..max_dilation_px (uniform).
  int max_dilation_px = 5;
  // With probability box_probability, the mask is instead its bounding box
  // shrunk by 0..max_box_crop_px on each side (as a detector's box would
  // cut in), which lets background points into the object's cloud.
  double box_probability = 0.3;
  int max_box_crop_px = 15;

  void Check() const;
};

// How a sequence's camera moves (GenerateSequenceFrame): along an arc
// around the objects' centre, as a hand-held capture walking around a
// table. The first pose is drawn as a single frame's is.
struct CameraArcOptions {
  // Azimuth step between consecutive frames, degrees; each scene draws its
  // step in [0.5, 1] times this, turning either way; > 0.
  double step_deg = 10.0;
  // Per frame, the elevation and the distance drift by at most these (a
  // scene draws one rate each), kept within the scene's ranges; >= 0.
  double elevation_step_deg = 2.0;
  double distance_step_m = 0.03;
  // Per frame, the camera's roll and the point it looks at jitter by at
  // most these (the hand's shake); >= 0.
  double roll_jitter_deg = 2.0;
  double target_jitter_m = 0.01;

  void Check() const;
};

struct SceneOptions {
  int min_objects = 1;
  int max_objects = 6;
  // Distractors (boxes, balls, cylinders, tori): 0..max_distractors.
  int max_distractors = 3;
  // Distractors also drawn from everyday things that are none of the six
  // categories, at their sizes: books, phones, pens, tall boxes, plates,
  // cups without a handle's shape (cones), and unions of two primitives.
  bool household_distractors = false;
  // Share of objects placed touching one already on the table (footprints
  // 0-5 mm apart) instead of anywhere free; in [0, 1].
  double touching_probability = 0.0;
  // Share of objects tilted (10-35 degrees) and lying on their side.
  double tilted_probability = 0.1;
  double lying_probability = 0.08;
  // Metric size jitter of each object around its shape's own size.
  double size_jitter = 0.1;
  double min_camera_distance_m = 0.3;
  double max_camera_distance_m = 1.5;
  double min_elevation_deg = 10.0;
  double max_elevation_deg = 75.0;
  // Probability that a scene folder has the REAL275 intrinsics (else CAMERA's).
  double real_intrinsics_probability = 0.5;
  SensorModelOptions sensor;
  CameraArcOptions arc;
  MaskNoiseOptions mask;

  void Check() const;
};

// Shapes to place in scenes, prepared for ray casting.
struct PooledShape {
  Category category = Category::kBottle;
  std::string model_id;
  std::string variant;
  double metric_diagonal_m = 0.0;
  Eigen::Vector3d nocs_size = Eigen::Vector3d::Zero();
  std::shared_ptr<const RayCastShape> shape;  // NOCS frame mesh
};

class ShapePool {
 public:
  // Generates `per_category` shapes of every category (seeds first_seed..).
  static ShapePool Generate(int per_category, uint64_t first_seed, const ShapeMeshOptions& mesh);
  // Loads a library written by GenerateShapeLibrary (model.obj, params.json).
  static ShapePool Load(const std::filesystem::path& library_dir);

  const std::vector<PooledShape>& Of(Category category) const { return shapes_[Id(category) - 1]; }
  const std::vector<std::shared_ptr<const RayCastShape>>& distractors() const { return distractors_; }
  // The household distractors, each with the range of its mesh's scale
  // (metres per mesh unit; the meshes' diagonals are 1 to 1.4).
  struct Household {
    std::shared_ptr<const RayCastShape> shape;
    double min_scale_m, max_scale_m;
  };
  const std::vector<Household>& household() const { return household_; }

 private:
  void MakeDistractors();
  std::array<std::vector<PooledShape>, kNumCategories> shapes_;
  std::vector<std::shared_ptr<const RayCastShape>> distractors_;
  std::vector<Household> household_;
};

// One generated frame, before writing.
struct SyntheticFrame {
  RgbdFrame frame;                       // colour, depth (sensor model applied), exact instance ids
  cv::Mat depth_clean_m;                 // CV_32FC1 noise-free depth
  cv::Mat nocs_coord;                    // CV_32FC3 object coordinates + 0.5, 0 elsewhere
  cv::Mat imperfect_ids;                 // CV_32SC1 augmented instance masks
  std::vector<ObjectPose> ground_truth;  // category objects only
  std::vector<int> distractor_ids;       // mask ids of distractors
  std::vector<std::string> variants;     // per ground-truth entry
  Sim3d camera_from_world;
};

// Generates frame `index` of the frames determined by `seed`, each its own
// scene (a layout, a camera, a light), seen with
// `intrinsics` (GenerateSceneDataset draws them per scene folder:
// real_intrinsics_probability picks REAL275's, else CAMERA's).
SyntheticFrame GenerateSceneFrame(const ShapePool& pool, const SceneOptions& options, uint64_t seed, int index,
                                  const Intrinsics& intrinsics);

// Generates frame `frame` of sequence `scene` of `seed`: one static scene
// (its layout, light and colours drawn once, from the scene's own stream)
// seen from the frame's pose on the scene's camera arc (options.arc); the
// sensor noise, the camera's shake and the imperfect masks are the frame's
// own. The frames of a scene share the world frame: their
// camera_from_world differ, their objects' world poses do not.
SyntheticFrame GenerateSequenceFrame(const ShapePool& pool, const SceneOptions& options, uint64_t seed, int scene,
                                     int frame, const Intrinsics& intrinsics);

struct SceneDatasetOptions {
  std::filesystem::path output_dir = "outputs/synth";
  // Split name ("train", "val", "test").
  std::string split = "train";
  int count = 100;
  uint64_t seed = 0;
  // Frames per scene folder, as NOCS (10 for CAMERA).
  int frames_per_scene = 10;
  // Each scene folder one static scene seen along a camera arc
  // (GenerateSequenceFrame); false: every frame a scene of its own.
  bool sequences = false;
  // Also write <frame>_depth_clean.png, the noise-free depth.
  bool write_clean_depth = false;
  SceneOptions scene;

  void Check() const;
};

struct SceneDatasetSummary {
  int num_frames = 0;   // complete: written by this run or kept from an earlier one
  int num_objects = 0;  // in the frames written by this run
  int num_failed = 0;
  int num_locked = 0;  // left to another process that held the frame's lock
  double seconds = 0.0;
};

// Generates and writes `count` frames (in parallel; deterministic for the
// seed), plus the shapes used under obj_models/. Frames already complete on
// disk are kept, so an interrupted run resumes. Each frame is written under
// its lock, <scene folder>/.<frame>.lock (file_lock.h); a frame another
// process holds is left to it. Throws FileWriteError (after the frames in
// flight) when a file cannot be written.
SceneDatasetSummary GenerateSceneDataset(const ShapePool& pool, const SceneDatasetOptions& options);

// Writes one frame in the layout above (every file atomically).
void WriteSceneFrame(const std::filesystem::path& root, const std::string& split, int scene, int frame,
                     const SyntheticFrame& data, bool write_clean_depth = false);

// The frame's name in the NOCS layout, e.g. "CAMERA/train/00003/0007".
std::string SceneFrameName(const Intrinsics& intrinsics, const std::string& split, int scene, int frame);

}  // namespace gcasp
