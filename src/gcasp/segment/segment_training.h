// Training the segmentation network on examples from segment_examples.h,
// and measuring it.
//
// Each step draws `batch` examples (an epoch's order is a function of the
// seed and the epoch), `num_points` points of each (a fresh draw every
// time), puts them in their cloud frame and perturbs it as gCasp does: the
// centre shifted (Gaussian, center_shift cloud units), the scale jittered
// (uniform, +-scale_jitter) and every point jittered (Gaussian,
// point_jitter). Loss: the mean cross-entropy of the points' N_c + 1
// classes; for an example symmetric about y, the smallest over its label
// sets (segment_examples.h). Adam with a cosine decay of the learning rate
// from learning_rate to learning_rate * final_learning_rate_factor.
#pragma once

#include <cstdint>
#include <filesystem>
#include <functional>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include "gcasp/core/category.h"
#include "gcasp/segment/segment_examples.h"
#include "gcasp/segment/segmentation_model.h"

namespace gcasp {

struct SegmentTrainingOptions {
  // Training examples (pipeline/segment_examples.h writes them).
  std::filesystem::path examples_path;
  // More examples files, appended to examples_path's; each must have its
  // yaw steps, primitives and shape models.
  std::vector<std::filesystem::path> more_examples_paths;
  // Held-out examples, measured after every epoch; empty: none. Read at the
  // first epoch end at which the file exists, so that they may still be in
  // the making when training starts.
  std::filesystem::path held_out_path;
  // At most this many held-out examples are measured (the first ones); >= 1.
  int held_out_max = 600;
  // num_primitives is taken from the examples.
  SegmentationArchitecture architecture;
  // Passes over the training examples; >= 1.
  int epochs = 20;
  // Examples per step; >= 2 (batch norm needs more than one).
  int batch = 16;
  // Adam's learning rate at the start and the share of it left at the end;
  // > 0 and in (0, 1].
  double learning_rate = 2e-3;
  double final_learning_rate_factor = 0.05;
  // Augmentations, cloud units (see above); >= 0.
  double center_shift = 0.05;
  double scale_jitter = 0.1;
  double point_jitter = 0.01;
  // Gravity axes: the share of examples given AssumedUpInCamera() instead
  // of their plane's normal, as at inference where no plane is found (a
  // network never trained so labels such objects at random); in [0, 1].
  double assumed_up_share = 0.1;
  // The same seed and options give the same network (with the same thread
  // count), also when a run is interrupted and resumed.
  uint64_t seed = 0;
  // Start from the weights of this network folder (SegmentationModel::Load
  // checks it; its architecture and shape models must be this run's) with a
  // fresh optimizer and learning-rate schedule, instead of the seed's
  // initialisation: a warm restart; empty: none.
  std::filesystem::path initial_model;
  // Checkpoint file, resumed when present (one of other options is
  // refused); empty: none. Written every checkpoint_minutes (> 0), at the
  // end of every epoch and when the run stops.
  std::filesystem::path checkpoint_path;
  double checkpoint_minutes = 5.0;
  // Stop (after checkpointing) once this run has trained so long (<= 0:
  // no limit); the same call resumes. For sessions with a time limit.
  double max_minutes_this_run = 0.0;
  // Stop (after checkpointing) after this many steps in this run (<= 0: no
  // limit); the same call resumes.
  int64_t max_steps_this_run = 0;
  // libtorch threads while training (<= 0: libtorch's own default, see
  // shape/torch_threads.h).
  int threads = 0;
  // Train (and measure the held-out examples) on these categories only, a
  // network of its own for them (its manifest says so, and it labels no
  // other category); empty: all six.
  std::vector<Category> categories;
  // Training curve: one JSON object per line (steps' losses and the
  // held-out metrics with wall seconds); appended to; empty: none.
  std::filesystem::path log_path;

  // Throws std::invalid_argument naming the field.
  void Check() const;
};

struct SegmentationMetrics {
  int num_objects = 0;
  int64_t num_points = 0;
  // Share of points labelled right (for a symmetric object, under its best
  // label set), over all points and per category.
  double accuracy = 0.0;
  std::map<Category, double> accuracy_per_category;
  std::map<Category, int> objects_per_category;
  // Dust: precision and recall of the points labelled dust (0 when none),
  // over all points and per category.
  double dust_precision = 0.0, dust_recall = 0.0;
  std::map<Category, std::pair<double, double>> dust_per_category;  // precision, recall
  // Seconds per object of Segment.
  double seconds_per_object = 0.0;
};

// Labels the first `max_examples` examples (<= 0: all) of the categories
// the model was trained on (provenance().categories) with its inference
// path (Segment) and scores them.
SegmentationMetrics EvaluateSegmentation(const SegmentationModel& model, const SegmentExamples& examples,
                                         int max_examples = 0);

// The metrics as JSON (objects, points, accuracy, dust_precision,
// dust_recall, ms_per_object, per_category: accuracy and objects);
// indent < 0: one line.
std::string SegmentationMetricsJson(const SegmentationMetrics& metrics, int indent = -1);

struct SegmentTrainingProgress {
  int epoch = 0;  // 1-based, of the step
  int64_t step = 0, total_steps = 0;
  double loss = 0.0;     // mean over the steps since the last report
  double seconds = 0.0;  // training wall time in total, resumed runs included
  // After an epoch with held-out examples.
  bool has_metrics = false;
  SegmentationMetrics held_out;
};

struct SegmentTrainingResult {
  SegmentationModel model;
  int64_t steps_done = 0;
  int epochs_done = 0;  // complete epochs
  bool finished = false;
  double seconds = 0.0;                                 // in total, resumed runs included
  double examples_per_second = 0.0;                     // this run
  SegmentationMetrics held_out;                         // of the final network (if held-out examples)
  std::map<Category, std::string> shape_models_sha256;  // of the examples
  std::string data_command;                             // of the examples
  std::vector<Category> categories;                     // trained on (empty: all)
  // The initial model's provenance (its weights' sha256 included), when
  // options.initial_model was given.
  std::optional<SegmentationProvenance> initial_model;
};

using SegmentProgressCallback = std::function<void(const SegmentTrainingProgress&)>;

// Trains (or resumes). Throws std::runtime_error naming the file for bad
// examples or a checkpoint of other options.
SegmentTrainingResult TrainSegmentationModel(const SegmentTrainingOptions& options,
                                             const SegmentProgressCallback& on_progress = {});

}  // namespace gcasp
