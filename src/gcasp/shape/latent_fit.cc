#include "gcasp/shape/latent_fit.h"

#include <chrono>
#include <deque>
#include <stdexcept>

#include "gcasp/shape/networks.h"

namespace gcasp {

void LatentFitOptions::Check() const {
  if (iterations < 1) throw std::invalid_argument("LatentFitOptions.iterations must be >= 1");
  if (!(learning_rate > 0)) throw std::invalid_argument("LatentFitOptions.learning_rate must be > 0");
  if (points_per_iteration < 1) throw std::invalid_argument("LatentFitOptions.points_per_iteration must be >= 1");
  if (!(truncation > 0)) throw std::invalid_argument("LatentFitOptions.truncation must be > 0");
  if (!(latent_regularization >= 0)) throw std::invalid_argument("LatentFitOptions.latent_regularization must be >= 0");
  if (!(relative_tolerance >= 0)) throw std::invalid_argument("LatentFitOptions.relative_tolerance must be >= 0");
}

LatentFitResult FitLatentToSdf(const ShapeModel& model, const Eigen::Matrix3Xf& points,
                               const Eigen::VectorXf& distances, const LatentFitOptions& options,
                               const LatentCode* initial) {
  options.Check();
  if (points.cols() == 0) throw std::invalid_argument("FitLatentToSdf: no points");
  if (distances.size() != points.cols())
    throw std::invalid_argument("FitLatentToSdf: points and distances differ in count");
  const auto start = std::chrono::steady_clock::now();
  const LatentCode z0 = initial ? *initial : model.LatentMean();
  if (z0.size() != model.architecture().latent_dim)
    throw std::invalid_argument("FitLatentToSdf: initial latent of wrong size");

  const torch::Tensor all_points = ToTensor(points) * kNetworkFromNocs;
  const torch::Tensor all_distances =
      torch::from_blob(const_cast<float*>(distances.data()), {distances.size()}, torch::kFloat32).clone() *
      kNetworkFromNocs;
  const int64_t n = points.cols();
  const bool subsample = n > options.points_per_iteration;
  torch::Tensor z = ToTensor(z0).requires_grad_(true);
  torch::optim::Adam optimizer({z}, torch::optim::AdamOptions(options.learning_rate));
  auto generator = at::detail::createCPUGenerator(options.seed);
  const float truncation = static_cast<float>(options.truncation);
  FineDecoder fine = model.impl().fine;  // shares the module

  LatentFitResult result;
  std::deque<double> recent;
  double window_start_loss = -1.0;
  for (int it = 0; it < options.iterations; ++it) {
    if (it == options.iterations / 2 || it == (3 * options.iterations) / 4) {
      auto& group_options = static_cast<torch::optim::AdamOptions&>(optimizer.param_groups()[0].options());
      group_options.lr(group_options.lr() * 0.5);
    }
    torch::Tensor x = all_points, d = all_distances;
    if (subsample) {
      const torch::Tensor index = torch::randint(n, {options.points_per_iteration}, generator, torch::kInt64);
      x = all_points.index_select(0, index);
      d = all_distances.index_select(0, index);
    }
    const torch::Tensor pred = fine->forward(z, x);
    const torch::Tensor data_loss = ClampedL1(pred, d, truncation);
    const torch::Tensor loss = data_loss + options.latent_regularization * z.pow(2).mean();
    // Gradients for z only: the network's weights need none.
    const auto grads = torch::autograd::grad({loss}, {z});
    z.mutable_grad() = grads[0];
    optimizer.step();

    const double value = data_loss.item<double>() / kNetworkFromNocs;
    if (it == 0) result.summary.initial_loss = value;
    recent.push_back(value);
    if (recent.size() > 10) recent.pop_front();
    result.summary.iterations = it + 1;
    if (options.relative_tolerance > 0 && (it + 1) % 50 == 0) {
      double mean = 0;
      for (double v : recent) mean += v;
      mean /= static_cast<double>(recent.size());
      if (window_start_loss > 0 && window_start_loss - mean < options.relative_tolerance * window_start_loss) {
        result.summary.stop_reason = "converged (loss improved < relative_tolerance over 50 steps)";
        break;
      }
      window_start_loss = mean;
    }
  }
  if (result.summary.stop_reason.empty()) result.summary.stop_reason = "iterations";
  double mean = 0;
  for (double v : recent) mean += v;
  result.summary.final_loss = mean / static_cast<double>(recent.size());
  result.z = ToLatent(z);
  result.summary.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return result;
}

LatentFitResult FitLatentToSurface(const ShapeModel& model, const Eigen::Matrix3Xf& surface_points,
                                   const LatentFitOptions& options, const LatentCode* initial) {
  return FitLatentToSdf(model, surface_points, Eigen::VectorXf::Zero(surface_points.cols()), options, initial);
}

}  // namespace gcasp
