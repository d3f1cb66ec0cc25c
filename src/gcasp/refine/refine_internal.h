// Internal to src/gcasp/refine: what the pose and the joint refinement
// share.
#pragma once

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <cstdint>
#include <numeric>
#include <random>
#include <vector>

#include "gcasp/core/sim3.h"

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

}  // namespace gcasp::refine_internal
