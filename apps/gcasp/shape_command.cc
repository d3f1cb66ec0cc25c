// gcasp shape report: measures a trained shape model and draws it.
#include "commands.h"
#include "gcasp/core/category.h"
#include "gcasp/core/logging.h"
#include "gcasp/core/resources.h"
#include "gcasp/qa/shape_report.h"

namespace gcasp {

std::function<int()> RegisterShapeCommand(CLI::App& app) {
  app.require_subcommand(1);
  struct Flags {
    ShapeReportOptions options;
    std::string category;
    std::filesystem::path models = DefaultShapeModelsRoot();
  };
  auto flags = std::make_shared<Flags>();
  ShapeReportOptions& o = flags->options;
  o.real_data_dir = "../shared/data";
  CLI::App* report = app.add_subcommand(
      "report", "Chamfer distances (training, held-out, real objects, mean shape), sphere consistency, pictures");
  report->add_option("--category", flags->category, "Category (model <models>/<category>)")->required();
  report->add_option("--models", flags->models, "Shape models root")->capture_default_str();
  report->add_option("--library", o.library_dir, "The training shape library")->required();
  report->add_option("--held-out", o.held_out_dir, "A library of shapes not used in training");
  report->add_option("--data", o.real_data_dir, "Real data (nocs/obj_models, ycb); skipped when absent")
      ->capture_default_str();
  report->add_option("--out", o.output_dir, "Output folder (report.json, sheet.png, spheres.png)")->required();
  report->add_option("--training", o.num_training, "Training shapes reconstructed")->capture_default_str();
  report->add_option("--held-out-count", o.num_held_out, "Held-out shapes fitted")->capture_default_str();
  report->add_option("--resolution", o.eval.mesh.resolution, "Mesh grid resolution")->capture_default_str();
  report->add_option("--fit-iterations", o.eval.fit.iterations, "Latent fitting steps")->capture_default_str();
  report->add_option("--fit-lr", o.eval.fit.learning_rate, "Latent fitting learning rate")->capture_default_str();
  report->add_option("--fit-points", o.eval.fit.points_per_iteration, "Latent fitting samples per step")
      ->capture_default_str();
  return [flags, report]() -> int {
    if (!report->parsed()) return 1;
    ShapeReportOptions options = flags->options;
    options.model_dir = ShapeModelDir(flags->models, ParseCategory(flags->category));
    const ShapeReport result = RunShapeReport(options);
    auto mean = [](const std::vector<ShapeReconstruction>& v) {
      double sum = 0;
      int n = 0;
      for (const auto& r : v) {
        if (r.error.empty()) sum += r.chamfer * 1e3, ++n;
      }
      return n ? sum / n : 0.0;
    };
    LOG(INFO) << flags->category << ": CD x1e3 training " << mean(result.training) << " (" << result.training.size()
              << "), held-out " << mean(result.held_out) << " (" << result.held_out.size()
              << "), mean shape vs held-out " << mean(result.mean_vs_held_out) << ", real " << mean(result.real) << " ("
              << result.real.size() << "); spheres: median spread " << result.consistency.median_spread << ", identity "
              << result.consistency.identity_share << "; written to " << options.output_dir.string();
    return 0;
  };
}

}  // namespace gcasp
