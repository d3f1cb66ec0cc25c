#include "gcasp/estimate/shape_from_primitives.h"

#include <cmath>
#include <limits>
#include <stdexcept>

namespace gcasp {

void DescriptorShapeOptions::Check() const {
  if (num_descriptors < 10 || num_descriptors > 1000000) {
    throw std::invalid_argument("DescriptorShapeOptions.num_descriptors must be in [10, 1e6]");
  }
  if (iterations < 1) throw std::invalid_argument("DescriptorShapeOptions.iterations must be >= 1");
  if (!(learning_rate > 0)) throw std::invalid_argument("DescriptorShapeOptions.learning_rate must be > 0");
  if (!(latent_weight >= 0)) throw std::invalid_argument("DescriptorShapeOptions.latent_weight must be >= 0");
  if (!(relative_tolerance >= 0)) throw std::invalid_argument("DescriptorShapeOptions.relative_tolerance must be >= 0");
}

DescriptorShapeResult FitLatentToPrimitives(const SphereDecoder& decoder, const ObservedPrimitives& observed,
                                            const DescriptorShapeOptions& options, const LatentCode* initial) {
  options.Check();
  const int k = static_cast<int>(observed.labels.size());
  if (k < 3) throw std::invalid_argument("FitLatentToPrimitives: needs >= 3 observed labels");
  for (int label : observed.labels) {
    if (label < 0 || label >= decoder.num_spheres()) {
      throw std::invalid_argument("FitLatentToPrimitives: label " + std::to_string(label) + " outside the decoder's " +
                                  std::to_string(decoder.num_spheres()) + " spheres");
    }
  }
  const DescriptorIndex index = SampleDescriptorIndex(k, options.num_descriptors, options.seed);
  const Eigen::VectorXd target = ComputeDescriptor(observed.centers, index);

  LatentCode z = initial ? *initial : LatentCode::Zero(decoder.latent_dim());
  if (z.size() != decoder.latent_dim()) throw std::invalid_argument("FitLatentToPrimitives: initial latent of wrong size");
  Eigen::VectorXf m = Eigen::VectorXf::Zero(z.size()), v = Eigen::VectorXf::Zero(z.size());
  const float beta1 = 0.9f, beta2 = 0.999f, eps = 1e-8f;
  SphereDecoder::State state;
  DescriptorShapeResult result;
  double window_loss = -1.0;
  LatentCode best_z = z;
  double best_loss = std::numeric_limits<double>::infinity();
  for (int it = 0; it <= options.iterations; ++it) {
    const Eigen::Matrix3Xd centers = decoder.Centers(z, observed.labels, &state).cast<double>();
    const Eigen::VectorXd residual = ComputeDescriptor(centers, index) - target;
    const double norm = residual.norm();
    if (it == 0) result.summary.initial_loss = norm;
    if (norm < best_loss) best_loss = norm, best_z = z;
    if (it == options.iterations) break;  // the last point is evaluated, not stepped from
    result.summary.iterations = it + 1;
    if (options.relative_tolerance > 0 && it % 20 == 0) {
      if (window_loss > 0 && window_loss - norm < options.relative_tolerance * window_loss) {
        result.summary.stop_reason = "converged (loss improved < relative_tolerance over 20 steps)";
        break;
      }
      window_loss = norm;
    }
    if (norm < 1e-12) {
      result.summary.stop_reason = "zero loss";
      break;
    }
    const Eigen::Matrix3Xd d_centers = DescriptorGradient(centers, index, residual / norm);
    LatentCode g = decoder.Backward(state, d_centers.cast<float>());
    const float z_norm = z.norm();
    if (options.latent_weight > 0 && z_norm > 1e-12f) g += static_cast<float>(options.latent_weight) * z / z_norm;
    m = beta1 * m + (1 - beta1) * g;
    v = beta2 * v + (1 - beta2) * g.cwiseProduct(g);
    const float c1 = 1 - std::pow(beta1, static_cast<float>(it + 1)), c2 = 1 - std::pow(beta2, static_cast<float>(it + 1));
    z -= static_cast<float>(options.learning_rate) * (m / c1).cwiseQuotient(((v / c2).cwiseSqrt().array() + eps).matrix());
  }
  if (result.summary.stop_reason.empty()) result.summary.stop_reason = "iterations";
  result.z = best_z;
  result.summary.final_loss = best_loss;
  result.canonical_centers = decoder.Centers(best_z, observed.labels, &state).cast<double>();
  return result;
}

}  // namespace gcasp
