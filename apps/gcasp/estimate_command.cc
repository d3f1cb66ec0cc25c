// gcasp estimate: shape, pose and size of every object of a dataset.
#include "commands.h"
#include "flag_names.h"
#include "gcasp/core/file_util.h"
#include "gcasp/core/logging.h"
#include "gcasp/eval/eval_input.h"
#include "gcasp/pipeline/estimate_dataset.h"

namespace gcasp {

std::function<int()> RegisterEstimateCommand(CLI::App& app) {
  struct Flags {
    DatasetEstimateOptions options;
    std::string labels = "network";
    std::string refine = "joint";  // what the measurements say (docs/method.md, "Refinement")
    std::string instances = "auto";
    std::filesystem::path out;
    bool no_imperfect = false;
    bool no_mesh = false;
  };
  auto flags = std::make_shared<Flags>();
  DatasetEstimateOptions& o = flags->options;
  app.add_option("--data", o.data_dir, "NOCS-layout dataset root")->required();
  app.add_option("--labels", flags->labels,
                 "Primitive labels: network (the segmentation network), oracle (synthetic frames with ground truth)")
      ->check(CLI::IsMember({"network", "oracle"}))
      ->capture_default_str();
  app.add_option("--refine", flags->refine,
                 "Refine each estimate against the depth: none, pose (the mesh's pose) or joint (shape z and pose)")
      ->check(CLI::IsMember({"none", "pose", "joint"}))
      ->capture_default_str();
  app.add_option("--segmentation", o.segmentation_model, "Segmentation network folder")->capture_default_str();
  app.add_option("--instances", flags->instances,
                 "Objects observed through: given (the frames' masks), found (found in the depth; each ground-truth "
                 "object through the found mask that covers it, found ones that cover none as false objects), "
                 "auto (found on frames without masks)")
      ->check(CLI::IsMember({"given", "found", "auto"}))
      ->capture_default_str();
  app.add_option("--classifier", o.classifier_model, "Object classifier folder (--instances found)")
      ->capture_default_str();
  app.add_option("--min-class-score", o.find.min_score, "Category probability a found instance needs")
      ->capture_default_str();
  app.add_option("--colour-split", o.find.colour_split_edge,
                 "Finding: a second segmentation at colour edges of this chromaticity change (0: none)")
      ->capture_default_str();
  app.add_option("--min-confidence", o.estimate.primitives.min_confidence,
                 "Drop labels of lower confidence (network labels)")
      ->capture_default_str();
  app.add_option("--outlier-radius", o.estimate.primitives.outlier_radius_relative,
                 "Leave out a label's points this far from its median (share of the object's extent; 0: off)")
      ->capture_default_str();
  app.add_option("--out", flags->out, "Predictions for gcasp eval (PRED.json; per-object records in PRED.objects.json)")
      ->required();
  app.add_option("--models", o.models_root, "Shape models root")->capture_default_str();
  app.add_option("--flip", o.oracle.flip_fraction, "Share of labels flipped to another primitive")
      ->capture_default_str();
  app.add_option("--dust", o.oracle.dust_fraction, "Share of object points labelled dust")->capture_default_str();
  app.add_option("--descriptors", o.estimate.shape.num_descriptors, "Atomic descriptors (10..1e6)")
      ->capture_default_str();
  app.add_option("--iterations", o.estimate.shape.iterations, "Shape optimisation steps")->capture_default_str();
  app.add_option("--lr", o.estimate.shape.learning_rate, "Shape optimisation learning rate")->capture_default_str();
  app.add_option("--descriptor-ransac", o.estimate.shape.ransac_hypotheses,
                 "RANSAC over descriptor subsets: hypotheses (0: off)")
      ->capture_default_str();
  app.add_option("--oracle-cache", o.oracle_cache, "z* cache file, read and updated (default: none)");
  app.add_option("--max-frames", o.max_frames, "Frames (0: all)")->capture_default_str();
  app.add_option("--max-points", o.observe.max_points_per_object, "Points per object (0: all)")->capture_default_str();
  app.add_flag("--exact-masks", flags->no_imperfect, "Use the exact masks instead of the imperfect ones");
  app.add_flag("--no-shape-metrics", flags->no_mesh, "Skip the per-object chamfer distances");
  app.add_flag("--try-upright", o.starts.upright,
               "Joint refinement: also start from the estimate set upright on its support plane");
  app.add_flag("--try-lying", o.starts.lying, "Joint refinement: also start from the estimate laid on its side");
  app.add_flag("--try-half-turn", o.starts.half_turn,
               "Joint refinement: also start from the estimate turned by 180 degrees about its up axis "
               "(camera, laptop, mug)");
  app.add_option("--seed", o.seed, "Seed")->capture_default_str();
  const FlagNames names = {{"DatasetEstimateOptions.max_frames", "--max-frames"},
                           {"DatasetEstimateOptions.data_dir", "--data"},
                           {"DatasetEstimateOptions.instances", "--instances"},
                           {"FindInstancesOptions.min_score", "--min-class-score"},
                           {"FindInstancesOptions.colour_split_edge", "--colour-split"},
                           {"ObserveOptions.max_points_per_object", "--max-points"},
                           {"PrimitiveOptions.min_confidence", "--min-confidence"},
                           {"PrimitiveOptions.outlier_radius_relative", "--outlier-radius"},
                           {"DescriptorShapeOptions.num_descriptors", "--descriptors"},
                           {"DescriptorShapeOptions.iterations", "--iterations"},
                           {"DescriptorShapeOptions.learning_rate", "--lr"},
                           {"DescriptorShapeOptions.ransac_hypotheses", "--descriptor-ransac"},
                           {"OracleLabelOptions.flip_fraction", "--flip"},
                           {"OracleLabelOptions.dust_fraction", "--dust"}};
  return SayingFlagErrors(names, [flags]() -> int {
    DatasetEstimateOptions options = flags->options;
    options.observe.use_imperfect_masks = !flags->no_imperfect;
    options.measure_shape = !flags->no_mesh;
    options.labels = flags->labels == "network" ? LabelSource::kNetwork : LabelSource::kOracle;
    options.refine = ParseRefineMode(flags->refine);
    options.instances = ParseInstanceSource(flags->instances);
    const DatasetEstimateResult result = EstimateDataset(options);
    WriteEvalFrames(flags->out, result.frames);
    std::filesystem::path records = flags->out;
    records.replace_extension(".objects.json");
    WriteTextAtomically(records, ObjectRecordsJson(result));
    const EstimateTimings timings = SummarizeEstimates(result.objects);
    LOG(INFO) << "estimated " << timings.num_estimated << " of " << result.objects.size() << " objects in "
              << result.frames.size() << " frames (median " << timings.median_ms << " ms shape + pose per object); "
              << result.problems.size() << " problems; wrote " << flags->out.string() << " and " << records.string();
    return 0;
  });
}

}  // namespace gcasp
