#include "gcasp/geometry/similarity.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <random>
#include <stdexcept>

#include <Eigen/Eigenvalues>
#include <Eigen/Geometry>

#include "gcasp/core/logging.h"
#include "gcasp/geometry/ransac.h"

namespace gcasp {
namespace {

// True if the points span at most a line (relative to their extent).
bool IsDegenerate(const Eigen::Matrix3Xd& points) {
  const Eigen::Vector3d mean = points.rowwise().mean();
  const Eigen::Matrix3Xd centred = points.colwise() - mean;
  const Eigen::Matrix3d covariance = centred * centred.transpose();
  Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> solver(covariance);
  const Eigen::Vector3d eigenvalues = solver.eigenvalues();  // ascending
  return !(eigenvalues(2) > 0.0) || eigenvalues(1) < 1e-12 * eigenvalues(2);
}

struct Score {
  int num_inliers = 0;
  double sum_squared = std::numeric_limits<double>::infinity();
  bool BetterThan(const Score& other) const {
    return num_inliers > other.num_inliers || (num_inliers == other.num_inliers && sum_squared < other.sum_squared);
  }
};

Score Evaluate(const Sim3d& model, const Eigen::Matrix3Xd& source, const Eigen::Matrix3Xd& target, double threshold,
               std::vector<char>* mask) {
  const Eigen::Matrix3Xd predicted = model * source;
  const Eigen::VectorXd squared = (predicted - target).colwise().squaredNorm();
  const double threshold_squared = threshold * threshold;
  Score score;
  score.sum_squared = 0.0;
  if (mask != nullptr) mask->assign(source.cols(), 0);
  for (Eigen::Index i = 0; i < squared.size(); ++i) {
    if (squared(i) < threshold_squared) {
      ++score.num_inliers;
      score.sum_squared += squared(i);
      if (mask != nullptr) (*mask)[i] = 1;
    }
  }
  return score;
}

Eigen::Matrix3Xd SelectColumns(const Eigen::Matrix3Xd& points, const std::vector<char>& mask) {
  Eigen::Matrix3Xd selected(3, std::count(mask.begin(), mask.end(), 1));
  Eigen::Index j = 0;
  for (Eigen::Index i = 0; i < points.cols(); ++i) {
    if (mask[i]) selected.col(j++) = points.col(i);
  }
  return selected;
}

}  // namespace

std::optional<Sim3d> EstimateSim3(const Eigen::Matrix3Xd& source, const Eigen::Matrix3Xd& target, bool with_scale) {
  CHECK_EQ(source.cols(), target.cols()) << "EstimateSim3 needs paired points";
  if (source.cols() < 3 || !source.allFinite() || !target.allFinite()) return std::nullopt;
  if (IsDegenerate(source) || IsDegenerate(target)) return std::nullopt;
  const Eigen::Matrix4d m = Eigen::umeyama(source, target, with_scale);
  if (!m.allFinite()) return std::nullopt;
  const Eigen::Matrix3d sr = m.topLeftCorner<3, 3>();
  const double scale = std::cbrt(sr.determinant());
  if (!(scale > 0.0)) return std::nullopt;
  return Sim3d(scale, Eigen::Matrix3d(sr / scale), Eigen::Vector3d(m.topRightCorner<3, 1>()));
}

void RansacSim3Options::Check() const {
  if (!(inlier_threshold > 0.0) || !std::isfinite(inlier_threshold)) {
    throw std::invalid_argument("RansacSim3Options.inlier_threshold must be finite and > 0");
  }
  if (max_iterations < 1) {
    throw std::invalid_argument("RansacSim3Options.max_iterations must be >= 1");
  }
  if (!(confidence > 0.0 && confidence < 1.0)) {
    throw std::invalid_argument("RansacSim3Options.confidence must be in (0, 1)");
  }
  if (min_num_inliers < 3) {
    throw std::invalid_argument("RansacSim3Options.min_num_inliers must be >= 3");
  }
}

std::optional<RansacSim3Result> EstimateSim3Ransac(const Eigen::Matrix3Xd& source, const Eigen::Matrix3Xd& target,
                                                   const RansacSim3Options& options) {
  options.Check();
  CHECK_EQ(source.cols(), target.cols()) << "EstimateSim3Ransac needs paired points";
  const int n = static_cast<int>(source.cols());
  if (n < options.min_num_inliers) {
    VLOG(1) << "RANSAC Sim3: " << n << " pairs, fewer than min_num_inliers";
    return std::nullopt;
  }
  std::mt19937_64 rng(options.seed);
  std::uniform_int_distribution<int> pick(0, n - 1);
  Eigen::Matrix3Xd sample_source(3, 3), sample_target(3, 3);
  const auto fit_sample = [&]() {
    int idx[3];
    idx[0] = pick(rng);
    do idx[1] = pick(rng);
    while (idx[1] == idx[0]);
    do idx[2] = pick(rng);
    while (idx[2] == idx[0] || idx[2] == idx[1]);
    for (int k = 0; k < 3; ++k) {
      sample_source.col(k) = source.col(idx[k]);
      sample_target.col(k) = target.col(idx[k]);
    }
    return EstimateSim3(sample_source, sample_target, options.with_scale);
  };
  const auto score = [&](const Sim3d& model) {
    return Evaluate(model, source, target, options.inlier_threshold, nullptr);
  };
  const RansacLoopOptions loop = {
      .max_iterations = options.max_iterations, .confidence = options.confidence, .sample_size = 3, .num_data = n};
  const RansacLoopResult<Sim3d, Score> found = RunRansacLoop<Sim3d, Score>(loop, fit_sample, score);
  RansacSim3Result result;
  result.num_iterations = found.iterations;
  result.termination =
      found.converged ? RansacSim3Result::Termination::kConverged : RansacSim3Result::Termination::kMaxIterations;
  Score best = found.score;
  if (!found.model || best.num_inliers < options.min_num_inliers) {
    VLOG(1) << "RANSAC Sim3: best model has " << best.num_inliers << " inliers of " << n;
    return std::nullopt;
  }
  const std::optional<Sim3d>& best_model = found.model;
  // Refit on the inliers by least squares until the inlier set is stable.
  std::vector<char> mask;
  Evaluate(*best_model, source, target, options.inlier_threshold, &mask);
  Sim3d model = *best_model;
  for (int refit = 0; refit < 5; ++refit) {
    const std::optional<Sim3d> refined =
        EstimateSim3(SelectColumns(source, mask), SelectColumns(target, mask), options.with_scale);
    if (!refined) break;
    std::vector<char> refined_mask;
    const Score refined_score = Evaluate(*refined, source, target, options.inlier_threshold, &refined_mask);
    if (refined_score.num_inliers < options.min_num_inliers) break;
    const bool changed = refined_mask != mask;
    model = *refined;
    best = refined_score;
    mask = std::move(refined_mask);
    if (!changed) break;
  }
  result.target_from_source = model;
  result.inlier_mask = std::move(mask);
  result.num_inliers = best.num_inliers;
  result.inlier_rmse = std::sqrt(best.sum_squared / std::max(1, best.num_inliers));
  return result;
}

}  // namespace gcasp
