#include "gcasp/refine/depth_refine.h"

#include <Eigen/Geometry>
#include <algorithm>
#include <chrono>
#include <cmath>
#include <numbers>
#include <numeric>
#include <random>
#include <stdexcept>
#include <vector>

#include "gcasp/raycast/closest_point_tree.h"
#include "gcasp/refine/refine_internal.h"

namespace gcasp {

namespace {

using refine_internal::RobustCost;
using refine_internal::RobustWeight;
using Vector7d = Eigen::Matrix<double, 7, 1>;
using Matrix7d = Eigen::Matrix<double, 7, 7>;

// d X / d theta for a point X = t + Y of the object, theta = (rotation
// about t, translation, log scale): [-[Y]x, I, Y].
Eigen::Matrix<double, 3, 7> PointJacobian(const Eigen::Vector3d& y) {
  Eigen::Matrix<double, 3, 7> j;
  j.block<3, 3>(0, 0) << 0, y.z(), -y.y(), -y.z(), 0, y.x(), y.y(), -y.x(), 0;
  j.block<3, 3>(0, 3).setIdentity();
  j.col(6) = y;
  return j;
}

// The cost of one pose and, when asked, its Gauss-Newton system.
struct Evaluation {
  double cost = 0.0;
  Matrix7d hessian = Matrix7d::Zero();
  Vector7d gradient = Vector7d::Zero();
  int inliers = 0, violations = 0;
  double inlier_sq = 0.0;
};

class RefineProblem {
 public:
  RefineProblem(const TriangleMesh& mesh, const Eigen::Matrix3Xd& points, const RgbdFrame* frame,
                const DepthRefineOptions& options)
      : points_(points), frame_(frame), options_(options) {
    tree_.AddMesh(mesh, 0);
    tree_.Build();
    if (frame && options.free_space_weight > 0 && options.free_space_samples > 0 && !frame->depth_m.empty()) {
      std::mt19937_64 rng(options.seed + 1);
      samples_ = mesh.SampleSurface(options.free_space_samples, rng);
    }
  }

  Evaluation Evaluate(const Sim3d& pose, bool with_system) const {
    Evaluation e;
    const Sim3d object_from_camera = pose.Inverse();
    const Eigen::Matrix3d rotation = pose.RotationMatrix();
    const double cap = options_.max_distance_m, huber = options_.huber_m;
    for (Eigen::Index i = 0; i < points_.cols(); ++i) {
      const Eigen::Vector3d p = points_.col(i);
      const auto closest = tree_.Closest(object_from_camera * p, 2.0 * cap / pose.scale);
      if (!closest) {
        e.cost += RobustCost(cap, huber, cap);
        continue;
      }
      const Eigen::Vector3d q = pose * closest->point;
      const double distance = (p - q).norm();
      if (distance >= cap) {
        e.cost += RobustCost(cap, huber, cap);
        continue;
      }
      const Eigen::Vector3d n = (rotation * closest->pseudo_normal).normalized();
      const double r = n.dot(p - q);
      e.cost += RobustCost(r, huber, cap);
      if (distance < huber) ++e.inliers, e.inlier_sq += distance * distance;
      if (!with_system) continue;
      const double w = RobustWeight(r, huber);
      const Eigen::Matrix<double, 1, 7> j = -n.transpose() * PointJacobian(q - pose.translation);
      e.hessian.noalias() += w * j.transpose() * j;
      e.gradient.noalias() += w * r * j.transpose();
    }
    AddFreeSpace(pose, with_system, e);
    return e;
  }

 private:
  // Surface samples in front of the observed depth: residual (sample depth
  // - (observed - margin)) < 0, weighted like a point.
  void AddFreeSpace(const Sim3d& pose, bool with_system, Evaluation& e) const {
    if (samples_.cols() == 0) return;
    const double weight = options_.free_space_weight, huber = options_.huber_m, cap = options_.max_distance_m;
    for (Eigen::Index i = 0; i < samples_.cols(); ++i) {
      const Eigen::Vector3d x = pose * Eigen::Vector3d(samples_.col(i));
      const std::optional<float> observed = refine_internal::ObservedDepthAt(*frame_, x);
      if (!observed) continue;
      const double r = x.z() - (*observed - options_.free_space_margin_m);
      if (r >= 0.0) continue;
      ++e.violations;
      e.cost += weight * RobustCost(r, huber, cap);
      if (!with_system) continue;
      const double w = weight * RobustWeight(r, huber);
      const Eigen::Matrix<double, 1, 7> j = PointJacobian(x - pose.translation).row(2);
      e.hessian.noalias() += w * j.transpose() * j;
      e.gradient.noalias() += w * r * j.transpose();
    }
  }

  ClosestPointTree tree_;
  const Eigen::Matrix3Xd& points_;
  const RgbdFrame* frame_;
  const DepthRefineOptions& options_;
  Eigen::Matrix3Xd samples_;
};

Sim3d Apply(const Sim3d& pose, const Vector7d& step) {
  return refine_internal::ApplyPoseStep(pose, step.head<3>(), step.segment<3>(3), step(6));
}

using Hypothesis = refine_internal::LmSolution<Sim3d, Evaluation>;

// Levenberg-Marquardt from `start`, rotation and scale held unless refined.
Hypothesis Solve(const RefineProblem& problem, const Sim3d& start, const DepthRefineOptions& options) {
  const auto held = [&](int k) { return (k < 3 && !options.refine_rotation) || (k == 6 && !options.refine_scale); };
  return refine_internal::LevenbergMarquardt(
      start, problem.Evaluate(start, true),
      [&](const Sim3d& pose, bool derivatives) { return problem.Evaluate(pose, derivatives); }, Apply, held,
      options.max_iterations, options.relative_tolerance);
}

}  // namespace

void DepthRefineOptions::Check() const {
  if (max_iterations < 1) throw std::invalid_argument("DepthRefineOptions.max_iterations must be >= 1");
  if (!(relative_tolerance >= 0)) throw std::invalid_argument("DepthRefineOptions.relative_tolerance must be >= 0");
  if (max_points < 0) throw std::invalid_argument("DepthRefineOptions.max_points must be >= 0");
  if (!(huber_m > 0)) throw std::invalid_argument("DepthRefineOptions.huber_m must be > 0");
  if (!(max_distance_m > huber_m)) throw std::invalid_argument("DepthRefineOptions.max_distance_m must be > huber_m");
  if (free_space_samples < 0) throw std::invalid_argument("DepthRefineOptions.free_space_samples must be >= 0");
  if (!(free_space_weight >= 0)) throw std::invalid_argument("DepthRefineOptions.free_space_weight must be >= 0");
  if (!(free_space_margin_m >= 0)) throw std::invalid_argument("DepthRefineOptions.free_space_margin_m must be >= 0");
  if (!(turn_cost_ratio > 0 && turn_cost_ratio <= 1)) {
    throw std::invalid_argument("DepthRefineOptions.turn_cost_ratio must be in (0, 1]");
  }
}

DepthRefineResult RefinePoseToDepth(const TriangleMesh& mesh_in_object, const Sim3d& camera_from_object,
                                    Category category, const Eigen::Matrix3Xd& points_in_camera, const RgbdFrame* frame,
                                    const DepthRefineOptions& options) {
  options.Check();
  mesh_in_object.Check();
  const auto start = std::chrono::steady_clock::now();
  DepthRefineResult result{camera_from_object, {}};
  DepthRefineSummary& s = result.summary;
  const Eigen::Matrix3Xd points = refine_internal::DrawColumns(points_in_camera, options.max_points, options.seed);
  s.num_points = static_cast<int>(points.cols());
  if (points.cols() == 0) {
    s.stop_reason = "no_points";
    return result;
  }
  const RefineProblem problem(mesh_in_object, points, frame, options);
  const Evaluation initial = problem.Evaluate(camera_from_object, false);
  s.initial_cost = initial.cost;
  s.initial_free_space_violations = initial.violations;

  Hypothesis best = Solve(problem, camera_from_object, options);
  const bool turns = options.try_turns && options.refine_rotation && Info(category).symmetry != Symmetry::kContinuousY;
  for (int k = 1; turns && k < 4; ++k) {
    const Eigen::Quaterniond yaw(Eigen::AngleAxisd(k * std::numbers::pi / 2, Eigen::Vector3d::UnitY()));
    const Sim3d turned(camera_from_object.scale, camera_from_object.rotation * yaw, camera_from_object.translation);
    Hypothesis h = Solve(problem, turned, options);
    const double bar = best.evaluation.cost * (s.hypothesis == 0 ? options.turn_cost_ratio : 1.0);
    if (h.evaluation.cost < bar) {
      best = std::move(h);
      s.hypothesis = k;
    }
  }
  result.camera_from_object = best.state;
  refine_internal::SummarizeSolution(best, s);
  s.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return result;
}

}  // namespace gcasp
