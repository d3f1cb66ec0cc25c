// Semantic primitives observed in one object's points: every point carries
// the label of one of g_c's N_c spheres, or dust. Primitive centralisation
// (gCasp): the centre of a label is the mean of its points. With a
// network's labels, which are sometimes wrong, the options below make it
// robust: labels below a confidence are dropped, a label's points far from
// their median are left out (a wrong label puts a point on another part of
// the object), and the mean is weighted by confidence.
#pragma once

#include <Eigen/Core>
#include <optional>
#include <string>
#include <vector>

#include "gcasp/segment/primitive_labels.h"  // kDustLabel

namespace gcasp {

struct PrimitiveOptions {
  // A label needs at least this many points to count; >= 1.
  int min_points_per_label = 3;
  // An object needs more than this many labels (gCasp: more than 3); >= 3.
  int min_labels = 4;
  // And at least this many non-dust points; >= 1.
  int min_points = 30;
  // Points whose label confidence is below this are dropped; in [0, 1).
  double min_confidence = 0.0;
  // Leave out a label's points farther from the label's coordinate-wise
  // median than this share of the object's extent (the RMS distance of all
  // labelled points from their mean); 0: keep every point. >= 0.
  double outlier_radius_relative = 0.0;

  // Throws std::invalid_argument naming the field.
  void Check() const;
};

struct ObservedPrimitives {
  // Labels present (ascending), their centres (3xK, the points' frame) and
  // point counts.
  std::vector<int> labels;
  Eigen::Matrix3Xd centers;
  std::vector<int> counts;
  int num_points = 0;  // non-dust points used
};

struct PrimitivesOrReason {
  std::optional<ObservedPrimitives> primitives;
  std::string reason;  // why there are none
};

// Centres of the labelled points (3xN with N labels; kDustLabel or
// labels < 0 are dropped); `confidences` (N values in [0, 1], or empty for
// all 1) weight them. Throws std::invalid_argument when the counts of
// points, labels and confidences differ; "no answer" (with the reason) when
// too few.
PrimitivesOrReason CentralizePrimitives(const Eigen::Matrix3Xd& points, const std::vector<int>& labels,
                                        const PrimitiveOptions& options = {},
                                        const std::vector<float>& confidences = {});

}  // namespace gcasp
