// gcasp train shape: trains the generative shape model of one category.
// gcasp train segment: trains the segmentation network (all categories).
#include <sstream>

#include "commands.h"
#include "gcasp/core/category.h"
#include "gcasp/core/logging.h"
#include "gcasp/core/resources.h"
#include "gcasp/segment/segment_training.h"
#include "gcasp/shape/shape_training.h"

namespace gcasp {
namespace {

struct TrainShapeFlags {
  ShapeTrainingOptions options;
  std::string category = "bottle";
  std::filesystem::path out;
  std::string data_command;
  std::string notes;
};

int RunTrainShape(const TrainShapeFlags& flags) {
  ShapeTrainingOptions options = flags.options;
  options.category = ParseCategory(flags.category);
  const std::filesystem::path out = flags.out.empty() ? DefaultShapeModelsRoot() / flags.category : flags.out;
  if (options.checkpoint_path.empty()) {
    options.checkpoint_path = std::filesystem::path("outputs/train") / ("shape_" + flags.category + ".ckpt");
  }
  const auto result = TrainShapeModel(options, [](const ShapeTrainingEpoch& e, int total) {
    LOG(INFO) << "epoch " << e.epoch << "/" << total << "  fine " << e.fine_loss << "  coarse " << e.coarse_loss
              << "  center " << e.center_loss << "  kl " << e.kl << "  (" << e.seconds << " s)";
  });
  ShapeModelProvenance provenance;
  provenance.training_command = CommandLine();
  provenance.data_command = flags.data_command;
  provenance.seed = options.seed;
  provenance.epochs = result.epochs_done;
  provenance.training_seconds = result.seconds;
  if (!result.epochs.empty()) {
    const auto& last = result.epochs.back();
    provenance.final_losses = {
        {"fine", last.fine_loss}, {"coarse", last.coarse_loss}, {"center", last.center_loss}, {"kl", last.kl}};
  }
  std::ostringstream notes;
  notes << flags.notes;
  if (!result.finished)
    notes << (notes.tellp() > 0 ? "; " : "") << "unfinished: " << result.epochs_done << " of " << options.epochs
          << " epochs (resume with the same command)";
  provenance.notes = notes.str();
  result.model.Save(out, provenance);
  LOG(INFO) << "shape model " << (result.finished ? "" : "(unfinished) ") << "written to " << out.string() << ": "
            << result.epochs_done << "/" << options.epochs << " epochs, " << result.seconds << " s in total, "
            << result.fine_points_per_second << " g_f points/s this run";
  return 0;
}

struct TrainSegmentFlags {
  SegmentTrainingOptions options;
  std::string kind = "pointnet";
  std::string axes = "view";
  std::filesystem::path out = DefaultSegmentationModelDir();
  std::vector<std::string> categories;
  std::string notes;
};

int RunTrainSegment(const TrainSegmentFlags& flags) {
  SegmentTrainingOptions options = flags.options;
  options.architecture.kind = ParseSegmentationKind(flags.kind);
  options.architecture.axes = ParseCloudAxes(flags.axes);
  for (const std::string& name : flags.categories) options.categories.push_back(ParseCategory(name));
  if (options.checkpoint_path.empty()) {
    options.checkpoint_path = std::filesystem::path("outputs/train") / ("segment_" + flags.kind + ".ckpt");
  }
  const auto result = TrainSegmentationModel(options, [](const SegmentTrainingProgress& p) {
    LOG(INFO) << "step " << p.step << "/" << p.total_steps << " (epoch " << p.epoch << ")  loss " << p.loss << "  ("
              << p.seconds << " s)"
              << (p.has_metrics ? "  held-out accuracy " + std::to_string(p.held_out.accuracy) : std::string());
  });
  SegmentationProvenance provenance;
  provenance.training_command = CommandLine();
  provenance.data_command = result.data_command;
  provenance.seed = options.seed;
  provenance.epochs = result.epochs_done;
  provenance.steps = result.steps_done;
  provenance.training_seconds = result.seconds;
  provenance.shape_models_sha256 = result.shape_models_sha256;
  provenance.categories = result.categories;
  if (result.held_out.num_objects > 0) {
    provenance.metrics = {{"objects", result.held_out.num_objects},
                          {"accuracy", result.held_out.accuracy},
                          {"dust_precision", result.held_out.dust_precision},
                          {"dust_recall", result.held_out.dust_recall}};
    for (const auto& [category, accuracy] : result.held_out.accuracy_per_category) {
      provenance.metrics.emplace_back("accuracy_" + std::string(Name(category)), accuracy);
    }
  }
  std::ostringstream notes;
  notes << flags.notes;
  if (result.initial_model) {
    // A warm restart: the manifest counts the whole chain.
    const SegmentationProvenance& i = *result.initial_model;
    provenance.training_command = i.training_command + " && " + provenance.training_command;
    provenance.epochs += i.epochs;
    provenance.steps += i.steps;
    provenance.training_seconds += i.training_seconds;
    notes << (notes.tellp() > 0 ? "; " : "") << "warm restart from the network of weights sha256 " << i.weights_sha256
          << " (" << i.epochs << " epochs, " << i.steps << " steps, " << i.training_seconds
          << " s, on the examples of: " << i.data_command << "); this run " << result.epochs_done << " epochs, "
          << result.steps_done << " steps, " << result.seconds << " s";
  }
  if (!result.finished) {
    notes << (notes.tellp() > 0 ? "; " : "") << "unfinished: step " << result.steps_done
          << " (resume with the same command)";
  }
  provenance.notes = notes.str();
  result.model.Save(flags.out, provenance);
  LOG(INFO) << "segmentation model " << (result.finished ? "" : "(unfinished) ") << "written to " << flags.out.string()
            << ": " << result.steps_done << " steps, " << result.seconds << " s in total, "
            << result.examples_per_second << " examples/s this run; held-out accuracy " << result.held_out.accuracy;
  return 0;
}

void AddTrainSegmentFlags(CLI::App& segment, TrainSegmentFlags& flags) {
  SegmentTrainingOptions& o = flags.options;
  segment.add_option("--examples", o.examples_path, "Training examples (gcasp segment examples)")->required();
  segment.add_option("--more-examples", o.more_examples_paths, "More examples files, appended to --examples'");
  segment.add_option("--held-out", o.held_out_path, "Held-out examples, measured after every epoch");
  segment.add_option("--init", o.initial_model, "Start from this network folder's weights (a warm restart)");
  segment.add_option("--held-out-max", o.held_out_max, "Held-out examples measured")->capture_default_str();
  segment.add_option("--out", flags.out, "Model folder")->capture_default_str();
  segment.add_option("--checkpoint", o.checkpoint_path,
                     "Checkpoint, resumed if present (default outputs/train/segment_<arch>.ckpt)");
  segment.add_option("--arch", flags.kind, "pointnet or edgeconv")->capture_default_str();
  segment.add_option("--width", o.architecture.width, "Base width")->capture_default_str();
  segment
      .add_option("--axes", flags.axes,
                  "Cloud axes: view (along the camera ray) or gravity (up from each object's support plane)")
      ->capture_default_str();
  segment
      .add_option("--assumed-up-share", o.assumed_up_share,
                  "Gravity axes: share of examples trained with the camera's up instead of their plane's")
      ->capture_default_str();
  segment.add_option("--points", o.architecture.num_points, "Points per object")->capture_default_str();
  segment.add_option("--neighbours", o.architecture.neighbours, "edgeconv: neighbours per point")
      ->capture_default_str();
  segment.add_option("--epochs", o.epochs, "Epochs")->capture_default_str();
  segment.add_option("--batch", o.batch, "Examples per step")->capture_default_str();
  segment.add_option("--lr", o.learning_rate, "Initial learning rate")->capture_default_str();
  segment.add_option("--center-shift", o.center_shift, "Augmentation: centre shift (cloud units)")
      ->capture_default_str();
  segment.add_option("--scale-jitter", o.scale_jitter, "Augmentation: scale jitter")->capture_default_str();
  segment.add_option("--point-jitter", o.point_jitter, "Augmentation: point jitter (cloud units)")
      ->capture_default_str();
  segment.add_option("--seed", o.seed, "Seed")->capture_default_str();
  segment.add_option("--threads", o.threads, "libtorch threads (0: its default)")->capture_default_str();
  segment.add_option("--checkpoint-minutes", o.checkpoint_minutes, "Minutes between checkpoints")
      ->capture_default_str();
  segment.add_option("--max-minutes-this-run", o.max_minutes_this_run, "Stop after this long (0: none); resume later")
      ->capture_default_str();
  segment.add_option("--log", o.log_path, "Training curve (JSON lines, appended)");
  segment.add_option("--categories", flags.categories, "Train on these categories only (default: all six)");
  segment.add_option("--notes", flags.notes, "Free text for the manifest");
}

}  // namespace

std::function<int()> RegisterTrainCommand(CLI::App& app) {
  app.require_subcommand(1);
  auto flags = std::make_shared<TrainShapeFlags>();
  CLI::App* shape = app.add_subcommand("shape", "Train the DualSDF-style shape model (g_f, g_c) of one category");
  ShapeTrainingOptions& o = flags->options;
  shape->add_option("--category", flags->category, "Category name")->required();
  shape->add_option("--library", o.library_dir, "Shape library (gcasp synth shapes --out)")->required();
  shape->add_option("--out", flags->out, "Model folder (default assets/models/shape/<category>)");
  shape->add_option("--checkpoint", o.checkpoint_path,
                    "Checkpoint, resumed if present (default outputs/train/shape_<category>.ckpt)");
  shape->add_option("--max-shapes", o.max_shapes, "Train on the shapes with the smallest seeds (0: all)")
      ->capture_default_str();
  shape->add_option("--epochs", o.epochs, "Epochs")->capture_default_str();
  shape
      ->add_option("--max-epochs-this-run", o.max_epochs_this_run,
                   "Stop after this many epochs (0: none); resume later")
      ->capture_default_str();
  shape->add_option("--checkpoint-every", o.checkpoint_every_epochs, "Epochs between checkpoints")
      ->capture_default_str();
  shape->add_option("--batch", o.shapes_per_batch, "Shapes per step")->capture_default_str();
  shape->add_option("--fine-points", o.fine_points_per_shape, "g_f samples per shape and step")->capture_default_str();
  shape->add_option("--coarse-points", o.coarse_points_per_shape, "g_c samples per shape and step")
      ->capture_default_str();
  shape->add_option("--lr", o.network_learning_rate, "Networks' learning rate")->capture_default_str();
  shape->add_option("--latent-lr", o.latent_learning_rate, "Latents' learning rate")->capture_default_str();
  shape->add_option("--kl-weight", o.kl_weight, "KL weight")->capture_default_str();
  shape->add_option("--spheres", o.architecture.num_spheres, "N_c: 64, 128, 256 or 512")->capture_default_str();
  shape->add_option("--latent-dim", o.architecture.latent_dim, "Latent dimension")->capture_default_str();
  shape->add_option("--fine-depth", o.architecture.fine_depth, "g_f hidden layers")->capture_default_str();
  shape->add_option("--fine-width", o.architecture.fine_width, "g_f width")->capture_default_str();
  shape->add_option("--coarse-depth", o.architecture.coarse_depth, "g_c hidden layers")->capture_default_str();
  shape->add_option("--coarse-width", o.architecture.coarse_width, "g_c width")->capture_default_str();
  shape->add_option("--seed", o.seed, "Seed")->capture_default_str();
  shape->add_option("--data-command", flags->data_command, "The command that made the library (for the manifest)");
  shape->add_option("--notes", flags->notes, "Free text for the manifest (machine, ...)");
  auto segment_flags = std::make_shared<TrainSegmentFlags>();
  CLI::App* segment = app.add_subcommand("segment", "Train the part segmentation network (all six categories)");
  AddTrainSegmentFlags(*segment, *segment_flags);
  return [flags, shape, segment_flags, segment]() -> int {
    if (shape->parsed()) return RunTrainShape(*flags);
    if (segment->parsed()) return RunTrainSegment(*segment_flags);
    return 1;
  };
}

}  // namespace gcasp
