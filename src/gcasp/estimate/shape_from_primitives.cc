#include "gcasp/estimate/shape_from_primitives.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numeric>
#include <optional>
#include <random>
#include <stdexcept>

#include "gcasp/geometry/ransac.h"

namespace gcasp {

void DescriptorShapeOptions::Check() const {
  if (num_descriptors < 10 || num_descriptors > 1000000) {
    throw std::invalid_argument("DescriptorShapeOptions.num_descriptors must be in [10, 1e6]");
  }
  if (iterations < 1) throw std::invalid_argument("DescriptorShapeOptions.iterations must be >= 1");
  if (!(learning_rate > 0)) throw std::invalid_argument("DescriptorShapeOptions.learning_rate must be > 0");
  if (!(latent_weight >= 0)) throw std::invalid_argument("DescriptorShapeOptions.latent_weight must be >= 0");
  if (!(relative_tolerance >= 0)) throw std::invalid_argument("DescriptorShapeOptions.relative_tolerance must be >= 0");
  if (ransac_hypotheses < 0) throw std::invalid_argument("DescriptorShapeOptions.ransac_hypotheses must be >= 0");
  if (!(ransac_label_fraction > 0 && ransac_label_fraction <= 1)) {
    throw std::invalid_argument("DescriptorShapeOptions.ransac_label_fraction must be in (0, 1]");
  }
  if (!(ransac_inlier_threshold > 0)) {
    throw std::invalid_argument("DescriptorShapeOptions.ransac_inlier_threshold must be > 0");
  }
}

namespace {

struct AdamResult {
  LatentCode z;
  DescriptorShapeSummary summary;
};

// Adam on z for || f(C(g_c(z)))[index] - target || + eta ||z||; returns the
// best z seen.
AdamResult OptimiseDescriptor(const SphereDecoder& decoder, const std::vector<int>& labels,
                              const DescriptorIndex& index, const Eigen::VectorXd& target,
                              const DescriptorShapeOptions& options, const LatentCode& initial) {
  LatentCode z = initial;
  Eigen::VectorXf m = Eigen::VectorXf::Zero(z.size()), v = Eigen::VectorXf::Zero(z.size());
  const float beta1 = 0.9f, beta2 = 0.999f, eps = 1e-8f;
  SphereDecoder::State state;
  AdamResult result;
  double window_loss = -1.0;
  LatentCode best_z = z;
  double best_loss = std::numeric_limits<double>::infinity();
  for (int it = 0; it <= options.iterations; ++it) {
    const Eigen::Matrix3Xd centers = decoder.Centers(z, labels, &state).cast<double>();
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
    const float c1 = 1 - std::pow(beta1, static_cast<float>(it + 1)),
                c2 = 1 - std::pow(beta2, static_cast<float>(it + 1));
    z -= static_cast<float>(options.learning_rate) *
         (m / c1).cwiseQuotient(((v / c2).cwiseSqrt().array() + eps).matrix());
  }
  if (result.summary.stop_reason.empty()) result.summary.stop_reason = "iterations";
  result.z = best_z;
  result.summary.final_loss = best_loss;
  return result;
}

// A descriptor hypothesis' score: the atomic descriptors of all labels
// that agree with it.
struct DescriptorAgreement {
  int num_inliers = -1;
  bool BetterThan(const DescriptorAgreement& other) const { return num_inliers > other.num_inliers; }
};

}  // namespace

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

  const LatentCode z0 = initial ? *initial : LatentCode::Zero(decoder.latent_dim());
  if (z0.size() != decoder.latent_dim())
    throw std::invalid_argument("FitLatentToPrimitives: initial latent of wrong size");
  DescriptorShapeResult result;
  if (options.ransac_hypotheses == 0) {
    AdamResult fit = OptimiseDescriptor(decoder, observed.labels, index, target, options, z0);
    result.z = std::move(fit.z);
    result.summary = fit.summary;
  } else {
    // Hypotheses on descriptors among random label subsets, scored by the
    // atomic descriptors of all labels that agree.
    std::mt19937_64 rng(options.seed ^ 0x9e3779b97f4a7c15ULL);
    const int subset_size = std::min(k, std::max(4, static_cast<int>(std::lround(options.ransac_label_fraction * k))));
    std::vector<int> positions(static_cast<size_t>(k));
    std::iota(positions.begin(), positions.end(), 0);
    SphereDecoder::State state;
    int total_iterations = 0;
    const auto fit_sample = [&]() -> std::optional<LatentCode> {
      std::shuffle(positions.begin(), positions.end(), rng);
      DescriptorIndex sub = SampleDescriptorIndex(subset_size, options.num_descriptors, rng());
      for (auto& q : sub) {
        for (int& i : q) i = positions[static_cast<size_t>(i)];
      }
      const Eigen::VectorXd sub_target = ComputeDescriptor(observed.centers, sub);
      AdamResult fit = OptimiseDescriptor(decoder, observed.labels, sub, sub_target, options, z0);
      total_iterations += fit.summary.iterations;
      return std::move(fit.z);
    };
    const auto score = [&](const LatentCode& z) {
      const Eigen::Matrix3Xd centers = decoder.Centers(z, observed.labels, &state).cast<double>();
      const Eigen::VectorXd residual = ComputeDescriptor(centers, index) - target;
      return DescriptorAgreement{static_cast<int>((residual.array().abs() < options.ransac_inlier_threshold).count())};
    };
    // A subset is half the labels: the adaptive stop would never come.
    const RansacLoopResult<LatentCode, DescriptorAgreement> found = RunRansacLoop<LatentCode, DescriptorAgreement>(
        {.max_iterations = options.ransac_hypotheses, .confidence = 0.0}, fit_sample, score);
    const LatentCode best_z = found.model.value_or(z0);
    const int best_inliers = found.model ? found.score.num_inliers : -1;
    // Refine on the winner's inliers (all descriptors if too few agree).
    const Eigen::Matrix3Xd centers = decoder.Centers(best_z, observed.labels, &state).cast<double>();
    const Eigen::VectorXd residual = ComputeDescriptor(centers, index) - target;
    DescriptorIndex inlier_index;
    std::vector<double> inlier_target;
    for (Eigen::Index m = 0; m < residual.size(); ++m) {
      if (std::abs(residual(m)) < options.ransac_inlier_threshold) {
        inlier_index.push_back(index[static_cast<size_t>(m)]);
        inlier_target.push_back(target(m));
      }
    }
    AdamResult fit;
    if (inlier_index.size() >= 10) {
      fit = OptimiseDescriptor(
          decoder, observed.labels, inlier_index,
          Eigen::Map<const Eigen::VectorXd>(inlier_target.data(), static_cast<Eigen::Index>(inlier_target.size())),
          options, best_z);
    } else {
      fit = OptimiseDescriptor(decoder, observed.labels, index, target, options, best_z);
    }
    result.z = std::move(fit.z);
    result.summary = fit.summary;
    result.summary.ransac_inliers = best_inliers;
    result.summary.ransac_total_iterations = total_iterations + fit.summary.iterations;
  }
  SphereDecoder::State state;
  result.canonical_centers = decoder.Centers(result.z, observed.labels, &state).cast<double>();
  return result;
}

}  // namespace gcasp
