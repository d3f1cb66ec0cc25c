// `gcasp render`: renders every frame of a dataset with its objects (ground
// truth or predictions) and
// writes exports, pictures and agreement numbers (gcasp/qa/render_qa.h).
#include <iostream>
#include <string>

#include "commands.h"
#include "flag_names.h"
#include "gcasp/core/logging.h"
#include "gcasp/io/dataset.h"
#include "gcasp/qa/render_qa.h"

namespace gcasp {

std::function<int()> RegisterRenderCommand(CLI::App& app) {
  struct Flags {
    std::string data;
    RenderQaOptions options;
    double residual_range_cm = 5.0;
    bool no_glb = false, no_ply = false, no_images = false, no_boxes = false;
  };
  auto flags = std::make_shared<Flags>();
  app.add_option("--data", flags->data, "Dataset folder: NOCS layout (meshes from its obj_models/) or capture folder")
      ->required()
      ->check(CLI::ExistingDirectory);
  app.add_option("--objects", flags->options.objects,
                 "Objects to render: gt (the dataset's ground truth) or a predictions file (PRED.json of gcasp "
                 "estimate, predictions.json of gcasp reconstruct; drawn as boxes)")
      ->capture_default_str();
  app.add_option("--out", flags->options.output_dir, "Output folder: <out>/<frame>/... and <out>/summary.json")
      ->capture_default_str();
  app.add_option("--max-frames", flags->options.max_frames, "Render at most this many frames (0 = all)")
      ->capture_default_str();
  app.add_option("--residual-range-cm", flags->residual_range_cm,
                 "Depth residual colour scale: saturates at +- this many cm")
      ->capture_default_str();
  app.add_flag("--no-glb", flags->no_glb, "Do not write scene.glb");
  app.add_flag("--no-ply", flags->no_ply, "Do not write scene.ply and objects/*.ply");
  app.add_flag("--no-images", flags->no_images, "Do not write overlay.png and depth_residual.png");
  app.add_flag("--no-boxes", flags->no_boxes, "Leave out objects whose mesh is not found (default: draw their box)");
  const FlagNames names = {{"RenderQaOptions::output_dir", "--out"},
                           {"RenderQaOptions.objects", "--objects"},
                           {"RenderQaOptions::max_frames", "--max-frames"},
                           {"ResidualMapOptions::range_m", "--residual-range-cm"}};
  return SayingFlagErrors(names, [flags]() {
    RenderQaOptions& options = flags->options;
    options.write_glb = !flags->no_glb;
    options.write_ply = !flags->no_ply;
    options.write_images = !flags->no_images;
    options.box_when_mesh_missing = !flags->no_boxes;
    options.residual.range_m = flags->residual_range_cm / 100.0;
    options.Check();
    const auto dataset = OpenDataset(flags->data);
    LOG(INFO) << dataset->Describe();
    const RenderQaSummary summary = RenderDataset(*dataset, flags->data, options);
    auto number = [](const std::optional<double>& v, double factor, const char* unit) {
      if (!v) return std::string("n/a");
      char text[32];
      std::snprintf(text, sizeof(text), "%.3g%s", factor * *v, unit);
      return std::string(text);
    };
    for (const FrameRenderResult& frame : summary.frames) {
      if (!frame.ok) {
        std::cout << frame.name << ": FAILED: " << frame.error << "\n";
        continue;
      }
      std::cout << frame.name << ": " << frame.objects.size() << " objects, depth MAE "
                << number(frame.frame.depth_mae_m, 1000.0, " mm") << ", within 1/2/5 cm "
                << number(frame.frame.within_1cm, 100.0, "%") << "/" << number(frame.frame.within_2cm, 100.0, "%")
                << "/" << number(frame.frame.within_5cm, 100.0, "%") << ", silhouette IoU "
                << number(frame.frame.silhouette_iou, 1.0, "") << "\n";
      for (const ObjectRenderResult& o : frame.objects) {
        std::cout << "  " << o.name << ": depth MAE " << number(o.agreement.depth_mae_m, 1000.0, " mm")
                  << ", within 1 cm " << number(o.agreement.within_1cm, 100.0, "%") << ", IoU "
                  << number(o.agreement.silhouette_iou, 1.0, "") << "  [" << o.mesh_source << "]\n";
      }
      for (const std::string& problem : frame.problems) std::cout << "  problem: " << problem << "\n";
    }
    std::cout << summary.frames.size() << " frames (" << summary.num_failed_frames << " failed), "
              << summary.num_objects << " objects; results under " << options.output_dir.string() << "\n";
    if (summary.frames.empty() || summary.num_failed_frames == static_cast<int>(summary.frames.size())) {
      return kExitNothingRan;
    }
    return summary.num_failed_frames > 0 ? kExitSomeFailed : kExitAllDone;
  });
}

}  // namespace gcasp
