// `gcasp reconstruct` (the whole job per frame, pipeline/reconstruct.h) and
// `gcasp report` (summary, predictions and index.html from the per-frame
// results, pipeline/reconstruct_report.h).
#include <iostream>
#include <limits>
#include <sstream>
#include <string>

#include "commands.h"
#include "flag_names.h"
#include "gcasp/core/logging.h"
#include "gcasp/io/dataset.h"
#include "gcasp/io/detections.h"
#include "gcasp/pipeline/fuse.h"
#include "gcasp/pipeline/reconstruct.h"
#include "gcasp/pipeline/reconstruct_report.h"
#include "gcasp/shape/shape_mesh.h"

namespace gcasp {
namespace {

// "K/N" with 0 <= K < N.
Shard ParseShard(const std::string& text) {
  Shard shard;
  char slash = 0;
  std::istringstream in(text);
  if (!(in >> shard.index >> slash >> shard.count) || slash != '/' || !in.eof() || shard.count < 1 || shard.index < 0 ||
      shard.index >= shard.count) {
    throw CLI::ValidationError("--shard", "'" + text + "' is not K/N with 0 <= K < N (e.g. 0/4)");
  }
  return shard;
}

// The dataset, its masks replaced by a detector's when `detections` names a
// file; `category_map` holds FROM=CLASS pairs.
std::unique_ptr<Dataset> OpenWithDetections(const std::string& data, DetectionOptions detections,
                                            const std::vector<std::string>& category_map) {
  std::unique_ptr<Dataset> dataset = OpenDataset(data, {.read_coord = false});
  if (detections.path.empty()) return dataset;
  for (const std::string& pair : category_map) {
    const size_t eq = pair.find('=');
    if (eq == std::string::npos || eq == 0) {
      throw CLI::ValidationError("--category-map", "'" + pair + "' is not FROM=CLASS");
    }
    detections.category_map[pair.substr(0, eq)] = pair.substr(eq + 1);
  }
  return std::make_unique<DetectionDataset>(std::move(dataset), Detections::Load(detections));
}

void PrintReport(const ReconstructionReport& report, const std::filesystem::path& out) {
  std::cout << report.num_frames << " frames (" << report.num_failed_frames << " failed), " << report.num_objects
            << " objects, " << report.num_no_answer << " without an answer";
  if (report.median_ms.count("total")) std::cout << "; median " << report.median_ms.at("total") << " ms per frame";
  std::cout << "\n";
  for (const std::string& f : report.failures) std::cout << "  " << f << "\n";
  for (const std::string& w : report.warnings) std::cout << "note: " << w << "\n";
  std::cout << "wrote " << (out / "summary.json").string() << ", " << (out / "predictions.json").string() << ", "
            << (out / "index.html").string() << "\n";
}

// The flags of `gcasp reconstruct` before they become ReconstructOptions.
struct ReconstructFlags {
  std::string data, shard, refine = "joint", labels = "network", instances = "auto";
  DetectionOptions detections;
  std::vector<std::string> category_map;
  ReconstructOptions options;
  double residual_range_cm = 5.0;
  bool no_glb = false, no_ply = false, no_images = false, no_report = false;
  bool fuse = false;
  std::string camera_poses = "auto";
  FuseOptions fusion;
};

void AddReconstructFlags(CLI::App& app, ReconstructFlags& flags) {
  ReconstructOptions& o = flags.options;
  app.add_option("--data", flags.data, "Dataset folder: NOCS layout or capture folder (capture.json)")
      ->required()
      ->check(CLI::ExistingDirectory);
  app.add_option("--out", o.output_dir,
                 "Output folder: <out>/<frame>/..., summary.json, "
                 "predictions.json, index.html")
      ->required();
  app.add_option("--detections", flags.detections.path,
                 "Instance masks from a detector: COCO-format results JSON "
                 "(replaces the dataset's masks)")
      ->check(CLI::ExistingFile);
  app.add_option("--category-map", flags.category_map,
                 "Detector category -> NOCS class, e.g. 44=bottle cup=mug "
                 "(default: the detector's names)");
  app.add_option("--min-score", flags.detections.min_score, "Detections scoring lower are left out")
      ->check(CLI::Range(0.0, 1.0))
      ->capture_default_str();
  app.add_option("--instances", flags.instances,
                 "Where the objects come from: given (masks or --detections), found (in the depth, named by "
                 "the object classifier), or auto (found where a frame has no masks)")
      ->check(CLI::IsMember({"given", "found", "auto"}))
      ->capture_default_str();
  app.add_option("--classifier", o.classifier_model, "Object classifier folder (--instances found)")
      ->capture_default_str();
  app.add_option("--min-class-score", o.find.min_score,
                 "Found candidates need this category probability to become objects")
      ->capture_default_str();
  app.add_option("--colour-split", o.find.colour_split_edge,
                 "Finding: a second segmentation at colour edges of this chromaticity change (0: none)")
      ->capture_default_str();
  app.add_option("--shard", flags.shard,
                 "Only frames K, K+N, ... (K/N); default: "
                 "SLURM_ARRAY_TASK_ID/SLURM_ARRAY_TASK_COUNT when set");
  app.add_flag("--force", o.force, "Redo frames whose result exists for the same settings");
  app.add_option("--models", o.models_root, "Shape models root")->capture_default_str();
  app.add_option("--segmentation", o.segmentation_model, "Segmentation network folder")->capture_default_str();
  app.add_option("--max-frames", o.max_frames, "Frames of the shard (0: all)")
      ->check(CLI::Range(0, std::numeric_limits<int>::max()))
      ->capture_default_str();
  app.add_option("--max-points", o.pipeline.observe.max_points_per_object, "Points per object (0: all)")
      ->capture_default_str();
  app.add_option("--min-confidence", o.pipeline.estimate.primitives.min_confidence, "Drop labels of lower confidence")
      ->capture_default_str();
  app.add_option("--labels", flags.labels,
                 "Primitive labels: network, or oracle (synthetic frames with ground truth and meshes)")
      ->check(CLI::IsMember({"network", "oracle"}))
      ->capture_default_str();
  app.add_option("--oracle-cache", o.oracle_cache, "Oracle labels: z* cache file, read and updated");
  app.add_option("--refine", flags.refine,
                 "Refine each estimate against the depth: none, pose (the mesh's pose) or joint (shape z and pose)")
      ->check(CLI::IsMember({"none", "pose", "joint"}))
      ->capture_default_str();
  app.add_flag("--try-upright", o.pipeline.starts.upright,
               "Joint refinement: also start from the estimate set upright on its support plane");
  app.add_flag("--try-lying", o.pipeline.starts.lying,
               "Joint refinement: also start from the estimate laid on its side");
  app.add_flag("--try-half-turn", o.pipeline.starts.half_turn,
               "Joint refinement: also start from the estimate turned by 180 degrees about its up axis "
               "(camera, laptop, mug)");
  app.add_option("--mesh-resolution", o.pipeline.estimate.mesh.resolution, "Grid points per side of g_f's mesh")
      ->check(CLI::Range(LatentMeshOptions::kMinResolution, LatentMeshOptions::kMaxResolution))
      ->capture_default_str();
  app.add_option("--seed", o.pipeline.seed, "Seed of the points' draw")->capture_default_str();
  app.add_option("--residual-range-cm", flags.residual_range_cm, "Depth residual colour scale (+- cm)")
      ->capture_default_str();
  app.add_flag("--no-glb", flags.no_glb, "Do not write scene.glb");
  app.add_flag("--no-ply", flags.no_ply, "Do not write scene.ply and objects/*.ply");
  app.add_flag("--no-images", flags.no_images, "Do not write overlay.png and depth_residual.png");
  app.add_flag("--fuse", flags.fuse,
               "Also fuse each capture's (each NOCS scene folder's) frames into one scene under OUT/fused/");
  app.add_option("--fuse-min-views", flags.fusion.min_views, "--fuse: objects seen in fewer frames are left out")
      ->capture_default_str();
  app.add_option("--camera-poses", flags.camera_poses,
                 "--fuse: the frames' camera poses: given (capture.json's world_from_camera), estimated (tracked "
                 "corners and ICP on the depth), or auto (given where every frame has one)")
      ->capture_default_str();
  app.add_flag("--no-report", flags.no_report,
               "Do not rebuild summary.json, predictions.json and index.html "
               "(gcasp report does)");
}

// The flags of the options the library's checks name (flag_names.h).
const FlagNames kReconstructFlagNames = {
    {"ReconstructOptions.output_dir", "--out"},
    {"ReconstructOptions.max_frames", "--max-frames"},
    {"ReconstructOptions.shard.count", "--shard N"},
    {"ReconstructOptions.shard.index", "--shard K"},
    {"ReconstructOptions.shard", "--shard"},
    {"ReconstructOptions.data_dir", "--data"},
    {"ReconstructOptions: oracle labels", "--labels oracle"},
    {"LatentMeshOptions.resolution", "--mesh-resolution"},
    {"ObserveOptions.max_points_per_object", "--max-points"},
    {"PrimitiveOptions.min_confidence", "--min-confidence"},
    {"DetectionOptions.min_score", "--min-score"},
    {"DetectionOptions.category_map", "--category-map"},
    {"DetectionOptions.path", "--detections"},
    {"FindInstancesOptions.min_score", "--min-class-score"},
    {"FindInstancesOptions.colour_split_edge", "--colour-split"},
    {"ResidualMapOptions::range_m", "--residual-range-cm"},
    {"FramePipelineOptions.refine", "--refine"},
    {"FuseOptions.min_views", "--fuse-min-views"},
};

void PrintRunSummary(const ReconstructRunSummary& run, const Shard& shard) {
  std::cout << "shard " << shard.index << "/" << shard.count << ": " << run.num_frames << " frames: " << run.num_done
            << " reconstructed, " << run.num_skipped << " done before, " << run.num_failed << " failed; "
            << run.num_estimated << " of " << run.num_objects << " objects estimated";
  if (run.num_locked > 0) std::cout << "; " << run.num_locked << " left to another process that holds them";
  std::cout << "\n";
}

// The exit status of a run (flag_names.h): 128 + the signal that stopped
// it; else all done, some failed, or nothing could be done.
int RunExitStatus(const ReconstructRunSummary& run) {
  if (run.stop_signal != 0) {
    std::cerr << "gcasp reconstruct: interrupted after " << run.num_handled() << " of " << run.num_frames
              << " frames; rerun the same command to resume\n";
    return 128 + run.stop_signal;
  }
  if (run.num_failed == 0) return run.num_frames > 0 ? kExitAllDone : kExitNothingRan;
  return run.num_failed < run.num_frames ? kExitSomeFailed : kExitNothingRan;
}

// --fuse: every capture's frames fused into one scene (pipeline/fuse.h);
// false when a scene folder could not be fused.
bool RunFusion(const Dataset& dataset, const ReconstructOptions& options, const FuseOptions& fusion) {
  if (options.shard.count > 1) {
    std::cout << "--fuse: skipped in a shard (fusion needs all of a capture's frames; run it without --shard)\n";
    return true;
  }
  const FuseRunSummary fused = FuseCaptures(dataset, options, fusion);
  std::cout << "fused " << fused.num_scenes << " scene(s) (" << fused.num_failed << " failed): " << fused.num_objects
            << " objects from " << fused.num_frames << " frames -> " << (options.output_dir / "fused").string() << "\n";
  return fused.num_failed == 0;
}

int RunReconstruct(const ReconstructFlags& flags) {
  ReconstructOptions options = flags.options;
  options.pipeline.refine = ParseRefineMode(flags.refine);
  options.labels = flags.labels == "oracle" ? LabelSource::kOracle : LabelSource::kNetwork;
  options.instances = ParseInstanceSource(flags.instances);
  options.data_dir = flags.data;
  if (!flags.shard.empty()) {
    options.shard = ParseShard(flags.shard);
  } else if (const auto slurm = ShardFromSlurmEnvironment()) {
    options.shard = *slurm;
  }
  options.render.write_glb = !flags.no_glb;
  options.render.write_ply = !flags.no_ply;
  options.render.write_images = !flags.no_images;
  options.render.residual.range_m = flags.residual_range_cm / 100.0;
  options.Check();
  FuseOptions fusion = flags.fusion;
  fusion.camera_poses = ParseCameraPoseSource(flags.camera_poses);
  fusion.Check();
  const std::unique_ptr<Dataset> dataset = OpenWithDetections(flags.data, flags.detections, flags.category_map);
  LOG(INFO) << dataset->Describe() << "; shard " << options.shard.index << "/" << options.shard.count;
  StopBetweenFramesOnSignals();
  const ReconstructRunSummary run = Reconstruct(*dataset, options);
  PrintRunSummary(run, options.shard);
  if (const auto* with_detections = dynamic_cast<const DetectionDataset*>(dataset.get())) {
    const std::string hint = with_detections->detections().SkippedCategoriesHint();
    if (!hint.empty()) std::cout << "detections left out: " << hint << "\n";
  }
  // The fusion before the report, which shows the fused scenes too.
  const bool fusion_failed = flags.fuse && run.stop_signal == 0 && !RunFusion(*dataset, options, fusion);
  if (flags.no_report || options.shard.count > 1 || run.num_locked > 0 || run.stop_signal != 0) {
    std::cout << "run `gcasp report " << options.output_dir.string()
              << "` for summary.json, predictions.json and index.html\n";
  } else {
    PrintReport(WriteReconstructionReport(options.output_dir), options.output_dir);
  }
  if (fusion_failed && run.num_failed == 0) return kExitSomeFailed;
  return RunExitStatus(run);
}

}  // namespace

std::function<int()> RegisterReconstructCommand(CLI::App& app) {
  auto flags = std::make_shared<ReconstructFlags>();
  AddReconstructFlags(app, *flags);
  return SayingFlagErrors(kReconstructFlagNames, [flags] { return RunReconstruct(*flags); });
}

std::function<int()> RegisterReportCommand(CLI::App& app) {
  struct Flags {
    std::filesystem::path out;
    ReconstructionReportOptions options;
    bool no_html = false;
  };
  auto flags = std::make_shared<Flags>();
  app.add_option("out", flags->out, "Output folder of gcasp reconstruct (one or more shards)")
      ->required()
      ->check(CLI::ExistingDirectory);
  app.add_option("--title", flags->options.title, "Page title (default: the folder's name)");
  app.add_flag("--no-html", flags->no_html, "Only summary.json and predictions.json");
  return [flags]() -> int {
    ReconstructionReportOptions options = flags->options;
    options.write_html = !flags->no_html;
    const ReconstructionReport report = WriteReconstructionReport(flags->out, options);
    PrintReport(report, flags->out);
    if (report.num_frames == 0 || report.num_failed_frames == report.num_frames) return kExitNothingRan;
    return report.num_failed_frames > 0 ? kExitSomeFailed : kExitAllDone;
  };
}

}  // namespace gcasp
