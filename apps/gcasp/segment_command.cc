// gcasp segment: the segmentation network's data and measurements.
//   examples: labelled objects of a dataset with ground truth (training data)
//   eval:     a trained network's accuracy on examples
//   show:     its labels drawn on a dataset's frames
//   curves:   training curves from training logs
#include <cstdio>

#include "commands.h"
#include "gcasp/core/file_util.h"
#include "gcasp/core/logging.h"
#include "gcasp/core/resources.h"
#include "gcasp/io/dataset.h"
#include "gcasp/pipeline/segment_examples.h"
#include "gcasp/qa/segmentation_pictures.h"
#include "gcasp/segment/segment_training.h"

namespace gcasp {
namespace {

Subcommand AddExamples(CLI::App& app) {
  struct Flags {
    SegmentExampleOptions options;
    std::filesystem::path out;
    std::string data_command;
  };
  auto f = std::make_shared<Flags>();
  CLI::App* sub = app.add_subcommand("examples", "Label the objects of a dataset with ground truth for training");
  DatasetEstimateOptions& d = f->options.dataset;
  d.observe.max_points_per_object = 2048;
  sub->add_option("--data", d.data_dir, "NOCS-layout dataset root with ground truth")->required();
  sub->add_option("--out", f->out, "Examples file to write")->required();
  sub->add_option("--models", d.models_root, "Shape models root")->capture_default_str();
  sub->add_option("--max-frames", d.max_frames, "Frames (0: all)")->capture_default_str();
  sub->add_option("--max-points", d.observe.max_points_per_object, "Points kept per object (0: all)")
      ->capture_default_str();
  sub->add_option("--yaw-steps", f->options.yaw_steps, "Label sets per object (turns about y)")->capture_default_str();
  sub->add_option("--oracle-cache", d.oracle_cache, "z* cache for shapes that are not training shapes");
  sub->add_flag("--training-shapes-only", d.training_shapes_only,
                "Leave out objects whose shapes the shape models were not trained on (no z* fits)");
  sub->add_option("--data-command", f->data_command, "The command that made the frames (for manifests)");
  sub->add_option("--seed", d.seed, "Seed of the point subsets")->capture_default_str();
  return {sub, [f] {
            const SegmentExampleResult result = MakeSegmentExamples(f->options);
            SegmentExamples out = result.examples;
            out.data_command = f->data_command.empty() ? CommandLine() : f->data_command + " && " + CommandLine();
            WriteSegmentExamples(f->out, out);
            for (const std::string& p : result.problems) LOG(WARNING) << p;
            LOG(INFO) << out.examples.size() << " examples written to " << f->out.string() << " ("
                      << result.problems.size() << " problems)";
            return 0;
          }};
}

Subcommand AddEval(CLI::App& app) {
  struct Flags {
    std::filesystem::path model = DefaultSegmentationModelDir();
    std::filesystem::path examples;
    std::filesystem::path json;
    int max_examples = 0;
  };
  auto f = std::make_shared<Flags>();
  CLI::App* sub = app.add_subcommand("eval", "Per-point accuracy and dust precision/recall of a trained network");
  sub->add_option("--model", f->model, "Segmentation model folder")->capture_default_str();
  sub->add_option("--examples", f->examples, "Examples file (gcasp segment examples)")->required();
  sub->add_option("--max-examples", f->max_examples, "The first N examples (0: all)")->capture_default_str();
  sub->add_option("--json", f->json, "Also write the metrics here");
  return {sub, [f] {
            const SegmentationModel model = SegmentationModel::Load(f->model);
            const SegmentationMetrics metrics =
                EvaluateSegmentation(model, ReadSegmentExamples(f->examples), f->max_examples);
            const std::string json = SegmentationMetricsJson(metrics, 2);
            if (!f->json.empty()) WriteTextAtomically(f->json, json + "\n");
            std::printf("%s\n", json.c_str());
            return 0;
          }};
}

Subcommand AddShow(CLI::App& app) {
  struct Flags {
    std::filesystem::path model = DefaultSegmentationModelDir();
    std::filesystem::path data, out;
    size_t max_frames = 0;
  };
  auto f = std::make_shared<Flags>();
  CLI::App* sub = app.add_subcommand("show", "Draw the network's labels on the points of a dataset's frames");
  sub->add_option("--model", f->model, "Segmentation model folder")->capture_default_str();
  sub->add_option("--data", f->data, "Dataset (NOCS layout or capture folder)")->required();
  sub->add_option("--out", f->out, "Folder for <frame>_labels.png")->required();
  sub->add_option("--max-frames", f->max_frames, "Frames (0: all)")->capture_default_str();
  return {sub, [f] {
            const size_t drawn = WriteSegmentationPictures(*OpenDataset(f->data), SegmentationModel::Load(f->model),
                                                           f->out, f->max_frames);
            LOG(INFO) << drawn << " frames drawn in " << f->out.string();
            return 0;
          }};
}

Subcommand AddCurves(CLI::App& app) {
  struct Flags {
    std::vector<std::string> logs;
    std::filesystem::path out;
  };
  auto f = std::make_shared<Flags>();
  CLI::App* sub = app.add_subcommand("curves", "Plot training curves (loss, held-out accuracy) against wall time");
  sub->add_option("--log", f->logs, "NAME=LOG.jsonl (gcasp train segment --log), repeatable")->required();
  sub->add_option("--out", f->out, "PNG to write")->required();
  return {sub, [f] {
            std::vector<TrainingCurve> all;
            for (const std::string& spec : f->logs) {
              const size_t eq = spec.find('=');
              if (eq == std::string::npos) throw std::invalid_argument("--log: expected NAME=FILE, got '" + spec + "'");
              all.push_back(ReadTrainingCurve(spec.substr(eq + 1), spec.substr(0, eq)));
            }
            WriteImageAtomically(f->out, PlotTrainingCurves(all));
            return 0;
          }};
}

}  // namespace

std::function<int()> RegisterSegmentCommand(CLI::App& app) {
  app.require_subcommand(1);
  const std::vector<Subcommand> subcommands = {AddExamples(app), AddEval(app), AddShow(app), AddCurves(app)};
  return [subcommands] { return RunChosen(subcommands); };
}

}  // namespace gcasp
