// Semantic primitives observed in one object's points: every point carries
// the label of one of g_c's N_c spheres, or dust. Primitive centralisation
// (gCasp): the centre of a label is the mean of its points.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include <Eigen/Core>

namespace gcasp {

// The label of points that belong to no primitive (background, noise).
inline constexpr int kDustLabel = -1;

struct PrimitiveOptions {
  // A label needs at least this many points to count; >= 1.
  int min_points_per_label = 3;
  // An object needs more than this many labels (gCasp: more than 3); >= 3.
  int min_labels = 4;
  // And at least this many non-dust points; >= 1.
  int min_points = 30;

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
// labels < 0 are dropped). Throws std::invalid_argument when the counts of
// points and labels differ; "no answer" (with the reason) when too few.
PrimitivesOrReason CentralizePrimitives(const Eigen::Matrix3Xd& points, const std::vector<int>& labels,
                                        const PrimitiveOptions& options = {});

}  // namespace gcasp
