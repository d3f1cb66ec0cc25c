// Online shape optimisation (gCasp): the latent z whose g_c centres have
// the observed primitives' SIM(3)-invariant descriptor,
//   min_z || f(C_obs) - f(C(g_c(z))) || + eta ||z||,
// by Adam from z = 0 through the sphere decoder; optionally inside RANSAC
// over descriptor subsets, which keeps wrongly placed primitives (flipped
// labels, background) from pulling the shape.
#pragma once

#include <cstdint>
#include <string>

#include <Eigen/Core>

#include "gcasp/estimate/descriptor.h"
#include "gcasp/estimate/primitives.h"
#include "gcasp/shape/sphere_decoder.h"

namespace gcasp {

struct DescriptorShapeOptions {
  // Atomic descriptors drawn over the observed labels; 10 .. 1e6.
  int num_descriptors = 1000;
  // Adam steps; >= 1.
  int iterations = 100;
  // Adam's learning rate; > 0. Chosen by measurement (`gcasp ablate`, 32
  // synthetic objects): 0.01 for 100 steps gave CD 0.59e-3 and exact IoU75
  // 91.5; 0.05 overshot to CD 2.4e-3 (exact IoU75 62): the descriptor's
  // minimum is not the best shape, and z drifts off the latent manifold.
  double learning_rate = 0.01;
  // eta, the weight of ||z||; >= 0.
  double latent_weight = 1e-4;
  // Stop once the loss improved by less than this fraction over 20 steps;
  // 0: never.
  double relative_tolerance = 1e-3;
  // RANSAC over descriptor subsets; 0: off. Each of this many hypotheses
  // optimises z on num_descriptors atomic descriptors drawn among a random
  // ransac_label_fraction of the observed labels; the z under which the
  // most atomic descriptors over all labels agree with the observation
  // (|cosine residual| < ransac_inlier_threshold) wins and is refined on
  // those inliers. Costs (hypotheses + 1) optimisations. >= 0.
  int ransac_hypotheses = 0;
  // In (0, 1]; a hypothesis uses at least 4 labels.
  double ransac_label_fraction = 0.5;
  // > 0.
  double ransac_inlier_threshold = 0.05;
  uint64_t seed = 0;

  // Throws std::invalid_argument naming the field.
  void Check() const;
};

struct DescriptorShapeSummary {
  int iterations = 0;
  // The descriptor term (with RANSAC: over the refinement's inliers).
  double initial_loss = 0.0, final_loss = 0.0;
  std::string stop_reason;
  // With RANSAC: the winner's inlier atomic descriptors of
  // num_descriptors, and the steps of all hypotheses (iterations is the
  // refinement's).
  int ransac_inliers = 0;
  int ransac_total_iterations = 0;
};

struct DescriptorShapeResult {
  LatentCode z;
  // g_c(z)'s centres of the observed labels (3xK, NOCS frame).
  Eigen::Matrix3Xd canonical_centers;
  DescriptorShapeSummary summary;
};

// Throws std::invalid_argument for labels outside the decoder's spheres or
// bad options.
DescriptorShapeResult FitLatentToPrimitives(const SphereDecoder& decoder, const ObservedPrimitives& observed,
                                            const DescriptorShapeOptions& options = {},
                                            const LatentCode* initial = nullptr);

}  // namespace gcasp
