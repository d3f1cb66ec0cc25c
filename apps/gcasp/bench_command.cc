// `gcasp bench <stage>`: times a stage on generated input and prints one
// JSON object per line: {"stage": ..., "median_ms": ..., "runs": ...}.
#include <algorithm>
#include <chrono>
#include <iostream>
#include <map>
#include <nlohmann/json.hpp>
#include <opencv2/core.hpp>
#include <random>
#include <string>
#include <thread>
#include <vector>

#include "commands.h"
#include "gcasp/core/backproject.h"
#include "gcasp/core/logging.h"
#include "gcasp/core/resources.h"
#include "gcasp/core/statistics.h"
#include "gcasp/estimate/object_estimator.h"
#include "gcasp/estimate/oracle_labels.h"
#include "gcasp/eval/box_iou.h"
#include "gcasp/eval/chamfer.h"
#include "gcasp/eval/map.h"
#include "gcasp/io/dataset.h"
#include "gcasp/mesh/marching_cubes.h"
#include "gcasp/pipeline/fuse.h"
#include "gcasp/pipeline/reconstruct.h"
#include "gcasp/render/renderer.h"
#include "gcasp/segment/segment_training.h"
#include "gcasp/segment/segmentation_model.h"
#include "gcasp/shape/shape_mesh.h"
#include "gcasp/shape/shape_model.h"
#include "gcasp/shape/sphere_decoder.h"
#include "gcasp/shape/torch_threads.h"
#include "gcasp/synth/scene_generator.h"
#include "gcasp/synth/sdf_sampling.h"
#include "gcasp/synth/shape_families.h"

namespace gcasp {
namespace {

// Runs `fn` `runs` times after one warm-up; returns the per-run times in ms.
template <typename F>
std::vector<double> Time(int runs, F&& fn) {
  fn();
  std::vector<double> ms;
  for (int i = 0; i < runs; ++i) {
    const auto start = std::chrono::steady_clock::now();
    fn();
    ms.push_back(std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count());
  }
  return ms;
}

void Report(const std::string& stage, const std::vector<double>& ms, nlohmann::json extra = {}) {
  const auto [min, max] = std::minmax_element(ms.begin(), ms.end());
  nlohmann::json line = {
      {"stage", stage}, {"median_ms", Median(ms)}, {"runs", ms.size()}, {"min_ms", *min}, {"max_ms", *max}};
  for (auto& [key, value] : extra.items()) line[key] = value;
  std::cout << line.dump() << std::endl;
}

Eigen::Matrix4d RandomPose(std::mt19937& rng) {
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  const Eigen::Quaterniond q(Eigen::Vector4d(u(rng), u(rng), u(rng), u(rng)).normalized());
  Eigen::Matrix4d m = Eigen::Matrix4d::Identity();
  m.topLeftCorner<3, 3>() = (0.2 + 0.1 * u(rng)) * q.toRotationMatrix();
  m.topRightCorner<3, 1>() = Eigen::Vector3d(0.1 * u(rng), 0.1 * u(rng), 0.8 + 0.1 * u(rng));
  return m;
}

std::vector<EvalFrame> RandomFrames(int num_frames, std::mt19937& rng) {
  std::uniform_real_distribution<double> u(0.0, 1.0);
  std::vector<EvalFrame> frames(num_frames);
  for (EvalFrame& f : frames) {
    for (int k = 0; k < 5; ++k) {
      const Category c = static_cast<Category>(1 + k % kNumCategories);
      const Eigen::Matrix4d gt = RandomPose(rng);
      Eigen::Matrix4d pred = gt;
      pred.topRightCorner<3, 1>() += Eigen::Vector3d::Constant(0.02 * (u(rng) - 0.5));
      const Eigen::Vector3d size(0.4 + 0.2 * u(rng), 0.5 + 0.2 * u(rng), 0.4 + 0.2 * u(rng));
      f.gt_categories.push_back(c);
      f.gt_camera_from_object.push_back(gt);
      f.gt_sizes.push_back(size);
      f.gt_handle_visible.push_back(true);
      f.pred_categories.push_back(c);
      f.pred_camera_from_object.push_back(pred);
      f.pred_sizes.push_back(size * (0.9 + 0.2 * u(rng)));
      f.pred_scores.push_back(u(rng));
    }
  }
  return frames;
}

// Five closed meshes of about 20k triangles each (a ShapeNet model's order),
// NOCS-sized, posed 0.6 to 1 m in front of a NOCS camera: rounded boxes and
// tori of varied proportions.
std::vector<RenderObject> RenderBenchObjects() {
  std::vector<RenderObject> objects;
  for (int k = 0; k < 5; ++k) {
    constexpr int kCells = 80;
    const double spacing = 1.0 / (kCells - 1);
    ScalarGrid grid(Eigen::Vector3i::Constant(kCells), Eigen::Vector3d::Constant(-0.5), spacing);
    const Eigen::Vector3d half(0.22 + 0.04 * k, 0.3 - 0.03 * k, 0.25);
    for (int z = 0; z < kCells; ++z) {
      for (int y = 0; y < kCells; ++y) {
        for (int x = 0; x < kCells; ++x) {
          const Eigen::Vector3d p = grid.Point(x, y, z);
          double d;
          if (k % 2 == 0) {  // rounded box
            const Eigen::Vector3d q = p.cwiseAbs() - half + Eigen::Vector3d::Constant(0.05);
            d = q.cwiseMax(0.0).norm() + std::min(q.maxCoeff(), 0.0) - 0.05;
          } else {  // torus about y
            const double ring = std::hypot(p.x(), p.z()) - 0.3;
            d = std::hypot(ring, p.y()) - 0.1;
          }
          grid.at(x, y, z) = static_cast<float>(d);
        }
      }
    }
    RenderObject o;
    o.mesh = ExtractIsosurface(grid);
    const double angle = 0.7 * k;
    o.camera_from_mesh =
        Sim3d(0.25, Eigen::Quaterniond(Eigen::AngleAxisd(angle, Eigen::Vector3d(1, 2, 0.5).normalized())),
              Eigen::Vector3d(-0.24 + 0.12 * k, (k % 2 ? 0.08 : -0.08), 0.6 + 0.1 * k));
    o.id = k;
    o.color = Eigen::Vector3d(0.2 + 0.15 * k, 0.5, 0.8 - 0.15 * k);
    objects.push_back(std::move(o));
  }
  return objects;
}

// g_f on the 48^3 grid and marching cubes per object, for every model in
// `models` (`gcasp bench mesh`).
void BenchMesh(int runs, const std::filesystem::path& models, const LatentMeshOptions& options) {
  // g_f on the 48^3 grid (near the surface only) and marching cubes, per
  // object: each run meshes another training latent of the category.
  for (const CategoryInfo& info : AllCategories()) {
    const std::filesystem::path dir = ShapeModelDir(models, info.category);
    if (!std::filesystem::exists(dir / "manifest.json")) {
      LOG(WARNING) << "bench mesh: no model in " << dir.string() << "; skipped";
      continue;
    }
    const ShapeModel model = ShapeModel::Load(dir);
    const int num_latents = static_cast<int>(model.training_shape_ids().size());
    int next = 0;
    long evaluations = 0, faces = 0;
    const int n = runs;
    const std::vector<double> ms = Time(n, [&] {
      const LatentMeshResult mesh = ExtractLatentMesh(model, model.TrainingLatent(next++ % num_latents), options);
      evaluations += mesh.num_evaluations;
      faces += mesh.mesh.NumFaces();
    });
    // The pruning's price: meshes that differ from evaluating g_f at
    // every grid point, over the same latents.
    LatentMeshOptions dense = options;  // the same grid, every point evaluated
    dense.band_scale = 1e9;
    dense.refinement = SdfGridRefinement::kLevels;
    dense.finest_band_scale = -1.0;
    int differ = 0;
    for (int i = 0; i <= n; ++i) {
      const LatentCode z = model.TrainingLatent(i % num_latents);
      differ += ExtractLatentMesh(model, z, options).mesh.faces != ExtractLatentMesh(model, z, dense).mesh.faces;
    }
    Report("mesh_" + std::string(info.name), ms,
           {{"resolution", options.resolution},
            {"coarse_factor", options.coarse_factor},
            {"band_scale", options.band_scale},
            {"sphere_margin", options.sphere_margin},
            {"finest_band_scale", options.finest_band_scale},
            {"refinement", options.refinement == SdfGridRefinement::kLevelsTrackingSurface ? "track" : "levels"},
            {"sdf_evaluations_per_object", evaluations / (n + 1)},
            {"faces_per_object", faces / (n + 1)},
            {"meshes_differing_from_dense", differ},
            {"meshes_compared", n + 1},
            {"architecture",
             {{"fine_depth", model.architecture().fine_depth}, {"fine_width", model.architecture().fine_width}}}});
  }
}

// Shape + pose per object from oracle labels, for every model in `models`
// (`gcasp bench estimate`).
void BenchEstimate(int runs, const std::filesystem::path& models) {
  // Descriptor shape optimisation + RANSAC-Umeyama pose per object (no
  // mesh), on oracle-labelled surface points of training shapes decoded
  // by each model, placed 0.8 m in front of the camera.
  for (const CategoryInfo& info : AllCategories()) {
    const std::filesystem::path dir = ShapeModelDir(models, info.category);
    if (!std::filesystem::exists(dir / "manifest.json")) {
      LOG(WARNING) << dir.string() << ": no shape model; " << info.name << " skipped";
      continue;
    }
    const ShapeModel model = ShapeModel::Load(dir);
    const SphereDecoder decoder = SphereDecoder::FromModel(model);
    std::vector<Eigen::Matrix3Xd> clouds;
    std::vector<std::vector<int>> labels;
    std::mt19937_64 sample_rng(3);
    for (int i = 0; i < 8; ++i) {
      const LatentCode z = model.TrainingLatent(i);
      const TriangleMesh mesh = ExtractLatentMesh(model, z).mesh;
      const Sim3d camera_from_object(0.25, Eigen::Matrix3d::Identity(), Eigen::Vector3d(0, 0, 0.8));
      Eigen::Matrix3Xd points = mesh.SampleSurface(2000, sample_rng);
      for (Eigen::Index c = 0; c < points.cols(); ++c)
        points.col(c) = camera_from_object * Eigen::Vector3d(points.col(c));
      labels.push_back(
          OracleLabels(points, std::vector<char>(points.cols(), 1), camera_from_object, decoder.Spheres(z)));
      clouds.push_back(std::move(points));
    }
    ObjectEstimateOptions options;
    options.decode_mesh = false;
    int next = 0;
    const std::vector<double> ms = Time(runs, [&] {
      const int i = next++ % static_cast<int>(clouds.size());
      EstimateObject(info.category, decoder, nullptr, clouds[static_cast<size_t>(i)], labels[static_cast<size_t>(i)],
                     options);
    });
    Report("estimate_" + std::string(info.name), ms,
           {{"points", 2000},
            {"descriptors", options.shape.num_descriptors},
            {"iterations", options.shape.iterations},
            {"note", "descriptor optimisation + RANSAC-Umeyama pose per object, no mesh"}});
  }
}
// A random object cloud for timing: `n` points on an ellipsoid 0.8 m away.
Eigen::Matrix3Xd TimingCloud(int n, std::mt19937_64& rng) {
  std::normal_distribution<double> normal;
  Eigen::Matrix3Xd points(3, n);
  for (int i = 0; i < n; ++i) {
    const Eigen::Vector3d d = Eigen::Vector3d(normal(rng), normal(rng), normal(rng)).normalized();
    points.col(i) = Eigen::Vector3d(0.05 * d.x(), 0.08 * d.y(), 0.8 + 0.05 * d.z());
  }
  return points;
}

// The segmentation network's inference per object (3000 observed points)
// and training throughput, for each architecture at the default width with
// random weights (the time does not depend on them), and for the trained
// network in `segment_dir` when there is one.
void BenchSegment(int runs, const std::filesystem::path& segment_dir) {
  UseAllCoresForTorch();  // as SegmentationModel::Load does
  std::mt19937_64 rng(11);
  const Eigen::Matrix3Xd cloud = TimingCloud(3000, rng);
  std::vector<std::pair<std::string, SegmentationModel>> models;
  for (SegmentationKind kind : {SegmentationKind::kPointNet, SegmentationKind::kEdgeConv}) {
    SegmentationArchitecture a;
    a.kind = kind;
    models.emplace_back(Name(kind), SegmentationModel(a, 1));
  }
  if (std::filesystem::exists(segment_dir / "manifest.json")) {
    models.emplace_back("trained", SegmentationModel::Load(segment_dir));
  }
  for (const auto& [name, model] : models) {
    const SegmentationArchitecture& a = model.architecture();
    Report("segment_" + name, Time(runs, [&] { model.Segment(Category::kMug, cloud); }),
           {{"architecture", Name(a.kind)},
            {"width", a.width},
            {"points", a.num_points},
            {"classes", a.num_primitives + 1},
            {"threads", std::thread::hardware_concurrency()}});
  }
  // Training: 20 steps of 16 examples on random clouds with random labels.
  const std::filesystem::path dir = std::filesystem::temp_directory_path() / "gcasp_bench_segment";
  SegmentExamples examples;
  for (int i = 0; i < 64; ++i) {
    SegmentExample e;
    e.category = Category::kMug;
    e.points_in_camera = TimingCloud(1500, rng).cast<float>();
    e.labels = decltype(e.labels)::NullaryExpr(examples.yaw_steps, 1500, [&] { return int16_t(rng() % 256); });
    examples.examples.push_back(std::move(e));
  }
  WriteSegmentExamples(dir / "examples.bin", examples);
  for (SegmentationKind kind : {SegmentationKind::kPointNet, SegmentationKind::kEdgeConv}) {
    SegmentTrainingOptions o;
    o.examples_path = dir / "examples.bin";
    o.architecture.kind = kind;
    o.max_steps_this_run = 20;
    const SegmentTrainingResult r = TrainSegmentationModel(o);
    Report(std::string("segment_train_") + Name(kind), {1e3 * o.batch / r.examples_per_second},
           {{"examples_per_second", r.examples_per_second},
            {"batch", o.batch},
            {"steps", 20},
            {"note", "median_ms is per example"}});
  }
  std::filesystem::remove_all(dir);
}

}  // namespace

// Synthetic 640x480 frames of 5 objects (held-out shapes of the data
// engine; placement may fit fewer than 5: generate three times as many)
// under <dir>/data, for the reconstruct and refine benches.
std::unique_ptr<Dataset> BenchFrames(const std::filesystem::path& dir, int count) {
  std::filesystem::remove_all(dir);
  ShapeMeshOptions mesh;
  mesh.resolution = 96;
  SceneDatasetOptions data;
  data.output_dir = dir / "data";
  data.split = "val";
  data.count = 3 * count;
  data.seed = 321;
  data.scene.min_objects = data.scene.max_objects = 5;
  data.scene.max_distractors = 0;
  GenerateSceneDataset(ShapePool::Generate(2, 200000, mesh), data);
  return OpenDataset(data.output_dir, {.read_coord = false});
}

// The refinements against depth per object (pose, then joint), on the
// pipeline's own estimates (network labels) of BenchFrames.
void BenchRefine(int runs, const std::filesystem::path& models, const std::filesystem::path& segmentation) {
  const std::filesystem::path dir = std::filesystem::temp_directory_path() / "gcasp_bench_refine";
  const auto dataset = BenchFrames(dir, 4);
  PipelineModels networks(models, segmentation);
  for (const RefineMode mode : {RefineMode::kPose, RefineMode::kJoint}) {
    FramePipelineOptions options;
    options.refine = mode;
    std::map<std::string, std::vector<double>> ms;
    for (size_t i = 0; i < dataset->NumFrames() && ms["all"].size() < static_cast<size_t>(runs); ++i) {
      for (const ObjectReconstruction& o : ReconstructFrameObjects(dataset->ReadFrame(i), networks, options).objects) {
        if (!o.refine || i == 0) continue;  // the first frame warms up
        ms["all"].push_back(o.refine_ms);
        ms[std::string(Name(o.instance.category))].push_back(o.refine_ms);
      }
    }
    nlohmann::json per_category;
    for (const auto& [name, values] : ms) per_category[name] = Median(values);
    const bool pose = mode == RefineMode::kPose;
    Report(pose ? "refine_object" : "refine_joint_object", ms["all"],
           {{"median_ms_by_category", per_category},
            {"goal_ms", 30},
            {"note", pose ? "RefinePoseToDepth per object: 500 points, free space, 4 turns for camera/laptop/mug"
                          : "RefineShapeToDepth per object: 300 points, 150 free-space samples in the object's cube "
                            "and 150 on the points' rays, z along 16 directions with the pose, the contact with the "
                            "support plane (its RANSAC timed too); its mesh decoded after (not timed here)"}});
  }
  std::filesystem::remove_all(dir);
}

// `gcasp reconstruct`'s per-frame job on BenchFrames: read, segment,
// estimate, mesh, render, export and write everything, as one frame of a run.
void BenchReconstruct(int runs, const std::filesystem::path& models, const std::filesystem::path& segmentation,
                      const std::filesystem::path& classifier, InstanceSource instances) {
  const std::filesystem::path dir = std::filesystem::temp_directory_path() / "gcasp_bench_reconstruct";
  const auto dataset = BenchFrames(dir, runs + 1);
  ReconstructOptions options;
  options.output_dir = dir / "out";
  options.models_root = models;
  options.segmentation_model = segmentation;
  options.instances = instances;
  PipelineModels networks(models, segmentation, classifier);
  for (const CategoryInfo& c : AllCategories()) networks.Shape(c.category);
  networks.Segmentation();
  if (instances != InstanceSource::kGiven) networks.Classifier();
  Renderer renderer;
  std::vector<double> total, read, estimate, scene;
  std::map<std::string, std::vector<double>> stages;
  int objects = 0, timed = -1;
  for (size_t i = 0; i < dataset->NumFrames() && timed < runs; ++i) {
    const auto start = std::chrono::steady_clock::now();
    const FrameData frame = dataset->ReadFrame(i);
    if (frame.frame.instances.size() != 5) continue;
    const double read_ms = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
    const ReconstructedFrame r = ReconstructFrame(frame, networks, renderer, options, "bench");
    if (++timed == 0) continue;  // warm-up
    total.push_back(std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count());
    read.push_back(read_ms);
    estimate.push_back(r.estimate_ms);
    scene.push_back(r.scene_ms);
    std::map<std::string, double> sum;
    for (const ObjectReconstruction& o : r.objects.objects) {
      sum["observe"] += o.observe_ms, sum["segment"] += o.segment_ms, sum["shape"] += o.shape_ms;
      sum["pose"] += o.pose_ms, sum["refine"] += o.refine_ms, sum["mesh"] += o.mesh_ms;
    }
    if (r.found) sum["find_instances"] = r.found->candidates_ms + r.found->classify_ms;
    for (const auto& [stage, ms] : sum) stages[stage].push_back(ms);
    objects += static_cast<int>(r.objects.objects.size());
  }
  nlohmann::json breakdown = {
      {"read", Median(read)}, {"estimate_all_objects", Median(estimate)}, {"render_export_write", Median(scene)}};
  for (const auto& [stage, ms] : stages) breakdown[stage + "_all_objects"] = Median(ms);
  Report("reconstruct_frame", total,
         {{"width", 640},
          {"height", 480},
          {"objects_per_frame", static_cast<double>(objects) / total.size()},
          {"median_stage_ms", breakdown},
          {"goal_ms", 500},
          {"torch_threads", TorchDefaultThreads()},
          {"instances", Name(instances)},
          {"note",
           "per frame, --refine joint, files written (scene.glb, scene.ply, objects/*.ply, overlay, residual, "
           "result.json)"}});
  std::filesystem::remove_all(dir);
}

// Fusion of a capture's frames (pipeline/fuse.h): synthetic sequences of
// 10 frames of one scene of 5 objects (held-out shapes), the per-frame
// pipeline untimed, then FuseFrames timed per fused object.
void BenchFuse(int runs, const std::filesystem::path& models, const std::filesystem::path& segmentation) {
  const std::filesystem::path dir = std::filesystem::temp_directory_path() / "gcasp_bench_fuse";
  std::filesystem::remove_all(dir);
  ShapeMeshOptions mesh;
  mesh.resolution = 96;
  SceneDatasetOptions data;
  data.output_dir = dir / "data";
  data.split = "val";
  data.frames_per_scene = 10;
  data.count = 10 * (runs + 1);
  data.sequences = true;
  data.seed = 321;
  data.scene.min_objects = data.scene.max_objects = 5;
  data.scene.max_distractors = 0;
  GenerateSceneDataset(ShapePool::Generate(2, 200000, mesh), data);
  const auto dataset = OpenDataset(data.output_dir, {.read_coord = false});
  PipelineModels networks(models, segmentation);
  for (const CategoryInfo& c : AllCategories()) networks.Shape(c.category);
  const FramePipelineOptions pipeline;
  std::map<std::string, std::vector<size_t>> scenes;
  for (size_t i = 0; i < dataset->NumFrames(); ++i) {
    scenes[std::filesystem::path(dataset->FrameName(i)).parent_path().string()].push_back(i);
  }
  std::vector<double> per_object;
  double views = 0.0;
  int objects = 0;
  bool warm = false;
  for (const auto& [scene, indices] : scenes) {
    std::vector<FrameData> frames;
    std::vector<FrameReconstruction> estimates;
    frames.reserve(indices.size());
    estimates.reserve(indices.size());
    for (size_t i : indices) {
      frames.push_back(dataset->ReadFrame(i));
      estimates.push_back(ReconstructFrameObjects(frames.back(), networks, pipeline));
    }
    std::vector<FuseFrame> inputs;
    for (size_t f = 0; f < frames.size(); ++f) inputs.push_back({&frames[f], &estimates[f]});
    const FusedScene fused = FuseFrames(inputs, networks, FuseOptions(), pipeline.estimate.mesh);
    if (!warm || fused.objects.empty()) {  // the first scene warms up
      warm = true;
      continue;
    }
    per_object.push_back(1e3 * fused.seconds / static_cast<double>(fused.objects.size()));
    for (const FusedObject& o : fused.objects) views += o.NumUsedViews();
    objects += static_cast<int>(fused.objects.size());
  }
  if (per_object.empty()) throw std::runtime_error("bench fuse: no sequence gave a fused object");
  Report("fuse_object", per_object,
         {{"views_per_object", objects > 0 ? views / objects : 0.0},
          {"frames_per_scene", 10},
          {"goal_ms", 1000},
          {"torch_threads", TorchDefaultThreads()},
          {"note",
           "FuseFrames per fused object of a 10-frame sequence: association, RefineShapeToViews from 2 "
           "starts over every view (300 points and 300 free-space samples each), the views' check, "
           "the 48^3 mesh; the per-frame pipeline before it is not timed"}});
  std::filesystem::remove_all(dir);
}

namespace {

struct BenchFlags {
  std::string stage;
  int runs = 0;
  std::filesystem::path models = DefaultShapeModelsRoot();
  std::filesystem::path segmentation = DefaultSegmentationModelDir();
  std::filesystem::path classifier = DefaultClassifierModelDir();
  std::string instances = "given";
  LatentMeshOptions mesh;
};

// --runs, or the stage's default where it is 0.
int Runs(const BenchFlags& flags, int fallback) { return flags.runs > 0 ? flags.runs : fallback; }

// Finding the instances of BenchFrames' frames (5 objects each, depth only):
// candidates and the classifier per 640x480 frame.
void BenchInstances(const BenchFlags& flags) {
  const std::filesystem::path dir = std::filesystem::temp_directory_path() / "gcasp_bench_instances";
  const int runs = Runs(flags, 20);
  const auto dataset = BenchFrames(dir, runs + 1);
  const ObjectClassifier classifier = ObjectClassifier::Load(flags.classifier);
  std::vector<double> total, candidates, classify;
  int found = 0;
  for (size_t i = 0; i < dataset->NumFrames() && static_cast<int>(total.size()) < runs; ++i) {
    const FrameData data = dataset->ReadFrame(i);
    if (i == 0) FindInstances(data.frame, classifier, {});  // warm-up
    const auto start = std::chrono::steady_clock::now();
    const FoundInstances f = FindInstances(data.frame, classifier, {});
    total.push_back(std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count());
    candidates.push_back(f.candidates_ms);
    classify.push_back(f.classify_ms);
    found += static_cast<int>(f.instances.size());
  }
  Report("instances_frame", total,
         {{"width", 640},
          {"height", 480},
          {"objects_per_frame", 5},
          {"found_per_frame", static_cast<double>(found) / std::max<size_t>(total.size(), 1)},
          {"median_stage_ms", {{"candidates", Median(candidates)}, {"classify", Median(classify)}}},
          {"note", "FindInstances per frame: plane, candidates, the classifier on each"}});
  std::filesystem::remove_all(dir);
}

// NocsBoxIoU, legacy and exact, on one pair of boxes.
void BenchIou(const BenchFlags& flags, std::mt19937& rng) {
  const Eigen::Matrix4d a = RandomPose(rng), b = RandomPose(rng);
  const Eigen::Vector3d size(0.5, 0.6, 0.6);
  for (const auto& [name, mode] :
       {std::pair{"iou_legacy", IouMode::kLegacy}, std::pair{"iou_exact", IouMode::kExact}}) {
    constexpr int kPairs = 1000;
    Report(name,
           Time(Runs(flags, 21),
                [&] {
                  double sink = 0.0;
                  for (int i = 0; i < kPairs; ++i) sink += NocsBoxIoU(a, b, size, size, mode);
                  if (sink < 0) std::cerr << sink;
                }),
           {{"pairs_per_run", kPairs}});
  }
}

// ComputeMap on 100 random frames.
void BenchMap(const BenchFlags& flags, std::mt19937& rng) {
  const std::vector<EvalFrame> frames = RandomFrames(100, rng);
  Report("map", Time(Runs(flags, 5), [&] { ComputeMap(frames); }), {{"frames", 100}, {"objects_per_frame", 5}});
}

// ChamferDistance of two random clouds.
void BenchChamfer(const BenchFlags& flags, std::mt19937& rng) {
  std::normal_distribution<double> n(0.0, 0.1);
  Eigen::Matrix3Xd a(3, 1024), b(3, 1024);
  for (Eigen::Index i = 0; i < a.size(); ++i) a.data()[i] = n(rng), b.data()[i] = n(rng);
  Report("chamfer", Time(Runs(flags, 51), [&] { ChamferDistance(a, b); }), {{"points", 1024}});
}

// BackprojectDepth of a 640x480 depth image.
void BenchBackproject(const BenchFlags& flags, std::mt19937&) {
  const Intrinsics intrinsics = NocsRealIntrinsics();
  cv::Mat depth(intrinsics.height, intrinsics.width, CV_32F, cv::Scalar(0.8f));
  Report("backproject", Time(Runs(flags, 51), [&] { BackprojectDepth(depth, intrinsics); }),
         {{"pixels", intrinsics.width * intrinsics.height}});
}

// Draw + read-back of depth, ids, colour and normals at 640x480 (the scene
// is uploaded once, outside the timing).
void BenchRender(const BenchFlags& flags, std::mt19937&) {
  const Intrinsics intrinsics = NocsCameraIntrinsics();
  const std::vector<RenderObject> objects = RenderBenchObjects();
  int triangles = 0;
  for (const RenderObject& o : objects) triangles += o.mesh.NumFaces();
  Renderer renderer;
  renderer.SetScene(objects);
  RenderedImages last;
  const nlohmann::json extra = {{"width", intrinsics.width},
                                {"height", intrinsics.height},
                                {"objects", objects.size()},
                                {"triangles", triangles},
                                {"renderer", renderer.Describe()}};
  const std::vector<double> ms = Time(Runs(flags, 31), [&] { last = renderer.Render(intrinsics); });
  nlohmann::json with_coverage = extra;
  with_coverage["covered_pixels"] = cv::countNonZero(last.ids >= 0);
  with_coverage["outputs"] = "depth, ids, colour, normals";
  Report("render", ms, with_coverage);
  RenderOptions depth_only;
  depth_only.read_color = depth_only.read_normals = false;
  nlohmann::json depth_extra = extra;
  depth_extra["outputs"] = "depth, ids";
  Report("render_depth_ids", Time(Runs(flags, 31), [&] { renderer.Render(intrinsics, depth_only); }), depth_extra);
}

// SDF training samples (default counts: 2 x 65536 near, 32768 uniform) of
// the data engine's shape of seed 1 of each category.
void BenchSdf(const BenchFlags& flags, std::mt19937&) {
  const SdfSamplingOptions options;
  const int n = options.num_near_coarse + options.num_near_fine + options.num_uniform;
  for (const CategoryInfo& info : AllCategories()) {
    const CanonicalShape shape = MeshShape(GenerateShape(info.category, 1));
    const std::vector<double> ms = Time(Runs(flags, 5), [&] { SampleSdf(shape.mesh, options); });
    Report("sdf_sampling_" + std::string(info.name), ms,
           {{"samples", n}, {"faces", shape.mesh.NumFaces()}, {"samples_per_s", n / (Median(ms) / 1000.0)}});
  }
}

// Frames of 5 objects at 640x480, every output written (PNGs, JSON), in
// parallel as `gcasp synth scenes` runs; the shape pool is built outside
// the timing.
void BenchSynth(const BenchFlags& flags, std::mt19937&) {
  ShapeMeshOptions mesh;
  mesh.resolution = 160;
  const ShapePool pool = ShapePool::Generate(4, 900, mesh);
  SceneDatasetOptions options;
  options.output_dir = std::filesystem::temp_directory_path() / "gcasp_bench_synth";
  options.count = Runs(flags, 60);
  options.scene.min_objects = options.scene.max_objects = 5;
  options.scene.max_distractors = 0;
  // A dataset writes each shape's model.obj once; a first pass writes
  // them all, so that the timed passes measure frames.
  std::filesystem::remove_all(options.output_dir);
  {
    SceneDatasetOptions warm = options;
    warm.count = 120;
    warm.seed = 99;
    GenerateSceneDataset(pool, warm);
  }
  std::vector<double> seconds;
  for (int repeat = 0; repeat < 3; ++repeat) {
    for (const char* part : {"CAMERA", "Real", "gts"}) std::filesystem::remove_all(options.output_dir / part);
    options.seed = 100 + repeat;
    seconds.push_back(GenerateSceneDataset(pool, options).seconds);
  }
  std::filesystem::remove_all(options.output_dir);
  const double median_s = Median(seconds);
  Report("synth_scenes", {1000.0 * median_s / options.count},
         {{"frames", options.count},
          {"objects_per_frame", 5},
          {"width", 640},
          {"height", 480},
          {"frames_per_s", options.count / median_s},
          {"repeats", 3},
          {"note", "median_ms is wall time per frame with all cores (3 repeats); shape models written beforehand"}});
}

// The stages in the order `all` runs them; the first ones draw from one
// random stream in turn.
using BenchStage = void (*)(const BenchFlags&, std::mt19937&);
const std::vector<std::pair<std::string, BenchStage>>& BenchStages() {
  static const std::vector<std::pair<std::string, BenchStage>> stages = {
      {"iou", BenchIou},
      {"map", BenchMap},
      {"chamfer", BenchChamfer},
      {"backproject", BenchBackproject},
      {"render", BenchRender},
      {"sdf", BenchSdf},
      {"synth", BenchSynth},
      {"mesh", [](const BenchFlags& f, std::mt19937&) { BenchMesh(Runs(f, 21), f.models, f.mesh); }},
      {"estimate", [](const BenchFlags& f, std::mt19937&) { BenchEstimate(Runs(f, 31), f.models); }},
      {"segment", [](const BenchFlags& f, std::mt19937&) { BenchSegment(Runs(f, 21), f.segmentation); }},
      {"reconstruct",
       [](const BenchFlags& f, std::mt19937&) {
         BenchReconstruct(Runs(f, 10), f.models, f.segmentation, f.classifier, ParseInstanceSource(f.instances));
       }},
      {"instances", [](const BenchFlags& f, std::mt19937&) { BenchInstances(f); }},
      {"refine", [](const BenchFlags& f, std::mt19937&) { BenchRefine(Runs(f, 40), f.models, f.segmentation); }},
      {"fuse", [](const BenchFlags& f, std::mt19937&) { BenchFuse(Runs(f, 3), f.models, f.segmentation); }},
  };
  return stages;
}

}  // namespace

std::function<int()> RegisterBenchCommand(CLI::App& app) {
  auto flags = std::make_shared<BenchFlags>();
  std::vector<std::string> stages;
  for (const auto& [name, stage] : BenchStages()) stages.push_back(name);
  stages.push_back("all");
  app.add_option("stage", flags->stage, "Stage to time")->required()->check(CLI::IsMember(stages));
  app.add_option("--runs", flags->runs, "Timed runs (0 = the stage's default)");
  app.add_option("--models", flags->models, "Shape models root (mesh stage)")->capture_default_str();
  app.add_option("--segmentation", flags->segmentation, "Trained segmentation network (segment stage), if present")
      ->capture_default_str();
  app.add_option("--classifier", flags->classifier, "Object classifier (instances stage)")->capture_default_str();
  app.add_option("--instances", flags->instances, "reconstruct stage: given masks or found ones")
      ->check(CLI::IsMember({"given", "found"}))
      ->capture_default_str();
  app.add_option("--mesh-coarse", flags->mesh.coarse_factor, "Mesh stage: coarse grid step")->capture_default_str();
  app.add_option("--mesh-band", flags->mesh.band_scale, "Mesh stage: band scale")->capture_default_str();
  app.add_option("--mesh-refinement", flags->mesh.refinement,
                 "Mesh stage: levels (every point the bands leave at the last level) or track (follow the surface)")
      ->transform(CLI::CheckedTransformer(std::map<std::string, SdfGridRefinement>{
          {"levels", SdfGridRefinement::kLevels}, {"track", SdfGridRefinement::kLevelsTrackingSurface}}))
      ->default_str("track");
  app.add_option("--mesh-finest-band", flags->mesh.finest_band_scale,
                 "Mesh stage, --mesh-refinement levels: last level's band scale (-1: the band scale; 0: sign changes)")
      ->capture_default_str();
  app.add_option("--mesh-sphere-margin", flags->mesh.sphere_margin, "Mesh stage: sphere margin")->capture_default_str();
  return [flags]() {
    std::mt19937 rng(7);
    for (const auto& [name, stage] : BenchStages()) {
      if (flags->stage == "all" || flags->stage == name) stage(*flags, rng);
    }
    return 0;
  };
}

}  // namespace gcasp
