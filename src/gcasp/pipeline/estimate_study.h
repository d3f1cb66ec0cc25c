// The paper's ablations of the estimator on one dataset (`gcasp ablate`):
// the observations and the oracle's z* are read once, then every variant
// (shape source, number of atomic descriptors with and without descriptor
// RANSAC, optimisation steps and learning rate, label noise) is estimated
// and scored with the NOCS benchmark (legacy and exact IoU) and the shape
// chamfer distance.
#pragma once

#include <array>
#include <filesystem>
#include <string>
#include <vector>

#include "gcasp/core/category.h"
#include "gcasp/eval/map.h"
#include "gcasp/pipeline/estimate_dataset.h"

namespace gcasp {

struct EstimateVariant {
  // Unique; names the variant's prediction file.
  std::string name;
  // The table it belongs to: "shape", "descriptors", "iterations",
  // "learning_rate", "robustness", "network".
  std::string group;
  LabelSource labels = LabelSource::kOracle;
  OracleLabelOptions oracle;
  ObjectEstimateOptions estimate;
  // Only the first this many frames (for costly variants); 0: all.
  int max_frames = 0;
  // Refinement against the depth after the estimate.
  RefineMode refine = RefineMode::kNone;
  DepthRefineOptions depth_refine;
  ShapeRefineOptions shape_refine;
};

// The ablations of the issue around `base` (the method's settings):
// optimised / mean / random shape; 10, 100, 1e4, 1e6 atomic descriptors
// with and without RANSAC (1e6 on the first `heavy_frames` frames);
// 10..400 steps and learning rates; 10 % and 30 % flipped labels and 20 %
// dust, with and without RANSAC; with `network`, the segmentation network's
// labels with plain and robust centres (NetworkAblations), with and without
// RANSAC.
std::vector<EstimateVariant> PaperAblations(const ObjectEstimateOptions& base, int heavy_frames, bool network = false);
// The network-label rows alone: plain label means; confidence >= 0.2 and
// outliers beyond 0.25 of the extent left out ("robust"); each with and
// without RANSAC over descriptor subsets.
std::vector<EstimateVariant> NetworkAblations(const ObjectEstimateOptions& base);
// The refinement rows (group "refine"), with the oracle's labels and, with
// `network`, the network's: none; pose (rotation, translation, scale, free
// space, turns about y); pose without free space; pose without turns; pose
// without scale; rigid (neither scale nor turns); translation and scale;
// translation alone; joint (z and pose); joint without free space; shape
// (z alone); joint on 200 and on 250 points; joint with at most 8 steps.
std::vector<EstimateVariant> RefineAblations(const ObjectEstimateOptions& base, bool network);

struct EstimateStudyOptions {
  // The dataset, the oracle and what every variant shares (its `oracle`
  // and `estimate` are the base of no variant: variants carry their own).
  DatasetEstimateOptions dataset;
  std::vector<EstimateVariant> variants;
  // Writes study.json, study.md, <variant>.json (predictions for gcasp
  // eval) and <variant>.objects.json (per-object records) here.
  std::filesystem::path output_dir;

  // Throws std::invalid_argument naming the field.
  void Check() const;
};

struct VariantOutcome {
  std::string name, group;
  int num_frames = 0, num_objects = 0, num_estimated = 0;
  // [category id - 1], [6] = mean of the six.
  std::array<StandardMetrics, kNumCategories + 1> legacy{}, exact{};
  // Mean chamfer (x1e-3, NOCS) of the estimated shapes; < 0 when none.
  std::array<double, kNumCategories + 1> chamfer_x1e3{};
  double median_ms = 0.0;        // shape + pose + refinement per object
  double mean_iterations = 0.0;  // shape optimisation steps (all hypotheses)
};

struct EstimateStudyResult {
  std::vector<VariantOutcome> variants;
  // Mean chamfer (x1e-3) of the oracle's z* per category, [6] = mean.
  std::array<double, kNumCategories + 1> oracle_chamfer_x1e3{};
  int num_objects = 0;
  std::vector<std::string> problems;
};

// Throws std::runtime_error when the dataset or a model cannot be opened.
EstimateStudyResult RunEstimateStudy(const EstimateStudyOptions& options);

// The tables of study.md.
std::string EstimateStudyMarkdown(const EstimateStudyResult& result);

}  // namespace gcasp
