// Similarity alignment of corresponding 3D points: Umeyama's closed form
// (Eigen::umeyama) and a RANSAC estimator around it.
#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "gcasp/core/sim3.h"

namespace gcasp {

// Least-squares similarity target_from_source with
// target ≈ s R source + t (Umeyama 1991; s = 1 without `with_scale`: a
// rigid motion). Needs >= 3 non-collinear pairs; returns nothing for
// degenerate input (too few, collinear, non-finite).
std::optional<Sim3d> EstimateSim3(const Eigen::Matrix3Xd& source, const Eigen::Matrix3Xd& target,
                                  bool with_scale = true);

struct RansacSim3Options {
  // A pair is an inlier when |target - T * source| < inlier_threshold
  // (target units); > 0.
  double inlier_threshold = 0.01;
  // Iteration cap; >= 1.
  int max_iterations = 1000;
  // Iterations are stopped early once a model has, with this confidence, been
  // drawn from inliers only (standard adaptive RANSAC); in (0, 1).
  double confidence = 0.999;
  // A model needs at least this many inliers to be accepted; >= 3.
  int min_num_inliers = 3;
  // Seed of the sampling; runs with the same seed give the same result.
  uint64_t seed = 0;
  // Estimate the scale (a similarity); false: s = 1 (a rigid motion, as a
  // camera's between two frames).
  bool with_scale = true;

  // Throws std::invalid_argument naming the offending field.
  void Check() const;
};

struct RansacSim3Result {
  // Refit on all inliers of the best sample, then re-scored.
  Sim3d target_from_source;
  // One entry per pair: 1 if inlier of target_from_source.
  std::vector<char> inlier_mask;
  int num_inliers = 0;
  // Root-mean-square residual of the inliers, target units.
  double inlier_rmse = 0.0;
  // Summary of the run.
  int num_iterations = 0;
  enum class Termination { kConverged, kMaxIterations } termination = Termination::kMaxIterations;
};

// RANSAC over minimal samples of 3 pairs, scored by inlier count (ties by
// residual), followed by a refit on the inliers. Returns nothing when no
// model reaches options.min_num_inliers (the reason is logged at VLOG(1)).
std::optional<RansacSim3Result> EstimateSim3Ransac(const Eigen::Matrix3Xd& source, const Eigen::Matrix3Xd& target,
                                                   const RansacSim3Options& options);

}  // namespace gcasp
