// Internal to src/gcasp/refine: what the pose and the joint refinement
// share.
#pragma once

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <cstdint>
#include <numeric>
#include <optional>
#include <random>
#include <string>
#include <utility>
#include <vector>

#include "gcasp/core/frame.h"
#include "gcasp/core/sim3.h"
#include "gcasp/refine/depth_refine.h"

namespace gcasp::refine_internal {

// The truncated Huber cost of a residual: quadratic up to `huber`, linear
// after, constant from `cap` on.
inline double RobustCost(double r, double huber, double cap) {
  const double a = std::min(std::abs(r), cap);
  return a <= huber ? 0.5 * a * a : huber * (a - 0.5 * huber);
}

// The IRLS weight of a residual below the cap (Huber's).
inline double RobustWeight(double r, double huber) { return std::abs(r) <= huber ? 1.0 : huber / std::abs(r); }

// The pose after a step (rotation vector about the object's origin in the
// camera frame, translation, log scale): p = t + dt + s e^sigma exp(omega) R x.
inline Sim3d ApplyPoseStep(const Sim3d& pose, const Eigen::Vector3d& omega, const Eigen::Vector3d& translation,
                           double log_scale) {
  const double angle = omega.norm();
  const Eigen::Quaterniond turn =
      angle > 0 ? Eigen::Quaterniond(Eigen::AngleAxisd(angle, omega / angle)) : Eigen::Quaterniond::Identity();
  return Sim3d(pose.scale * std::exp(log_scale), (turn * pose.rotation).normalized(), pose.translation + translation);
}

// The observed depth (metres) of the pixel a camera-frame point projects
// into (pixel centres are at integer coordinates: the nearest one); nothing
// for a point behind the camera, outside the image or on a pixel without
// depth.
inline std::optional<float> ObservedDepthAt(const RgbdFrame& frame, const Eigen::Vector3d& point_in_camera) {
  if (point_in_camera.z() <= 1e-3) return std::nullopt;
  const Intrinsics& k = frame.intrinsics;
  const Eigen::Vector2d pixel = k.Project(point_in_camera);
  const int u = static_cast<int>(std::floor(pixel.x() + 0.5)), v = static_cast<int>(std::floor(pixel.y() + 0.5));
  if (u < 0 || v < 0 || u >= k.width || v >= k.height) return std::nullopt;
  const float observed = frame.depth_m.at<float>(v, u);
  if (observed <= 0.0f) return std::nullopt;
  return observed;
}

// At most `max_columns` columns of `points` (0: all), a fixed draw of `seed`.
inline Eigen::Matrix3Xd DrawColumns(const Eigen::Matrix3Xd& points, int max_columns, uint64_t seed) {
  if (max_columns <= 0 || points.cols() <= max_columns) return points;
  std::vector<Eigen::Index> order(static_cast<size_t>(points.cols()));
  std::iota(order.begin(), order.end(), 0);
  std::mt19937_64 rng(seed);
  std::shuffle(order.begin(), order.end(), rng);
  Eigen::Matrix3Xd drawn(3, max_columns);
  for (int i = 0; i < max_columns; ++i) drawn.col(i) = points.col(order[static_cast<size_t>(i)]);
  return drawn;
}

// Where Levenberg-Marquardt stopped: the last accepted state and its
// evaluation, the steps taken (rejected ones included), and why
// ("converged", "max_iterations" or "no_improvement").
template <typename State, typename Evaluation>
struct LmSolution {
  State state;
  Evaluation evaluation;
  int iterations = 0;
  std::string stop_reason = "max_iterations";
};

// Levenberg-Marquardt from `start`, whose evaluation is `first`.
// `evaluate(state, derivatives)` returns an Evaluation with `cost` and,
// when `derivatives`, the Gauss-Newton `hessian` and `gradient` (Eigen, one
// row per parameter; the last step's candidate needs none); `apply(state,
// step)` the state after a step; parameters k with held(k) stay. Stops when
// a step lowers the cost by less than relative_tolerance of it, or when the
// damping grows past 1e6 without an accepted step.
template <typename State, typename Evaluation, typename Evaluate, typename Apply, typename Held>
LmSolution<State, Evaluation> LevenbergMarquardt(const State& start, Evaluation first, const Evaluate& evaluate,
                                                 const Apply& apply, const Held& held, int max_iterations,
                                                 double relative_tolerance) {
  LmSolution<State, Evaluation> h{start, std::move(first)};
  double lambda = 1e-3;
  bool improved = false;
  for (h.iterations = 0; h.iterations < max_iterations; ++h.iterations) {
    auto a = h.evaluation.hessian;
    auto b = (-h.evaluation.gradient).eval();
    for (Eigen::Index k = 0; k < b.size(); ++k) {
      if (!held(static_cast<int>(k))) continue;
      a.row(k).setZero();
      a.col(k).setZero();
      a(k, k) = 1.0;
      b(k) = 0.0;
    }
    a.diagonal() += lambda * (a.diagonal().array() + 1e-9).matrix();
    const auto step = a.ldlt().solve(b).eval();
    const State candidate = apply(h.state, step);
    Evaluation e = evaluate(candidate, h.iterations + 1 < max_iterations);
    if (e.cost < h.evaluation.cost) {
      const double gain = (h.evaluation.cost - e.cost) / std::max(h.evaluation.cost, 1e-12);
      h.state = candidate;
      h.evaluation = std::move(e);
      improved = true;
      lambda = std::max(lambda / 3.0, 1e-7);
      if (gain < relative_tolerance) {
        h.stop_reason = "converged";
        ++h.iterations;
        return h;
      }
    } else {
      lambda *= 10.0;
      if (lambda > 1e6) {
        h.stop_reason = improved ? "converged" : "no_improvement";
        return h;
      }
    }
  }
  return h;
}

// The summary's fields of the kept solution: steps, final cost, why it
// stopped, inliers and their RMS, free-space violations.
template <typename State, typename Evaluation>
void SummarizeSolution(const LmSolution<State, Evaluation>& best, DepthRefineSummary& s) {
  s.iterations = best.iterations;
  s.final_cost = best.evaluation.cost;
  s.stop_reason = best.stop_reason;
  s.num_inliers = best.evaluation.inliers;
  s.inlier_rmse_m = best.evaluation.inliers ? std::sqrt(best.evaluation.inlier_sq / best.evaluation.inliers) : 0.0;
  s.final_free_space_violations = best.evaluation.violations;
}

}  // namespace gcasp::refine_internal
