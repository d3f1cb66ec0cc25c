// Online shape optimisation (gCasp): the latent z whose g_c centres have
// the observed primitives' SIM(3)-invariant descriptor,
//   min_z || f(C_obs) - f(C(g_c(z))) || + eta ||z||,
// by Adam from z = 0 through the sphere decoder.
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
  // Adam's learning rate; > 0.
  double learning_rate = 0.05;
  // eta, the weight of ||z||; >= 0.
  double latent_weight = 1e-4;
  // Stop once the loss improved by less than this fraction over 20 steps;
  // 0: never.
  double relative_tolerance = 1e-3;
  uint64_t seed = 0;

  // Throws std::invalid_argument naming the field.
  void Check() const;
};

struct DescriptorShapeSummary {
  int iterations = 0;
  double initial_loss = 0.0, final_loss = 0.0;  // the descriptor term
  std::string stop_reason;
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
