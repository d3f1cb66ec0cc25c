// Fitting a latent code to observations of one shape in the canonical
// (NOCS) frame, with the decoders fixed (DeepSDF's inference): Adam on z
// against the clamped L1 of g_f, plus a small ||z||^2 prior.
#pragma once

#include <cstdint>
#include <string>

#include <Eigen/Core>

#include "gcasp/shape/shape_model.h"

namespace gcasp {

struct LatentFitOptions {
  // Adam steps; >= 1.
  int iterations = 300;
  // Adam's learning rate; > 0. Halved at 50 % and 75 % of the iterations.
  double learning_rate = 1e-2;
  // Observations drawn (with replacement) per step; >= 1. All of them when
  // there are fewer.
  int points_per_iteration = 4096;
  // Truncation of the clamped L1, network units (as in training); > 0.
  double truncation = 0.1;
  // Weight of ||z||^2 / latent_dim; >= 0.
  double latent_regularization = 1e-4;
  // Stop early once the loss of the last 50 steps improved by less than
  // this fraction; 0 = never.
  double relative_tolerance = 0.0;
  uint64_t seed = 0;

  // Throws std::invalid_argument naming the field.
  void Check() const;
};

struct LatentFitSummary {
  int iterations = 0;
  double initial_loss = 0.0;
  double final_loss = 0.0;  // mean of the last 10 steps' clamped L1 (NOCS units)
  double seconds = 0.0;
  std::string stop_reason;
};

struct LatentFitResult {
  LatentCode z;
  LatentFitSummary summary;
};

// z for signed-distance samples (points 3xN, NOCS frame; distances NOCS
// units), starting from `initial` (default: the training latents' mean).
// Throws std::invalid_argument for no points or sizes that differ.
LatentFitResult FitLatentToSdf(const ShapeModel& model, const Eigen::Matrix3Xf& points,
                               const Eigen::VectorXf& distances, const LatentFitOptions& options = {},
                               const LatentCode* initial = nullptr);

// z for points on the surface (distance 0), e.g. a scan or a depth map's
// points in the canonical frame.
LatentFitResult FitLatentToSurface(const ShapeModel& model, const Eigen::Matrix3Xf& surface_points,
                                   const LatentFitOptions& options = {}, const LatentCode* initial = nullptr);

}  // namespace gcasp
