// gcasp segment: the segmentation network's data and measurements.
//   examples: labelled objects of a dataset with ground truth (training data)
//   eval:     a trained network's accuracy on examples
//   show:     its labels drawn on a dataset's frames
//   curves:   training curves from training logs
#include <algorithm>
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

std::function<int()> RegisterSegmentCommand(CLI::App& app) {
  app.require_subcommand(1);
  struct ExampleFlags {
    SegmentExampleOptions options;
    std::filesystem::path out;
    std::string data_command;
  };
  auto ef = std::make_shared<ExampleFlags>();
  CLI::App* examples = app.add_subcommand("examples", "Label the objects of a dataset with ground truth for training");
  DatasetEstimateOptions& d = ef->options.dataset;
  d.observe.max_points_per_object = 2048;
  examples->add_option("--data", d.data_dir, "NOCS-layout dataset root with ground truth")->required();
  examples->add_option("--out", ef->out, "Examples file to write")->required();
  examples->add_option("--models", d.models_root, "Shape models root")->capture_default_str();
  examples->add_option("--max-frames", d.max_frames, "Frames (0: all)")->capture_default_str();
  examples->add_option("--max-points", d.observe.max_points_per_object, "Points kept per object (0: all)")
      ->capture_default_str();
  examples->add_option("--yaw-steps", ef->options.yaw_steps, "Label sets per object (turns about y)")
      ->capture_default_str();
  examples->add_option("--oracle-cache", d.oracle_cache, "z* cache for shapes that are not training shapes");
  examples->add_flag("--training-shapes-only", d.training_shapes_only,
                     "Leave out objects whose shapes the shape models were not trained on (no z* fits)");
  examples->add_option("--data-command", ef->data_command, "The command that made the frames (for manifests)");
  examples->add_option("--seed", d.seed, "Seed of the point subsets")->capture_default_str();

  struct EvalFlags {
    std::filesystem::path model = DefaultSegmentationModelDir();
    std::filesystem::path examples;
    std::filesystem::path json;
    int max_examples = 0;
  };
  auto vf = std::make_shared<EvalFlags>();
  CLI::App* eval = app.add_subcommand("eval", "Per-point accuracy and dust precision/recall of a trained network");
  eval->add_option("--model", vf->model, "Segmentation model folder")->capture_default_str();
  eval->add_option("--examples", vf->examples, "Examples file (gcasp segment examples)")->required();
  eval->add_option("--max-examples", vf->max_examples, "The first N examples (0: all)")->capture_default_str();
  eval->add_option("--json", vf->json, "Also write the metrics here");

  struct ShowFlags {
    std::filesystem::path model = DefaultSegmentationModelDir();
    std::filesystem::path data, out;
    int max_frames = 0;
  };
  auto sf = std::make_shared<ShowFlags>();
  CLI::App* show = app.add_subcommand("show", "Draw the network's labels on the points of a dataset's frames");
  show->add_option("--model", sf->model, "Segmentation model folder")->capture_default_str();
  show->add_option("--data", sf->data, "Dataset (NOCS layout or capture folder)")->required();
  show->add_option("--out", sf->out, "Folder for <frame>_labels.png")->required();
  show->add_option("--max-frames", sf->max_frames, "Frames (0: all)")->capture_default_str();

  struct CurveFlags {
    std::vector<std::string> logs;
    std::filesystem::path out;
  };
  auto cf = std::make_shared<CurveFlags>();
  CLI::App* curves = app.add_subcommand("curves", "Plot training curves (loss, held-out accuracy) against wall time");
  curves->add_option("--log", cf->logs, "NAME=LOG.jsonl (gcasp train segment --log), repeatable")->required();
  curves->add_option("--out", cf->out, "PNG to write")->required();

  return [=]() -> int {
    if (show->parsed()) {
      const SegmentationModel model = SegmentationModel::Load(sf->model);
      const auto dataset = OpenDataset(sf->data);
      const size_t n =
          sf->max_frames > 0 ? std::min<size_t>(sf->max_frames, dataset->NumFrames()) : dataset->NumFrames();
      for (size_t f = 0; f < n; ++f) {
        try {
          std::string name = dataset->FrameName(f);
          std::replace(name.begin(), name.end(), '/', '_');
          WriteImageAtomically(sf->out / (name + "_labels.png"), DrawFrameSegmentation(dataset->ReadFrame(f), model));
        } catch (const std::exception& e) {
          LOG(ERROR) << e.what();
        }
      }
      LOG(INFO) << n << " frames drawn in " << sf->out.string();
      return 0;
    }
    if (curves->parsed()) {
      std::vector<TrainingCurve> all;
      for (const std::string& spec : cf->logs) {
        const size_t eq = spec.find('=');
        if (eq == std::string::npos) throw std::invalid_argument("--log: expected NAME=FILE, got '" + spec + "'");
        all.push_back(ReadTrainingCurve(spec.substr(eq + 1), spec.substr(0, eq)));
      }
      WriteImageAtomically(cf->out, PlotTrainingCurves(all));
      return 0;
    }
    if (examples->parsed()) {
      const SegmentExampleResult result = MakeSegmentExamples(ef->options);
      SegmentExamples out = result.examples;
      out.data_command = ef->data_command.empty() ? CommandLine() : ef->data_command + " && " + CommandLine();
      WriteSegmentExamples(ef->out, out);
      for (const std::string& p : result.problems) LOG(WARNING) << p;
      LOG(INFO) << out.examples.size() << " examples written to " << ef->out.string() << " (" << result.problems.size()
                << " problems)";
      return 0;
    }
    const SegmentationModel model = SegmentationModel::Load(vf->model);
    const SegmentationMetrics metrics =
        EvaluateSegmentation(model, ReadSegmentExamples(vf->examples), vf->max_examples);
    const std::string json = SegmentationMetricsJson(metrics, 2);
    if (!vf->json.empty()) WriteTextAtomically(vf->json, json + "\n");
    std::printf("%s\n", json.c_str());
    return 0;
  };
}

}  // namespace gcasp
