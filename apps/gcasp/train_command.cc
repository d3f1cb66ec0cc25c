// gcasp train shape: trains the generative shape model of one category.
#include <sstream>

#include "commands.h"
#include "gcasp/core/category.h"
#include "gcasp/core/logging.h"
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
  const std::filesystem::path out =
      flags.out.empty() ? std::filesystem::path("assets/models/shape") / flags.category : flags.out;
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
    provenance.final_losses = {{"fine", last.fine_loss}, {"coarse", last.coarse_loss},
                               {"center", last.center_loss}, {"kl", last.kl}};
  }
  std::ostringstream notes;
  notes << flags.notes;
  if (!result.finished) notes << (flags.notes.empty() ? "" : "; ") << "unfinished: " << result.epochs_done << " of "
                              << options.epochs << " epochs (resume with the same command)";
  provenance.notes = notes.str();
  result.model.Save(out, provenance);
  LOG(INFO) << "shape model " << (result.finished ? "" : "(unfinished) ") << "written to " << out.string() << ": "
            << result.epochs_done << "/" << options.epochs << " epochs, " << result.seconds << " s in total, "
            << result.fine_points_per_second << " g_f points/s this run";
  return 0;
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
  shape->add_option("--max-epochs-this-run", o.max_epochs_this_run, "Stop after this many epochs (0: none); resume later")
      ->capture_default_str();
  shape->add_option("--checkpoint-every", o.checkpoint_every_epochs, "Epochs between checkpoints")->capture_default_str();
  shape->add_option("--batch", o.shapes_per_batch, "Shapes per step")->capture_default_str();
  shape->add_option("--fine-points", o.fine_points_per_shape, "g_f samples per shape and step")->capture_default_str();
  shape->add_option("--coarse-points", o.coarse_points_per_shape, "g_c samples per shape and step")->capture_default_str();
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
  return [flags, shape]() -> int {
    if (shape->parsed()) return RunTrainShape(*flags);
    return 1;
  };
}

}  // namespace gcasp
