// gcasp instances: finding and naming the objects of frames without masks.
//   examples: the candidates of frames with ground truth, labelled (training data)
//   train:    trains the object classifier on them
//   eval:     recall, category accuracy and false objects on frames with ground truth
#include <algorithm>
#include <cstdio>
#include <iostream>
#include <opencv2/imgproc.hpp>

#include "commands.h"
#include "gcasp/core/file_util.h"
#include "gcasp/core/format.h"
#include "gcasp/core/logging.h"
#include "gcasp/core/resources.h"
#include "gcasp/detect/classifier_training.h"
#include "gcasp/detect/find_instances.h"
#include "gcasp/io/dataset.h"
#include "gcasp/qa/instance_pictures.h"

namespace gcasp {
namespace {

Subcommand AddExamples(CLI::App& app) {
  struct Flags {
    ClassifierExampleOptions options;
    std::string data;
    std::filesystem::path out;
    std::string data_command;
  };
  auto f = std::make_shared<Flags>();
  CLI::App* sub = app.add_subcommand("examples", "Candidates of frames with ground truth, labelled, for training");
  sub->add_option("--data", f->data, "Dataset with instance masks and categories (synthetic frames)")->required();
  sub->add_option("--out", f->out, "Examples file to write (safetensors)")->required();
  sub->add_option("--max-frames", f->options.max_frames, "Frames (0: all)")->capture_default_str();
  sub->add_option("--points", f->options.points_per_example, "Points kept per candidate")->capture_default_str();
  sub->add_option("--seed", f->options.seed, "Seed of the points' draw and the cuts")->capture_default_str();
  sub->add_option("--cut-share", f->options.cut_share,
                  "Share of candidates that also give a copy cut at an image row or column")
      ->capture_default_str();
  sub->add_option("--union-share", f->options.union_share,
                  "Share of neighbouring candidate pairs that also give their union")
      ->capture_default_str();
  sub->add_option("--colour-split", f->options.colour_split_edge,
                  "Also the candidates of a second segmentation at colour edges of this strength (0: none)")
      ->capture_default_str();
  sub->add_option("--data-command", f->data_command, "The command that made the frames (for manifests)");
  return {sub, [f] {
            ClassifierExampleOptions options = f->options;
            options.data_command = f->data_command.empty() ? CommandLine() : f->data_command + " && " + CommandLine();
            const auto dataset = OpenDataset(f->data, {.read_coord = false, .read_imperfect_mask = false});
            const ClassifierExamples examples = MakeClassifierExamples(*dataset, options);
            WriteClassifierExamples(f->out, examples);
            std::array<int, kNumClasses> count{};
            for (const ClassifierExample& e : examples.examples) ++count[static_cast<size_t>(e.label)];
            std::cout << examples.examples.size() << " examples written to " << f->out.string() << ":";
            for (int c = 0; c < kNumClasses; ++c)
              std::cout << " " << ClassName(c) << " " << count[static_cast<size_t>(c)];
            std::cout << "\n";
            return 0;
          }};
}

Subcommand AddTrain(CLI::App& app) {
  struct Flags {
    ClassifierTrainingOptions options;
    std::filesystem::path out = "outputs/classify/model";
    std::string notes;
  };
  auto f = std::make_shared<Flags>();
  ClassifierTrainingOptions& o = f->options;
  o.checkpoint_path = "outputs/train/classifier.ckpt";
  CLI::App* sub = app.add_subcommand("train", "Train the object classifier (resumable: the same command continues)");
  sub->add_option("--examples", o.examples_path, "Training examples (gcasp instances examples)")->required();
  sub->add_option("--held-out", o.held_out_path, "Held-out examples, measured after every epoch");
  sub->add_option("--out", f->out, "Model folder to write")->capture_default_str();
  sub->add_option("--epochs", o.epochs, "Passes over the examples")->capture_default_str();
  sub->add_option("--batch", o.batch, "Examples per step")->capture_default_str();
  sub->add_option("--lr", o.learning_rate, "Adam's learning rate at the start")->capture_default_str();
  sub->add_option("--width", o.architecture.width, "Base width of the network")->capture_default_str();
  sub->add_option("--points", o.architecture.num_points, "Points per candidate")->capture_default_str();
  sub->add_option("--border-input", o.architecture.border_input,
                  "The network sees the share of a candidate's outline on the image border")
      ->capture_default_str();
  sub->add_option("--seed", o.seed, "Seed")->capture_default_str();
  sub->add_option("--drop-up", o.drop_up_share, "Share of examples trained without the plane's normal")
      ->capture_default_str();
  sub->add_option("--threads", o.threads, "libtorch threads (0: its default)")->capture_default_str();
  sub->add_option("--checkpoint", o.checkpoint_path, "Checkpoint file (resumed when present)")->capture_default_str();
  sub->add_option("--max-minutes-this-run", o.max_minutes_this_run, "Stop after this long (0: no limit)")
      ->capture_default_str();
  sub->add_option("--log", o.log_path, "Training curve (JSON lines, appended)");
  sub->add_option("--notes", f->notes, "Notes for the manifest");
  return {sub, [f] {
            const ClassifierTrainingResult r = TrainObjectClassifier(
                f->options, [](int epoch, int64_t step, int64_t total, double loss, const ClassifierMetrics* held_out) {
                  LOG(INFO) << "epoch " << epoch << " step " << step << "/" << total << " loss " << loss
                            << (held_out ? " held-out accuracy " + std::to_string(held_out->accuracy) : "");
                });
            if (!r.finished) {
              std::cout << "stopped at step " << r.steps_done << "; run the same command to resume\n";
              return 0;
            }
            ClassifierProvenance p;
            p.training_command = CommandLine();
            p.data_command = r.data_command;
            p.seed = f->options.seed;
            p.epochs = r.epochs_done;
            p.steps = r.steps_done;
            p.training_seconds = r.seconds;
            p.temperature = r.model.provenance().temperature;
            p.notes = f->notes;
            p.metrics = {{"accuracy", r.held_out.accuracy},
                         {"nll", r.held_out.nll},
                         {"calibration_error", r.held_out.calibration_error},
                         {"examples", r.held_out.num_examples}};
            for (int c = 0; c < kNumClasses; ++c)
              p.metrics.emplace_back("recall_" + ClassName(c), r.held_out.recall[static_cast<size_t>(c)]);
            r.model.Save(f->out, p);
            std::cout << ClassifierMetricsJson(r.held_out, 2) << "\nwrote " << f->out.string() << "\n";
            return 0;
          }};
}

Subcommand AddEval(CLI::App& app) {
  struct Flags {
    std::filesystem::path model = DefaultClassifierModelDir();
    std::string data;
    std::filesystem::path examples;
    InstanceFindingOptions options;
    bool candidates_only = false;
    bool list_missed = false;
  };
  auto f = std::make_shared<Flags>();
  CLI::App* sub =
      app.add_subcommand("eval", "Instance finding on frames with ground truth, or the classifier on examples");
  sub->add_option("--model", f->model, "Object classifier folder")->capture_default_str();
  sub->add_option("--data", f->data, "Dataset with ground-truth masks: recall, category accuracy, false objects");
  sub->add_option("--examples", f->examples, "Or: examples file: the classifier's accuracy and calibration");
  sub->add_option("--max-frames", f->options.max_frames, "Frames (0: all)")->capture_default_str();
  sub->add_flag("--candidates-only", f->candidates_only,
                "No classifier: every candidate taken, named by the object it covers (the candidates' own recall)");
  sub->add_flag("--list-missed", f->list_missed, "Print every missed object: frame, instance, category, why");
  sub->add_option("--seam-angle", f->options.find.candidates.seam_angle_deg, "Candidates: seam angle (0: no seams)")
      ->capture_default_str();
  sub->add_option("--colour-split", f->options.find.colour_split_edge,
                  "Second segmentation at colour edges of this chromaticity change (0: none)")
      ->capture_default_str();
  sub->add_option("--min-joined-border", f->options.find.candidates.min_joined_border,
                  "Candidates: joined links that keep two pieces one")
      ->capture_default_str();
  sub->add_option("--min-joined-share", f->options.find.candidates.min_joined_share,
                  "Candidates: share of joined links that keeps two pieces one")
      ->capture_default_str();
  sub->add_option("--max-border-share", f->options.find.candidates.max_border_share, "Candidates: border share")
      ->capture_default_str();
  sub->add_option("--max-extent", f->options.find.candidates.max_extent_m, "Candidates: largest extent (m)")
      ->capture_default_str();
  sub->add_option("--plane-region-share", f->options.find.candidates.plane_region_share,
                  "Candidates: regions of the plane in its visible extent (share of the largest)")
      ->capture_default_str();
  sub->add_option("--max-off-plane", f->options.find.candidates.max_off_plane_m,
                  "Candidates: how far beyond the plane's visible extent (m)")
      ->capture_default_str();
  sub->add_option("--max-base-height", f->options.find.candidates.max_base_height_m,
                  "Candidates: height of the lowest points above the plane (m)")
      ->capture_default_str();
  sub->add_option("--min-height", f->options.find.candidates.min_height_m, "Candidates: height above the plane (m)")
      ->capture_default_str();
  sub->add_option("--min-iou", f->options.min_iou, "Matching: mask IoU")->capture_default_str();
  sub->add_option("--min-score", f->options.find.min_score, "Category probability an instance needs")
      ->capture_default_str();
  sub->add_option("--join-by-class", f->options.find.join_by_class,
                  "Join neighbouring candidates the classifier takes together")
      ->capture_default_str();
  sub->add_option("--min-join-border", f->options.find.min_join_border_px,
                  "Pixels along which two candidates must neighbour to be joined")
      ->capture_default_str();
  return {
      sub, [f] {
        std::optional<ObjectClassifier> classifier;
        if (!f->candidates_only) classifier = ObjectClassifier::Load(f->model);
        if (!f->examples.empty()) {
          if (!classifier) throw CLI::ValidationError("--examples", "needs a classifier, not --candidates-only");
          std::printf(
              "%s\n",
              ClassifierMetricsJson(EvaluateClassifier(*classifier, ReadClassifierExamples(f->examples)), 2).c_str());
          return 0;
        }
        if (f->data.empty()) throw CLI::ValidationError("--data", "give --data DIR or --examples FILE");
        const auto dataset = OpenDataset(f->data, {.read_coord = false, .read_imperfect_mask = false});
        const InstanceFindingSummary s =
            EvaluateInstanceFinding(*dataset, classifier ? &*classifier : nullptr, f->options);
        std::string by_category;
        for (const CategoryInfo& info : AllCategories()) {
          const size_t c = static_cast<size_t>(Id(info.category) - 1);
          if (s.objects_by_category[c] == 0) continue;
          char entry[64];
          std::snprintf(entry, sizeof(entry), "%s\"%s\": %.4f", by_category.empty() ? "" : ", ",
                        std::string(info.name).c_str(),
                        static_cast<double>(s.recalled_by_category[c]) / s.objects_by_category[c]);
          by_category += entry;
        }
        std::string missed;
        for (int r = 0; r < kNumMissReasons; ++r) {
          missed += std::string(r ? ", " : "") + "\"" + Name(static_cast<MissReason>(r)) +
                    "\": " + std::to_string(s.missed_by_reason[static_cast<size_t>(r)]);
        }
        std::printf(
            "{\"frames\": %d, \"objects\": %d, \"recall\": %.4f, \"found\": %d, \"matched\": %d, "
            "\"category_accuracy\": %.4f, \"false_objects\": %d, \"false_per_frame\": %.3f, "
            "\"frames_without_plane\": %d, \"candidates_ms\": %.1f, \"classify_ms\": %.1f,\n"
            " \"recall_by_category\": {%s},\n"
            " \"missed\": {%s}}\n",
            s.num_frames, s.num_objects, s.recall(), s.num_found, s.num_matched, s.category_accuracy(), s.num_false,
            s.false_per_frame(), s.num_without_plane, s.candidates_ms, s.classify_ms, by_category.c_str(),
            missed.c_str());
        if (f->list_missed) {
          for (const MissedObject& m : s.missed) {
            std::printf("missed: %s instance %d (%s, %d px): %s\n", m.frame.c_str(), m.instance_id,
                        std::string(Name(m.category)).c_str(), m.visible_pixels, Name(m.reason));
          }
        }
        return 0;
      }};
}

Subcommand AddShow(CLI::App& app) {
  struct Flags {
    std::filesystem::path model = DefaultClassifierModelDir();
    std::string data;
    std::filesystem::path out;
    int max_frames = 20;
    FindInstancesOptions options;
    bool candidates_only = false;
  };
  auto f = std::make_shared<Flags>();
  CLI::App* sub = app.add_subcommand("show", "Picture what is found in each frame (<out>/<frame>_instances.png)");
  sub->add_option("--model", f->model, "Object classifier folder")->capture_default_str();
  sub->add_option("--data", f->data, "Dataset or capture folder")->required();
  sub->add_option("--out", f->out, "Folder for the pictures")->required();
  sub->add_option("--max-frames", f->max_frames, "Frames (0: all)")->capture_default_str();
  sub->add_flag("--candidates-only", f->candidates_only, "No classifier: candidates named by the true masks");
  sub->add_option("--min-score", f->options.min_score, "Category probability an instance needs")->capture_default_str();
  sub->add_option("--join-by-class", f->options.join_by_class,
                  "Join neighbouring candidates the classifier takes together")
      ->capture_default_str();
  sub->add_option("--colour-split", f->options.colour_split_edge,
                  "Second segmentation at colour edges of this chromaticity change (0: none)")
      ->capture_default_str();
  return {sub, [f] {
            std::optional<ObjectClassifier> classifier;
            if (!f->candidates_only) classifier = ObjectClassifier::Load(f->model);
            const auto dataset = OpenDataset(f->data, {.read_coord = false, .read_imperfect_mask = false});
            size_t n = dataset->NumFrames();
            if (f->max_frames > 0) n = std::min(n, static_cast<size_t>(f->max_frames));
            for (size_t i = 0; i < n; ++i) {
              const FrameData data = dataset->ReadFrame(i);
              const FoundInstances found = classifier ? FindInstances(data.frame, *classifier, f->options)
                                                      : NameCandidatesByTruth(data.frame, f->options.candidates, 0.5);
              const cv::Mat picture = FoundInstancesPicture(data.frame, found, &data.frame);
              std::string name = data.frame.name;
              std::replace(name.begin(), name.end(), '/', '_');
              cv::Mat bgr;
              cv::cvtColor(picture, bgr, cv::COLOR_RGB2BGR);
              WriteImageAtomically(f->out / (name + "_instances.png"), bgr);
              std::cout << data.frame.name << ": " << found.instances.size() << " found, " << found.rejected.size()
                        << " rejected";
              if (found.plane) {
                std::cout << " (plane: normal " << FormatVector(found.plane->normal_in_camera, 3) << ", camera "
                          << found.plane->offset_m << " m above it)\n";
              } else {
                std::cout << " (no plane: " << found.plane_reason << ")\n";
              }
            }
            return 0;
          }};
}

}  // namespace

std::function<int()> RegisterInstancesCommand(CLI::App& app) {
  app.require_subcommand(1);
  const std::vector<Subcommand> subcommands = {AddExamples(app), AddTrain(app), AddEval(app), AddShow(app)};
  return [subcommands] { return RunChosen(subcommands); };
}

}  // namespace gcasp
