#include "gcasp/pipeline/fuse.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <map>
#include <optional>
#include <set>
#include <stdexcept>

#include <nlohmann/json.hpp>

#include "gcasp/core/file_util.h"
#include "gcasp/core/interrupt.h"
#include "gcasp/core/logging.h"
#include "gcasp/core/output_path.h"
#include "gcasp/eval/eval_input.h"
#include "gcasp/mesh/triangle_mesh.h"
#include "gcasp/motion/camera_motion.h"
#include "gcasp/pipeline/records_json.h"
#include "gcasp/qa/render_qa.h"
#include "gcasp/render/renderer.h"
#include "gcasp/scene/model_lookup.h"
#include "gcasp/scene/scene_export.h"
#include "gcasp/shape/shape_eval.h"

namespace gcasp {
namespace fs = std::filesystem;

const char* Name(CameraPoseSource source) {
  switch (source) {
    case CameraPoseSource::kGiven:
      return "given";
    case CameraPoseSource::kEstimated:
      return "estimated";
    case CameraPoseSource::kAuto:
      return "auto";
  }
  return "?";
}

CameraPoseSource ParseCameraPoseSource(const std::string& name) {
  if (name == "given") return CameraPoseSource::kGiven;
  if (name == "estimated") return CameraPoseSource::kEstimated;
  if (name == "auto") return CameraPoseSource::kAuto;
  throw std::invalid_argument("unknown camera pose source '" + name + "' (given, estimated or auto)");
}

void FuseOptions::Check() const {
  motion.Check();
  if (!(max_centre_distance_share > 0))
    throw std::invalid_argument("FuseOptions.max_centre_distance_share must be > 0");
  if (min_views < 1) throw std::invalid_argument("FuseOptions.min_views must be >= 1");
  if (max_starts < 1) throw std::invalid_argument("FuseOptions.max_starts must be >= 1");
  if (!(min_view_inlier_share >= 0 && min_view_inlier_share <= 1)) {
    throw std::invalid_argument("FuseOptions.min_view_inlier_share must be in [0, 1]");
  }
  if (!(inlier_distance_m > 0)) throw std::invalid_argument("FuseOptions.inlier_distance_m must be > 0");
  refine.Check();
}

int FusedObject::NumUsedViews() const {
  return static_cast<int>(std::count_if(views.begin(), views.end(), [](const FusedView& v) { return v.used; }));
}

namespace {

// One frame's object in a track: where it is in the input and in the world.
struct Member {
  size_t frame = 0, object = 0;
  Sim3d world_from_object;
};

// The objects of several frames taken for one.
struct Track {
  Category category = Category::kBottle;
  std::vector<Member> members;

  Eigen::Vector3d Centre() const {
    Eigen::Vector3d c = Eigen::Vector3d::Zero();
    for (const Member& m : members) c += m.world_from_object.translation;
    return c / static_cast<double>(members.size());
  }
  double Diagonal() const {
    double d = 0.0;
    for (const Member& m : members) d += m.world_from_object.scale;
    return d / static_cast<double>(members.size());
  }
  bool Sees(size_t frame) const {
    return std::any_of(members.begin(), members.end(), [&](const Member& m) { return m.frame == frame; });
  }
};

const ObjectReconstruction& ObjectOf(const std::vector<FuseFrame>& frames, const Member& m) {
  return frames[m.frame].objects->objects[m.object];
}

// The frames' estimated objects in tracks: each joins the nearest track of
// its category that has none of its frame and whose centre lies within the
// share of the smaller diagonal, or starts one.
std::vector<Track> Associate(const std::vector<FuseFrame>& frames, const FuseOptions& options) {
  std::vector<Track> tracks;
  for (size_t f = 0; f < frames.size(); ++f) {
    if (!frames[f].data->world_from_camera) continue;
    const Sim3d& world_from_camera = *frames[f].data->world_from_camera;
    const std::vector<ObjectReconstruction>& objects = frames[f].objects->objects;
    for (size_t k = 0; k < objects.size(); ++k) {
      const ObjectReconstruction& o = objects[k];
      if (!o.estimate || o.on_object_points_in_camera.cols() == 0) continue;
      const Member member{f, k, world_from_camera * o.estimate->camera_from_object};
      Track* nearest = nullptr;
      double nearest_distance = INFINITY;
      for (Track& t : tracks) {
        if (t.category != o.instance.category || t.Sees(f)) continue;
        const double distance = (t.Centre() - member.world_from_object.translation).norm();
        const double limit = options.max_centre_distance_share * std::min(t.Diagonal(), member.world_from_object.scale);
        if (distance < limit && distance < nearest_distance) nearest = &t, nearest_distance = distance;
      }
      if (nearest == nullptr) {
        tracks.push_back({o.instance.category, {}});
        nearest = &tracks.back();
      }
      nearest->members.push_back(member);
    }
  }
  return tracks;
}

// Share of `points_in_camera` within `distance_m` of the surface of z at
// world_from_object, seen from world_from_camera.
double InlierShare(const ShapeModel& model, const LatentCode& z, const Sim3d& world_from_object,
                   const Sim3d& world_from_camera, const Eigen::Matrix3Xd& points_in_camera, double distance_m) {
  if (points_in_camera.cols() == 0) return 0.0;
  const Sim3d object_from_camera = world_from_object.Inverse() * world_from_camera;
  const Eigen::VectorXf sdf = model.Sdf(z, (object_from_camera * points_in_camera).cast<float>());
  const double limit = distance_m / world_from_object.scale;
  return static_cast<double>((sdf.array().abs() < limit).count()) / static_cast<double>(sdf.size());
}

// The refinement over the used views from the starts (the members with the
// most points first), the lowest cost kept; hypothesis = the start's index.
ShapeViewsRefineResult RefineOverViews(const std::vector<FuseFrame>& frames, const Track& track,
                                       const std::vector<FusedView>& views, const CategoryModel& cm,
                                       const std::vector<std::pair<LatentCode, Sim3d>>& starts,
                                       const FuseOptions& options, uint64_t seed) {
  std::vector<ShapeRefineView> refine_views;
  const SupportPlane* plane_in_camera = nullptr;
  Sim3d plane_world_from_camera;
  for (size_t v = 0; v < track.members.size(); ++v) {
    if (!views[v].used) continue;
    const ObjectReconstruction& o = ObjectOf(frames, track.members[v]);
    const FrameData& data = *frames[track.members[v].frame].data;
    refine_views.push_back({o.on_object_points_in_camera, &data.frame, *data.world_from_camera});
    if (plane_in_camera == nullptr && o.support_plane) {
      plane_in_camera = &*o.support_plane;
      plane_world_from_camera = *data.world_from_camera;
    }
  }
  std::optional<SupportPlane> plane_in_world;
  if (plane_in_camera != nullptr) plane_in_world = TransformSupportPlane(*plane_in_camera, plane_world_from_camera);
  ShapeRefineOptions refine = options.refine;
  refine.seed ^= seed;
  std::optional<ShapeViewsRefineResult> best;
  for (size_t s = 0; s < starts.size(); ++s) {
    ShapeViewsRefineResult r = RefineShapeToViews(cm.model, cm.prior, starts[s].first, starts[s].second, refine_views,
                                                  plane_in_world ? &*plane_in_world : nullptr, refine);
    r.summary.hypothesis = static_cast<int>(s);
    if (!best || r.summary.final_cost < best->summary.final_cost) best = std::move(r);
  }
  return *best;
}

// One track fused: refined over its views from the starts, the views its
// shape does not explain left out (and the rest refined again), meshed.
FusedObject FuseTrack(const std::vector<FuseFrame>& frames, const Track& track, const CategoryModel& cm,
                      const FuseOptions& options, const LatentMeshOptions& mesh, uint64_t seed) {
  FusedObject out;
  out.category = track.category;
  std::vector<size_t> by_points(track.members.size());
  for (size_t v = 0; v < track.members.size(); ++v) {
    const Member& m = track.members[v];
    const ObjectReconstruction& o = ObjectOf(frames, m);
    const FrameData& data = *frames[m.frame].data;
    FusedView view;
    view.frame = data.frame.name;
    view.instance_id = o.instance.instance_id;
    view.num_points = static_cast<int>(o.on_object_points_in_camera.cols());
    view.world_from_object_single = m.world_from_object;
    view.score = PredictionScore(data, o);
    out.views.push_back(view);
    by_points[v] = v;
  }
  std::stable_sort(by_points.begin(), by_points.end(),
                   [&](size_t a, size_t b) { return out.views[a].num_points > out.views[b].num_points; });
  std::vector<std::pair<LatentCode, Sim3d>> starts;
  for (size_t s = 0; s < by_points.size() && static_cast<int>(s) < options.max_starts; ++s) {
    const Member& m = track.members[by_points[s]];
    starts.push_back({ObjectOf(frames, m).estimate->z, m.world_from_object});
  }
  ShapeViewsRefineResult fused = RefineOverViews(frames, track, out.views, cm, starts, options, seed);
  // The views the fused shape does not explain: left out, the rest again.
  bool dropped = false;
  for (size_t v = 0; v < track.members.size(); ++v) {
    const Member& m = track.members[v];
    FusedView& view = out.views[v];
    view.inlier_share =
        InlierShare(cm.model, fused.z, fused.world_from_object, *frames[m.frame].data->world_from_camera,
                    ObjectOf(frames, m).on_object_points_in_camera, options.inlier_distance_m);
    if (out.views.size() > 1 && view.inlier_share < options.min_view_inlier_share) {
      view.used = false;
      view.reason = "the fused shape explains " +
                    std::to_string(static_cast<int>(std::lround(100 * view.inlier_share))) +
                    " % of its points (the object moved, or this frame's answer is of something else)";
      dropped = true;
    }
  }
  if (dropped && out.NumUsedViews() > 0) {
    fused = RefineOverViews(frames, track, out.views, cm, {{fused.z, fused.world_from_object}}, options, seed);
  }
  out.z = fused.z;
  out.world_from_object = fused.world_from_object;
  out.summary = fused.summary;
  ObjectEstimate shape;
  shape.category = out.category;
  shape.z = out.z;
  DecodeEstimateShape(cm.decoder, &cm.model, mesh, shape);
  out.mesh_in_object = std::move(shape.mesh);
  out.nocs_size = shape.size;
  return out;
}

}  // namespace

FusedScene FuseFrames(const std::vector<FuseFrame>& frames, PipelineModels& models, const FuseOptions& options,
                      const LatentMeshOptions& mesh) {
  options.Check();
  const auto start = std::chrono::steady_clock::now();
  FusedScene scene;
  for (const FuseFrame& f : frames) {
    if (f.data == nullptr || f.objects == nullptr) throw std::invalid_argument("FuseFrames: a frame without data");
    if (!f.data->world_from_camera) {
      scene.problems.push_back(f.data->frame.name +
                               ": not placed in the capture's world (no world_from_camera), left out of the fusion");
      continue;
    }
    scene.frames.push_back(f.data->frame.name);
    scene.world_from_camera.push_back(*f.data->world_from_camera);
  }
  const std::vector<Track> tracks = Associate(frames, options);
  for (size_t t = 0; t < tracks.size(); ++t) {
    const Track& track = tracks[t];
    const std::string what = "fused object " + std::to_string(t) + " (" + std::string(Name(track.category)) +
                             ", first in " + frames[track.members.front().frame].data->frame.name + ")";
    if (static_cast<int>(track.members.size()) < options.min_views) {
      scene.problems.push_back(what + ": seen in " + std::to_string(track.members.size()) + " frame(s), fewer than " +
                               std::to_string(options.min_views) + ": left out");
      continue;
    }
    FusedObject object = FuseTrack(frames, track, models.Shape(track.category), options, mesh, t);
    for (const FusedView& v : object.views) {
      if (!v.used)
        scene.problems.push_back(what + ": " + v.frame + " instance " + std::to_string(v.instance_id) +
                                 " left out: " + v.reason);
    }
    scene.objects.push_back(std::move(object));
  }
  scene.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return scene;
}

namespace {

// The fused objects a frame sees (those with a used view of it), in its
// camera, each compared with its instance's mask there.
Scene FrameScene(const FusedScene& fused, const FrameData& data) {
  Scene scene;
  scene.frame_name = data.frame.name;
  scene.intrinsics = data.frame.intrinsics;
  for (const FusedObject& o : fused.objects) {
    for (const FusedView& v : o.views) {
      if (!v.used || v.frame != data.frame.name) continue;
      SceneObject object;
      object.pose.instance_id = v.instance_id;
      object.pose.category = o.category;
      object.pose.camera_from_object = o.CameraFromObject(*data.world_from_camera);
      object.pose.nocs_size = o.nocs_size;
      object.pose.score = v.score;
      object.mesh_in_object = o.mesh_in_object.Empty() ? BoxMesh(o.nocs_size) : o.mesh_in_object;
      object.mesh_source = "fused";
      scene.objects.push_back(std::move(object));
    }
  }
  return scene;
}

// The whole fused scene in the first placed frame's camera, the other
// cameras as nodes (scene.glb).
Scene ExportScene(const FusedScene& fused, const std::vector<FrameData>& frames) {
  const FrameData* first = &frames.front();
  Scene scene;
  scene.frame_name = first->frame.name;
  scene.intrinsics = first->frame.intrinsics;
  const Sim3d first_from_world = first->world_from_camera->Inverse();
  for (size_t k = 0; k < fused.objects.size(); ++k) {
    const FusedObject& o = fused.objects[k];
    SceneObject object;
    object.pose.instance_id = static_cast<int32_t>(k + 1);
    object.pose.category = o.category;
    object.pose.camera_from_object = first_from_world * o.world_from_object;
    object.pose.nocs_size = o.nocs_size;
    object.mesh_in_object = o.mesh_in_object.Empty() ? BoxMesh(o.nocs_size) : o.mesh_in_object;
    object.mesh_source = "fused";
    scene.objects.push_back(std::move(object));
  }
  for (const FrameData& f : frames) {
    if (&f == first) continue;
    scene.more_cameras.push_back({f.frame.name, f.frame.intrinsics, first_from_world * *f.world_from_camera});
  }
  return scene;
}

// A frame's predictions after fusion: the fused objects it sees, and its
// own answers where no fused object took them (left out, or too few views).
EvalFrame FusedPredictions(const FrameData& data, const FrameReconstruction& objects, const FusedScene& fused) {
  EvalFrame frame;
  frame.name = data.frame.name;
  for (const ObjectPose& gt : data.ground_truth) {
    frame.gt_categories.push_back(gt.category);
    frame.gt_camera_from_object.push_back(gt.camera_from_object.ToMatrix());
    frame.gt_sizes.push_back(gt.nocs_size);
    frame.gt_handle_visible.push_back(gt.handle_visible);
  }
  std::set<int32_t> taken;
  const auto add = [&](Category category, const Sim3d& camera_from_object, const Eigen::Vector3d& size, double score) {
    frame.pred_categories.push_back(category);
    frame.pred_camera_from_object.push_back(camera_from_object.ToMatrix());
    frame.pred_sizes.push_back(size);
    frame.pred_scores.push_back(score);
  };
  for (const SceneObject& o : FrameScene(fused, data).objects) {
    taken.insert(o.pose.instance_id);
    add(o.pose.category, o.pose.camera_from_object, o.pose.nocs_size, o.pose.score);
  }
  for (const ObjectReconstruction& o : objects.objects) {
    if (!o.estimate || taken.count(o.instance.instance_id)) continue;
    add(o.instance.category, o.estimate->camera_from_object, o.estimate->size, PredictionScore(data, o));
  }
  return frame;
}

// How far an estimated camera path is from the poses the dataset gave, each
// frame relative to the first (the estimated world is the first camera).
nlohmann::json CameraErrorJson(const Sim3d& world_from_camera, const Sim3d& first_world_from_camera, const Sim3d& given,
                               const Sim3d& first_given) {
  const Sim3d truth = first_given.Inverse() * given;
  const Sim3d estimate = first_world_from_camera.Inverse() * world_from_camera;
  const Sim3d error = truth.Inverse() * estimate;
  return {{"translation_m", error.translation.norm()},
          {"rotation_deg", error.rotation.angularDistance(Eigen::Quaterniond::Identity()) * 180.0 / M_PI}};
}

// scene.json; `renders` and `given`: per placed frame, in fused.frames'
// order, its render from the fused scene and the dataset's pose; `estimated`:
// whether the placement is the estimated camera path (the first frame's
// camera its world).
nlohmann::json FusedSceneJson(const FusedScene& fused, const std::vector<FrameRenderResult>& renders,
                              const std::vector<std::optional<Sim3d>>& given, bool estimated) {
  CHECK_EQ(renders.size(), fused.frames.size()) << "a render per placed frame";
  nlohmann::json objects = nlohmann::json::array();
  for (const FusedObject& o : fused.objects) {
    nlohmann::json views = nlohmann::json::array();
    for (const FusedView& v : o.views) {
      nlohmann::json j = {{"frame", v.frame},
                          {"instance_id", v.instance_id},
                          {"num_points", v.num_points},
                          {"score", v.score},
                          {"world_from_object_single", MatrixJson(v.world_from_object_single.ToMatrix())},
                          {"inlier_share", v.inlier_share},
                          {"used", v.used}};
      if (!v.used) j["reason"] = v.reason;
      if (v.chamfer_single >= 0) j["chamfer_single_x1e3"] = 1e3 * v.chamfer_single;
      views.push_back(j);
    }
    const Eigen::Vector3d size_m = o.nocs_size * (o.world_from_object.scale / std::max(o.nocs_size.norm(), 1e-12));
    objects.push_back({{"category", std::string(Name(o.category))},
                       {"world_from_object", MatrixJson(o.world_from_object.ToMatrix())},
                       {"size_m", VectorJson(size_m)},
                       {"nocs_size", VectorJson(o.nocs_size)},
                       {"latent", std::vector<float>(o.z.data(), o.z.data() + o.z.size())},
                       {"views", views},
                       {"refine", RefineSummaryJson(o.summary)}});
    if (o.chamfer >= 0) objects.back()["chamfer_x1e3"] = 1e3 * o.chamfer;
  }
  nlohmann::json frames = nlohmann::json::array();
  for (size_t f = 0; f < fused.frames.size(); ++f) {
    nlohmann::json j = {{"name", fused.frames[f]},
                        {"world_from_camera", MatrixJson(fused.world_from_camera[f].ToMatrix())}};
    if (estimated && given[f] && given[0]) {
      j["given_world_from_camera"] = MatrixJson(given[f]->ToMatrix());
      j["camera_error"] = CameraErrorJson(fused.world_from_camera[f], fused.world_from_camera[0], *given[f], *given[0]);
    }
    j["agreement"] = nlohmann::json::parse(FrameResultJson(renders[f])).value("frame", nlohmann::json());
    frames.push_back(j);
  }
  return {{"format", "gcasp-fused-scene/1"},
          {"camera_poses", estimated ? "estimated" : "given"},
          {"objects", objects},
          {"frames", frames},
          {"problems", fused.problems},
          {"seconds", fused.seconds}};
}

// The chamfer distances of the fused objects and of their views' own
// shapes to the ground truth's meshes (by the views' instance ids), where
// the dataset under `data_dir` has them.
void MeasureShapes(const std::vector<FrameData>& frames, const std::vector<FrameReconstruction>& objects,
                   const fs::path& data_dir, FusedScene& fused) {
  if (data_dir.empty()) return;
  ObjectModelCache meshes;
  constexpr int kChamferPoints = 2000;
  const auto mesh_of = [&](const FrameData& data, int32_t id) -> const TriangleMesh* {
    for (const ObjectPose& gt : data.ground_truth) {
      if (gt.instance_id != id) continue;
      const std::optional<fs::path> path = FindObjectModel(data_dir, data.frame.name, gt);
      return path ? &meshes.Load(*path).mesh_in_object : nullptr;
    }
    return nullptr;
  };
  for (FusedObject& o : fused.objects) {
    for (FusedView& v : o.views) {
      for (size_t f = 0; f < frames.size(); ++f) {
        if (frames[f].frame.name != v.frame) continue;
        const TriangleMesh* truth = mesh_of(frames[f], v.instance_id);
        if (truth == nullptr) continue;
        if (o.chamfer < 0 && !o.mesh_in_object.Empty())
          o.chamfer = SurfaceChamfer(o.mesh_in_object, *truth, kChamferPoints, 0);
        for (const ObjectReconstruction& single : objects[f].objects) {
          if (single.instance.instance_id == v.instance_id && single.estimate && !single.estimate->mesh.Empty()) {
            v.chamfer_single = SurfaceChamfer(single.estimate->mesh, *truth, kChamferPoints, 0);
          }
        }
      }
    }
  }
}

// The shard's frames by the folder of their name ("" for a capture's).
std::map<std::string, std::vector<size_t>> SceneFolders(const Dataset& dataset, const ReconstructOptions& options) {
  std::map<std::string, std::vector<size_t>> folders;
  int taken = 0;
  for (size_t i = static_cast<size_t>(options.shard.index); i < dataset.NumFrames();
       i += static_cast<size_t>(options.shard.count)) {
    if (options.max_frames > 0 && taken++ >= options.max_frames) break;
    folders[fs::path(dataset.FrameName(i)).parent_path().generic_string()].push_back(i);
  }
  return folders;
}

// The folder's frames as read (a frame that cannot be read is a problem).
std::vector<FrameData> ReadFolderFrames(const Dataset& dataset, const std::vector<size_t>& indices,
                                        std::vector<std::string>& problems) {
  std::vector<FrameData> frames;
  frames.reserve(indices.size());
  for (size_t i : indices) {
    try {
      frames.push_back(dataset.ReadFrame(i));
    } catch (const std::exception& e) {
      problems.push_back(dataset.FrameName(i) + ": left out of the fusion: " + e.what());
      LOG(WARNING) << problems.back();
    }
  }
  return frames;
}

// The poses the dataset gave each frame, and whether they were replaced
// by the estimated camera path.
struct Placement {
  std::vector<std::optional<Sim3d>> given;
  bool estimated = false;
};

// Sets each frame's world_from_camera as options.camera_poses says.
Placement PlaceFrames(std::vector<FrameData>& frames, const FuseOptions& options, std::vector<std::string>& problems) {
  Placement placement;
  std::vector<std::optional<Sim3d>>& given = placement.given;
  for (const FrameData& f : frames) given.push_back(f.world_from_camera);
  const bool all_given = std::all_of(given.begin(), given.end(), [](const auto& p) { return p.has_value(); });
  placement.estimated = options.camera_poses == CameraPoseSource::kEstimated ||
                        (options.camera_poses == CameraPoseSource::kAuto && !all_given);
  if (!placement.estimated) return placement;
  std::vector<const RgbdFrame*> path_frames;
  for (const FrameData& f : frames) path_frames.push_back(&f.frame);
  const CameraPath path = EstimateCameraPath(path_frames, options.motion);
  for (size_t f = 0; f < frames.size(); ++f) frames[f].world_from_camera = path.world_from_camera[f];
  problems.insert(problems.end(), path.problems.begin(), path.problems.end());
  LOG(INFO) << "camera path of " << frames.size() << " frames estimated in " << path.seconds << " s";
  return placement;
}

// One scene folder: its frames placed and through the per-frame pipeline,
// fused, and written. Adds the frames' predictions to `predictions`.
void FuseSceneFolder(const Dataset& dataset, const std::string& folder, const std::vector<size_t>& indices,
                     PipelineModels& models, Renderer& renderer, const ReconstructOptions& options,
                     const FuseOptions& fuse, std::vector<EvalFrame>& predictions, FuseRunSummary& summary) {
  std::vector<std::string> problems;
  std::vector<FrameData> read = ReadFolderFrames(dataset, indices, problems);
  const Placement placement = PlaceFrames(read, fuse, problems);
  std::vector<FrameData> frames;
  std::vector<FrameReconstruction> objects;
  std::vector<std::optional<Sim3d>> given_of_placed;
  frames.reserve(read.size());
  objects.reserve(read.size());
  for (size_t f = 0; f < read.size(); ++f) {
    if (!read[f].world_from_camera) {
      problems.push_back(read[f].frame.name + ": not placed in the capture's world, left out");
      continue;
    }
    try {
      FrameData data = FrameWithInstances(read[f], models, options);
      objects.push_back(ReconstructFrameObjects(data, models, options.pipeline));
      frames.push_back(std::move(data));
      given_of_placed.push_back(placement.given[f]);
    } catch (const std::exception& e) {
      problems.push_back(read[f].frame.name + ": left out of the fusion: " + e.what());
      LOG(WARNING) << problems.back();
    }
  }
  read.clear();
  if (frames.empty()) {
    throw std::runtime_error("no frame of " + (folder.empty() ? std::string("the capture") : folder) +
                             " can be placed and estimated: nothing to fuse (" +
                             (problems.empty() ? std::string("no frames") : problems.front()) + ")");
  }
  std::vector<FuseFrame> inputs;
  for (size_t f = 0; f < frames.size(); ++f) inputs.push_back({&frames[f], &objects[f]});
  FusedScene fused = FuseFrames(inputs, models, fuse, options.pipeline.estimate.mesh);
  fused.problems.insert(fused.problems.begin(), problems.begin(), problems.end());
  MeasureShapes(frames, objects, options.data_dir, fused);
  const fs::path root = options.output_dir / "fused";
  const fs::path dir = folder.empty() ? root : root / FrameOutputPath(folder);
  RenderQaOptions render = options.render;
  render.output_dir = root;
  render.write_glb = render.write_ply = false;
  std::vector<FrameRenderResult> renders;
  for (size_t f = 0; f < frames.size(); ++f) {
    renders.push_back(RenderFrame(frames[f], FrameScene(fused, frames[f]), renderer, render));
    predictions.push_back(FusedPredictions(frames[f], objects[f], fused));
  }
  fs::create_directories(dir);
  if (options.render.write_glb) WriteSceneGlb(dir / "scene.glb", ExportScene(fused, frames), options.render.glb);
  WriteTextAtomically(dir / "scene.json",
                      FusedSceneJson(fused, renders, given_of_placed, placement.estimated).dump(1) + "\n");
  ++summary.num_scenes;
  summary.num_frames += static_cast<int>(fused.frames.size());
  summary.num_objects += static_cast<int>(fused.objects.size());
  LOG(INFO) << (dir / "scene.json").string() << ": " << fused.objects.size() << " objects from " << fused.frames.size()
            << " frames in " << fused.seconds << " s";
}

}  // namespace

FuseRunSummary FuseCaptures(const Dataset& dataset, const ReconstructOptions& options, const FuseOptions& fuse) {
  options.Check();
  fuse.Check();
  if (options.labels != LabelSource::kNetwork) {
    throw std::invalid_argument("FuseCaptures: fusion labels with the network (oracle labels are for single frames)");
  }
  PipelineModels models(options.models_root, options.segmentation_model, options.classifier_model);
  Renderer renderer;
  FuseRunSummary summary;
  std::vector<EvalFrame> predictions;
  for (const auto& [folder, indices] : SceneFolders(dataset, options)) {
    if (StopSignal() != 0) break;
    try {
      FuseSceneFolder(dataset, folder, indices, models, renderer, options, fuse, predictions, summary);
    } catch (const FileWriteError&) {
      throw;
    } catch (const std::exception& e) {
      ++summary.num_failed;
      LOG(ERROR) << (folder.empty() ? std::string("capture") : folder) << ": not fused: " << e.what();
    }
  }
  if (!predictions.empty()) WriteEvalFrames(options.output_dir / "fused" / "predictions.json", predictions);
  return summary;
}

}  // namespace gcasp
