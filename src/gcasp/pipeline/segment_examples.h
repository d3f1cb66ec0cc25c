// Examples for the segmentation network (segment/segment_examples.h) from a
// NOCS-layout dataset with ground truth, such as `gcasp synth scenes`
// makes: each annotated object's points (its imperfect mask's, so
// background enters as dust), labelled by the nearest sphere of g_c(z*)
// under the ground-truth pose, in yaw_steps label sets. z* is the shape's
// training latent for frames made from the shape models' training library
// (exact and free), else fitted to the object's mesh (estimate_dataset.h).
#pragma once

#include <string>
#include <vector>

#include "gcasp/pipeline/estimate_dataset.h"
#include "gcasp/segment/segment_examples.h"

namespace gcasp {

struct SegmentExampleOptions {
  // Frames, models, masks and the oracle's z* as for the estimator; its
  // observe.max_points_per_object caps the points kept per object.
  DatasetEstimateOptions dataset;
  // Label sets per object (turns of 360 / yaw_steps degrees); >= 1.
  int yaw_steps = 6;
  // Objects with fewer points on the object are left out; >= 1.
  int min_object_points = 30;

  // Throws std::invalid_argument naming the field.
  void Check() const;
};

struct SegmentExampleResult {
  SegmentExamples examples;
  // Frames or objects left out, each with the reason.
  std::vector<std::string> problems;
};

// Reads the dataset and labels its objects. Throws std::runtime_error when
// the dataset or a needed model cannot be opened.
SegmentExampleResult MakeSegmentExamples(const SegmentExampleOptions& options);

}  // namespace gcasp
