// Training the object classifier on examples from classifier_examples.h,
// measuring it, and fitting its softmax temperature.
//
// Each step draws `batch` examples (an epoch's order is a function of the
// seed and the epoch), num_points of each one's points (a fresh draw every
// time), perturbs them (the extent jittered by +-scale_jitter, every point
// by Gaussian point_jitter cloud units, a random share up to drop_share of
// the points replaced by others of the same candidate: a mask's holes; the
// plane's normal left out of a drop_up_share of the examples, as in frames
// without a plane) and
// takes a step of Adam on the mean cross-entropy, the learning rate decayed
// on a cosine from learning_rate to learning_rate * final_learning_rate_factor.
// After the last epoch the temperature is fitted on the held-out examples
// (the one minimising their negative log-likelihood).
#pragma once

#include <array>
#include <cstdint>
#include <filesystem>
#include <functional>
#include <string>

#include "gcasp/detect/classifier_examples.h"
#include "gcasp/detect/object_classifier.h"

namespace gcasp {

struct ClassifierTrainingOptions {
  // Training examples and held-out ones (measured after every epoch; empty: none).
  std::filesystem::path examples_path;
  std::filesystem::path held_out_path;
  ClassifierArchitecture architecture;
  // Passes over the examples; >= 1.
  int epochs = 12;
  // Examples per step; >= 2.
  int batch = 32;
  // Adam's learning rate and the share of it left at the end; > 0, (0, 1].
  double learning_rate = 2e-3;
  double final_learning_rate_factor = 0.05;
  // Augmentations (see above); >= 0, >= 0, in [0, 1), in [0, 1].
  double scale_jitter = 0.05;
  double point_jitter = 0.01;
  double drop_share = 0.3;
  double drop_up_share = 0.2;
  uint64_t seed = 0;
  // Checkpoint, resumed when present (refused when made with other
  // options); written every checkpoint_minutes, at every epoch's end and
  // when the run stops; empty: none.
  std::filesystem::path checkpoint_path;
  double checkpoint_minutes = 5.0;
  // Stop (after checkpointing) once this run has trained so long (<= 0: no limit).
  double max_minutes_this_run = 0.0;
  // libtorch threads (<= 0: libtorch's default).
  int threads = 0;
  // Training curve, JSON lines appended to; empty: none.
  std::filesystem::path log_path;

  // Throws std::invalid_argument naming the field.
  void Check() const;
};

struct ClassifierMetrics {
  int num_examples = 0;
  // Share classified right, over all and per true class (recall).
  double accuracy = 0.0;
  std::array<double, kNumClasses> recall{};
  std::array<int, kNumClasses> count{};
  // confusion[true][predicted].
  std::array<std::array<int, kNumClasses>, kNumClasses> confusion{};
  // Mean negative log-likelihood of the true class and the expected
  // calibration error of the top score (10 bins).
  double nll = 0.0, calibration_error = 0.0;
  double ms_per_example = 0.0;
};

// Classifies every example with the inference path (Classify) and scores it.
ClassifierMetrics EvaluateClassifier(const ObjectClassifier& classifier, const ClassifierExamples& examples);
// As JSON (indent < 0: one line).
std::string ClassifierMetricsJson(const ClassifierMetrics& metrics, int indent = -1);

// The temperature in [0.25, 8] minimising the examples' negative
// log-likelihood (golden-section search on log T).
double FitTemperature(const ObjectClassifier& classifier, const ClassifierExamples& examples);

struct ClassifierTrainingResult {
  ObjectClassifier model;
  int64_t steps_done = 0;
  int epochs_done = 0;
  bool finished = false;
  double seconds = 0.0;  // resumed runs included
  ClassifierMetrics held_out;
  std::string data_command;
};

// Called after every 50 steps and every epoch (held_out set at an epoch's end).
using ClassifierProgressCallback =
    std::function<void(int epoch, int64_t step, int64_t total_steps, double loss, const ClassifierMetrics* held_out)>;

// Trains (or resumes). Throws std::runtime_error naming the file for bad
// examples or a checkpoint of other options.
ClassifierTrainingResult TrainObjectClassifier(const ClassifierTrainingOptions& options,
                                               const ClassifierProgressCallback& on_progress = {});

}  // namespace gcasp
