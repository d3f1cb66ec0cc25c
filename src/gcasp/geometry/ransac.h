// The RANSAC loop the project's robust estimators share (the similarity of
// point pairs, geometry/similarity.h; the latent of descriptor subsets,
// estimate/shape_from_primitives.h): draw a sample and fit a model to it,
// score the model on all the data, keep the best, and stop after
// max_iterations or, adaptively, once a sample of inliers only has been
// drawn with the asked confidence. Each estimator keeps its own sampling,
// model and score; the refit on the winner's inliers is theirs too.
#pragma once

#include <algorithm>
#include <cmath>
#include <optional>

namespace gcasp {

struct RansacLoopOptions {
  // Samples drawn at most; >= 1.
  int max_iterations = 1000;
  // Adaptive stop: once the best model's inlier share makes a sample of
  // inliers only this likely to have been drawn; in (0, 1), or 0 for none
  // (every iteration runs).
  double confidence = 0.0;
  // Data in a sample and in all, for the adaptive stop.
  int sample_size = 1;
  int num_data = 1;
};

template <typename Model, typename Score>
struct RansacLoopResult {
  // The best model and its score; empty when no sample gave a model.
  std::optional<Model> model;
  Score score{};
  int iterations = 0;
  // Whether the adaptive stop ended the loop before max_iterations.
  bool converged = false;
};

// `fit_sample()` draws a sample and returns its model (empty for a
// degenerate sample); `score(model)` returns a Score with `num_inliers` and
// `BetterThan(const Score&)`. A default-constructed Score must lose to
// every scored model.
template <typename Model, typename Score, typename FitSample, typename ScoreModel>
RansacLoopResult<Model, Score> RunRansacLoop(const RansacLoopOptions& options, FitSample&& fit_sample,
                                             ScoreModel&& score) {
  RansacLoopResult<Model, Score> result;
  int required = options.max_iterations;
  for (; result.iterations < required; ++result.iterations) {
    std::optional<Model> model = fit_sample();
    if (!model) continue;
    Score s = score(*model);
    if (result.model && !s.BetterThan(result.score)) continue;
    result.model = std::move(model);
    result.score = s;
    if (options.confidence <= 0.0) continue;
    const double inlier_share = static_cast<double>(result.score.num_inliers) / options.num_data;
    const double p_all_inliers = std::pow(inlier_share, options.sample_size);
    if (p_all_inliers >= 1.0 - 1e-12) {
      required = result.iterations + 1;
    } else if (p_all_inliers > 0.0) {
      const double needed = std::log(1.0 - options.confidence) / std::log(1.0 - p_all_inliers);
      required = static_cast<int>(std::min<double>(options.max_iterations, std::ceil(needed)));
    }
  }
  result.converged = result.iterations < options.max_iterations;
  return result;
}

}  // namespace gcasp
