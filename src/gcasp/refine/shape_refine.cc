#include "gcasp/refine/shape_refine.h"

#include <Eigen/Cholesky>
#include <Eigen/Eigenvalues>
#include <algorithm>
#include <chrono>
#include <cmath>
#include <limits>
#include <numbers>
#include <random>
#include <stdexcept>
#include <string>
#include <tuple>
#include <vector>

#include "gcasp/refine/refine_internal.h"

namespace gcasp {

namespace {

using refine_internal::RobustCost;
using refine_internal::RobustWeight;

constexpr int kPoseParameters = 7;  // rotation, translation, log scale
// NOCS shapes lie within +-kShapeExtent on each axis.
constexpr double kShapeExtent = 0.5;

// [Y]x, the cross-product matrix: [Y]x w = Y x w.
Eigen::Matrix3d Skew(const Eigen::Vector3d& y) {
  Eigen::Matrix3d m;
  m << 0, -y.z(), y.y(), y.z(), 0, -y.x(), -y.y(), y.x(), 0;
  return m;
}

// Points of the object's NOCS cube, placed by the estimate, that lie in
// front of the observed depth by more than the margin: the shape must not
// reach them. Fixed in the camera frame, so that the pose moves the shape
// away from them.
// On the rays of observed points (camera frame), between the margin and
// free_space_ray_depth_m in front of them: where a surface the points do
// not show would lie in front of them. Kept where inside the cube.
// Appends them to `samples` from column `*n` on.
void AddRaySamples(const Sim3d& camera_from_object, const Eigen::Matrix3Xd& points_in_camera,
                   const ShapeRefineOptions& options, Eigen::Matrix3Xd* samples, Eigen::Index* n) {
  std::mt19937_64 rng(options.seed + 2);
  std::uniform_int_distribution<Eigen::Index> pick(0, points_in_camera.cols() - 1);
  std::uniform_real_distribution<double> ahead(options.free_space_margin_m,
                                               std::max(options.free_space_ray_depth_m, options.free_space_margin_m));
  const Sim3d object_from_camera = camera_from_object.Inverse();
  for (int i = 0; i < options.free_space_ray_samples; ++i) {
    const Eigen::Vector3d p = points_in_camera.col(pick(rng));
    // Toward the camera by `ahead` in depth: the pixel's ray, scaled.
    const Eigen::Vector3d x = p * std::max(0.0, 1.0 - ahead(rng) / p.z());
    if ((object_from_camera * x).cwiseAbs().maxCoeff() <= options.free_space_extent) samples->col((*n)++) = x;
  }
}

Eigen::Matrix3Xd FreeSpaceSamples(const Sim3d& camera_from_object, const Eigen::Matrix3Xd& points_in_camera,
                                  const RgbdFrame* frame, const ShapeRefineOptions& options) {
  if (frame == nullptr || frame->depth_m.empty() || options.free_space_weight == 0) return {};
  const int on_rays = points_in_camera.cols() > 0 ? options.free_space_ray_samples : 0;
  Eigen::Matrix3Xd samples(3, options.free_space_samples + on_rays);
  Eigen::Index n = 0;
  std::mt19937_64 rng(options.seed + 1);
  std::uniform_real_distribution<double> uniform(-options.free_space_extent, options.free_space_extent);
  for (int i = 0; i < options.free_space_samples; ++i) {
    const Eigen::Vector3d x = camera_from_object * Eigen::Vector3d(uniform(rng), uniform(rng), uniform(rng));
    const std::optional<float> observed = refine_internal::ObservedDepthAt(*frame, x);
    if (observed && x.z() < *observed - options.free_space_margin_m) samples.col(n++) = x;
  }
  if (on_rays > 0) AddRaySamples(camera_from_object, points_in_camera, options, &samples, &n);
  return samples.leftCols(n);
}

// Whether one of the object's axes lies within `max_tilt_deg` of the
// plane's normal: the object stands or lies on a face of its box.
bool RestsOnAFace(const Sim3d& camera_from_object, const SupportPlane& plane, double max_tilt_deg) {
  const Eigen::Vector3d normal_in_object = camera_from_object.rotation.conjugate() * plane.normal_in_camera;
  return normal_in_object.cwiseAbs().maxCoeff() >= std::cos(max_tilt_deg * std::numbers::pi / 180.0);
}

// Where the optimiser stands: the pose, and z as z0 plus a step along the
// prior's directions, b - b0 in whitened units.
struct State {
  Sim3d pose;
  Eigen::VectorXd b;
};

struct Evaluation {
  double cost = 0.0;
  Eigen::MatrixXd hessian;
  Eigen::VectorXd gradient;
  int inliers = 0, violations = 0;
  double inlier_sq = 0.0;
  // scale * g_f at the support plane's contact point (NaN without one).
  double support_gap = std::numeric_limits<double>::quiet_NaN();
};

class ShapeProblem {
 public:
  ShapeProblem(const ShapeModel& model, const LatentPrior& prior, const LatentCode& z0, const Sim3d& start,
               Eigen::Matrix3Xd points, Eigen::Matrix3Xd free_space, const SupportPlane* support_plane,
               const ShapeRefineOptions& options)
      : model_(model),
        z0_(z0),
        points_(std::move(points)),
        free_(std::move(free_space)),
        support_(options.support_weight > 0 ? support_plane : nullptr),
        options_(options),
        start_(start) {
    const Eigen::Index all = prior.basis.cols();
    const Eigen::Index k =
        options.latent_components == 0 ? all : std::min<Eigen::Index>(options.latent_components, all);
    const Eigen::MatrixXd basis = prior.basis.leftCols(k).cast<double>();
    const Eigen::VectorXd stddev = prior.stddev.head(k).cast<double>();
    b0_ = (basis.transpose() * (z0 - prior.mean).cast<double>()).cwiseQuotient(stddev);
    // z = z0 + directions * (b - b0).
    directions_ = basis * stddev.asDiagonal();
    directions_float_ = directions_.cast<float>();
  }

  int NumParameters() const { return kPoseParameters + static_cast<int>(b0_.size()); }
  const Eigen::VectorXd& b0() const { return b0_; }

  LatentCode Latent(const State& s) const { return z0_ + (directions_ * (s.b - b0_)).cast<float>(); }

  // The cost at `s` and, with `derivatives`, its Gauss-Newton system.
  Evaluation Evaluate(const State& s, bool derivatives = true) const {
    if (!derivatives) return Cost(s);
    const int m = NumParameters();
    Evaluation e;
    e.hessian = Eigen::MatrixXd::Zero(m, m);
    e.gradient = Eigen::VectorXd::Zero(m);
    const LatentCode z = Latent(s);
    const Sim3d object_from_camera = s.pose.Inverse();
    // The points that pull: every surface point, and the free-space samples
    // inside the shape. Most samples are outside it (no cost, no pull), so
    // g_f alone sorts them first: the derivatives add a backward pass.
    std::vector<Eigen::Index> pulled;  // columns of points_, then n + columns of free_
    const Eigen::Index n = points_.cols();
    pulled.reserve(static_cast<size_t>(n + free_.cols()));
    for (Eigen::Index i = 0; i < n; ++i) pulled.push_back(i);
    if (free_.cols() > 0) {
      const Eigen::VectorXf free_sdf = model_.Sdf(z, (object_from_camera * free_).cast<float>());
      for (Eigen::Index i = 0; i < free_.cols(); ++i) {
        if (free_sdf(i) < 0.0f) pulled.push_back(n + i);
      }
    }
    const auto camera_point = [&](Eigen::Index k) { return k < n ? points_.col(k) : free_.col(k - n); };
    const Eigen::Index pulled_count = static_cast<Eigen::Index>(pulled.size());
    Eigen::Matrix3Xf x(3, pulled_count + (support_ ? 1 : 0));
    for (Eigen::Index i = 0; i < pulled_count; ++i) {
      x.col(i) = (object_from_camera * camera_point(pulled[i])).cast<float>();
    }
    const Eigen::Vector3d contact = support_ ? ContactPoint(s.pose) : Eigen::Vector3d::Zero();
    if (support_) x.col(pulled_count) = ContactQuery(contact).cast<float>();
    // d sdf / d b along the directions straight from g_f (K x N).
    const ShapeModel::SdfDerivatives g = model_.SdfWithDerivatives(z, x, directions_float_);
    const Eigen::Matrix3d rotation = s.pose.RotationMatrix();
    const Eigen::MatrixXd d_b = g.d_latent.cast<double>().transpose();
    const double huber = options_.huber_m, cap = options_.max_distance_m;
    Eigen::RowVectorXd j(m);
    for (Eigen::Index i = 0; i < pulled_count; ++i) {
      const bool surface = pulled[i] < n;
      const double r = s.pose.scale * g.sdf(i);
      if (!AddResidualCost(surface, r, e)) continue;
      const double weight = surface ? 1.0 : options_.free_space_weight;
      if (std::abs(r) >= cap) continue;  // truncated: no pull
      const Eigen::Vector3d grad = g.d_point.col(i).cast<double>();
      const Eigen::Vector3d normal = rotation * grad;  // d r / d p, camera frame
      const Eigen::Vector3d y = camera_point(pulled[i]) - s.pose.translation;
      j.head<3>() = normal.transpose() * Skew(y);
      j.segment<3>(3) = -normal.transpose();
      j(6) = s.pose.scale * (g.sdf(i) - grad.dot(x.col(i).cast<double>()));
      j.tail(m - kPoseParameters) = s.pose.scale * d_b.row(i);
      const double w = weight * RobustWeight(r, huber);
      e.hessian.selfadjointView<Eigen::Lower>().rankUpdate(j.transpose(), w);
      e.gradient.noalias() += w * r * j.transpose();
    }
    if (support_) AddContact(s.pose, contact, g, pulled_count, d_b, e);
    const Eigen::MatrixXd full = e.hessian.selfadjointView<Eigen::Lower>();
    e.hessian = full;
    AddPriors(s, e);
    return e;
  }

  // The cost alone (g_f without derivatives), as Evaluate counts it.
  Evaluation Cost(const State& s) const {
    Evaluation e;
    const Sim3d object_from_camera = s.pose.Inverse();
    const Eigen::Index n = points_.cols();
    const Eigen::Index m = n + free_.cols();
    Eigen::Matrix3Xf x(3, m + (support_ ? 1 : 0));
    x.leftCols(n) = (object_from_camera * points_).cast<float>();
    x.middleCols(n, free_.cols()) = (object_from_camera * free_).cast<float>();
    const Eigen::Vector3d contact = support_ ? ContactPoint(s.pose) : Eigen::Vector3d::Zero();
    if (support_) x.col(m) = ContactQuery(contact).cast<float>();
    const Eigen::VectorXf sdf = model_.Sdf(Latent(s), x);
    for (Eigen::Index i = 0; i < m; ++i) AddResidualCost(i < n, s.pose.scale * sdf(i), e);
    if (support_) AddContactCost(s.pose.scale * ContactDistance(contact, sdf(m), Eigen::Vector3d::Zero()).distance, e);
    AddPriors(s, e);
    return e;
  }

 private:
  const ShapeModel& model_;
  const LatentCode& z0_;
  Eigen::Matrix3Xd points_, free_;
  const SupportPlane* support_;  // nullptr: no contact term
  const ShapeRefineOptions& options_;

  // The support plane's point below the object's origin t, in the object's
  // frame: x_c = R^T (foot - t) / s = -(h / s) R^T n, h = the height of t.
  Eigen::Vector3d ContactPoint(const Sim3d& pose) const {
    return -(support_->Height(pose.translation) / pose.scale) *
           (pose.rotation.conjugate() * support_->normal_in_camera);
  }

  // Where g_f is asked about the contact point x_c: the point itself, or
  // the nearest point q of the cube the shapes lie in (g_f knows nothing of
  // space beyond it; an object well above the plane puts its contact point
  // there).
  static Eigen::Vector3d ContactQuery(const Eigen::Vector3d& contact) {
    return contact.cwiseMax(-kShapeExtent).cwiseMin(kShapeExtent);
  }

  // The contact's signed distance in NOCS units, F = g_f(q) + |x_c - q|,
  // and its gradient in x_c: g_f's along the axes where q = x_c, the unit
  // direction from q to x_c along the others.
  struct Contact {
    double distance;
    Eigen::Vector3d gradient;
  };
  static Contact ContactDistance(const Eigen::Vector3d& contact, double sdf_at_query,
                                 const Eigen::Vector3d& grad_at_query) {
    const Eigen::Vector3d beyond = contact - ContactQuery(contact);
    const double gap = beyond.norm();
    Contact c{sdf_at_query + gap, grad_at_query};
    for (int k = 0; k < 3; ++k) {
      if (beyond(k) != 0) c.gradient(k) = beyond(k) / gap;
    }
    return c;
  }

  void AddContactCost(double r, Evaluation& e) const {
    e.support_gap = r;
    e.cost += options_.support_weight * RobustCost(r, options_.huber_m, options_.max_distance_m);
  }

  // The contact residual r = s * F(x_c), g_f's column `column` of `g` at the
  // query point, into the cost and the Gauss-Newton system. The contact
  // point slides with t along the plane and turns with nothing:
  // d r / d omega = -h g^T [n]x, d r / d t = -(g . n) n^T (g = R grad F),
  // the scale's as a point's.
  void AddContact(const Sim3d& pose, const Eigen::Vector3d& contact, const ShapeModel::SdfDerivatives& g,
                  Eigen::Index column, const Eigen::MatrixXd& d_b, Evaluation& e) const {
    const Contact c = ContactDistance(contact, g.sdf(column), g.d_point.col(column).cast<double>());
    const double r = pose.scale * c.distance;
    AddContactCost(r, e);
    if (std::abs(r) >= options_.max_distance_m) return;  // truncated: no pull
    const Eigen::Vector3d& n = support_->normal_in_camera;
    const double h = support_->Height(pose.translation);
    const Eigen::Vector3d normal = pose.RotationMatrix() * c.gradient;
    Eigen::RowVectorXd j(NumParameters());
    j.head<3>() = -h * normal.transpose() * Skew(n);
    j.segment<3>(3) = -normal.dot(n) * n.transpose();
    j(6) = pose.scale * (c.distance - c.gradient.dot(contact));
    j.tail(j.size() - kPoseParameters) = pose.scale * d_b.row(column);
    const double w = options_.support_weight * RobustWeight(r, options_.huber_m);
    e.hessian.selfadjointView<Eigen::Lower>().rankUpdate(j.transpose(), w);
    e.gradient.noalias() += w * r * j.transpose();
  }
  // Adds the cost of a residual r (metres): a surface point's, counted as
  // an inlier within the Huber distance, or a free-space sample's inside
  // the shape (r < 0, a violation). False for a sample outside the shape:
  // as it should be, no cost and no pull.
  bool AddResidualCost(bool surface, double r, Evaluation& e) const {
    const double huber = options_.huber_m, cap = options_.max_distance_m;
    if (surface) {
      e.cost += RobustCost(r, huber, cap);
      if (std::abs(r) < huber) ++e.inliers, e.inlier_sq += r * r;
      return true;
    }
    if (r >= 0.0) return false;
    ++e.violations;
    e.cost += options_.free_space_weight * RobustCost(r, huber, cap);
    return true;
  }

  // The Gaussian prior on z's whitened coordinates, and the estimate's
  // translation and log scale, each a residual of its own (the rotation
  // step turns about the object's origin: t moves with dt alone). Adds to
  // the Gauss-Newton system only where Evaluate made one.
  void AddPriors(const State& s, Evaluation& e) const {
    const bool system = e.hessian.size() > 0;
    const int m = NumParameters();
    const double huber = options_.huber_m;
    const double prior = options_.latent_prior_weight * huber * huber;
    e.cost += 0.5 * prior * s.b.squaredNorm();
    if (system) {
      e.hessian.bottomRightCorner(m - kPoseParameters, m - kPoseParameters).diagonal().array() += prior;
      e.gradient.tail(m - kPoseParameters) += prior * s.b;
    }
    const Sim3d& pose = s.pose;
    if (options_.translation_prior_m > 0) {
      const double w = huber * huber / (options_.translation_prior_m * options_.translation_prior_m);
      const Eigen::Vector3d d = pose.translation - start_.translation;
      e.cost += 0.5 * w * d.squaredNorm();
      if (system) {
        e.hessian.block<3, 3>(3, 3).diagonal().array() += w;
        e.gradient.segment<3>(3) += w * d;
      }
    }
    if (options_.log_scale_prior > 0) {
      const double w = huber * huber / (options_.log_scale_prior * options_.log_scale_prior);
      const double d = std::log(pose.scale / start_.scale);
      e.cost += 0.5 * w * d * d;
      if (system) {
        e.hessian(6, 6) += w;
        e.gradient(6) += w * d;
      }
    }
  }

  Eigen::VectorXd b0_;
  Eigen::MatrixXd directions_;  // L x K
  Eigen::MatrixXf directions_float_;
  Sim3d start_;
};

State Apply(const State& s, const Eigen::VectorXd& step) {
  return {refine_internal::ApplyPoseStep(s.pose, step.head<3>(), step.segment<3>(3), step(6)),
          s.b + step.tail(step.size() - kPoseParameters)};
}

using Solution = refine_internal::LmSolution<State, Evaluation>;

// Levenberg-Marquardt from `start`; the parameters not refined are held.
Solution Solve(const ShapeProblem& problem, const State& start, Evaluation first, const ShapeRefineOptions& options) {
  const auto held = [&](int k) { return k < kPoseParameters ? !options.refine_pose : !options.refine_latent; };
  return refine_internal::LevenbergMarquardt(
      start, std::move(first), [&](const State& s, bool derivatives) { return problem.Evaluate(s, derivatives); },
      Apply, held, options.max_iterations, options.relative_tolerance);
}

}  // namespace

LatentPrior MakeLatentPrior(const ShapeModel& model) {
  const Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> eigen(model.LatentCovariance().cast<double>());
  const Eigen::VectorXd& values = eigen.eigenvalues();  // ascending
  const int dim = static_cast<int>(values.size());
  const double floor = 1e-9 * std::max(values(dim - 1), 1e-30);
  int kept = 0;
  while (kept < dim && values(dim - 1 - kept) > floor) ++kept;
  LatentPrior prior;
  prior.mean = model.LatentMean();
  prior.basis.resize(dim, kept);
  prior.stddev.resize(kept);
  for (int k = 0; k < kept; ++k) {
    prior.basis.col(k) = eigen.eigenvectors().col(dim - 1 - k).cast<float>();
    prior.stddev(k) = static_cast<float>(std::sqrt(values(dim - 1 - k)));
  }
  return prior;
}

void ShapeRefineOptions::Check() const {
  if (max_iterations < 1) throw std::invalid_argument("ShapeRefineOptions.max_iterations must be >= 1");
  if (!(relative_tolerance >= 0)) throw std::invalid_argument("ShapeRefineOptions.relative_tolerance must be >= 0");
  if (max_points < 0) throw std::invalid_argument("ShapeRefineOptions.max_points must be >= 0");
  if (!(huber_m > 0)) throw std::invalid_argument("ShapeRefineOptions.huber_m must be > 0");
  if (!(max_distance_m > huber_m)) throw std::invalid_argument("ShapeRefineOptions.max_distance_m must be > huber_m");
  if (free_space_samples < 0) throw std::invalid_argument("ShapeRefineOptions.free_space_samples must be >= 0");
  if (!(free_space_weight >= 0)) throw std::invalid_argument("ShapeRefineOptions.free_space_weight must be >= 0");
  if (!(free_space_margin_m >= 0)) throw std::invalid_argument("ShapeRefineOptions.free_space_margin_m must be >= 0");
  if (!(free_space_extent > 0)) throw std::invalid_argument("ShapeRefineOptions.free_space_extent must be > 0");
  if (free_space_ray_samples < 0) {
    throw std::invalid_argument("ShapeRefineOptions.free_space_ray_samples must be >= 0");
  }
  if (!(free_space_ray_depth_m >= 0)) {
    throw std::invalid_argument("ShapeRefineOptions.free_space_ray_depth_m must be >= 0");
  }
  if (!refine_latent && !refine_pose) {
    throw std::invalid_argument("ShapeRefineOptions.refine_latent and refine_pose are both off");
  }
  if (latent_components < 0) throw std::invalid_argument("ShapeRefineOptions.latent_components must be >= 0");
  if (!(latent_prior_weight >= 0)) throw std::invalid_argument("ShapeRefineOptions.latent_prior_weight must be >= 0");
  if (!(translation_prior_m >= 0)) throw std::invalid_argument("ShapeRefineOptions.translation_prior_m must be >= 0");
  if (!(log_scale_prior >= 0)) throw std::invalid_argument("ShapeRefineOptions.log_scale_prior must be >= 0");
  if (!(support_weight >= 0)) throw std::invalid_argument("ShapeRefineOptions.support_weight must be >= 0");
  if (!(support_max_tilt_deg >= 0 && support_max_tilt_deg <= 90)) {
    throw std::invalid_argument("ShapeRefineOptions.support_max_tilt_deg must be in [0, 90]");
  }
}

namespace {

void CheckLatentSizes(const ShapeModel& model, const LatentPrior& prior, const LatentCode& z, const char* caller) {
  const int dim = model.architecture().latent_dim;
  if (z.size() != dim || prior.mean.size() != dim || prior.basis.rows() != dim ||
      prior.basis.cols() != prior.stddev.size()) {
    throw std::invalid_argument(std::string(caller) + ": latent or prior not of the model's latent size " +
                                std::to_string(dim));
  }
}

// The refinement of z and `start` (the object in the frame the points, the
// free-space samples and the plane are in), filling `s`; returns the
// refined z and pose.
std::pair<LatentCode, Sim3d> RefineInOneFrame(const ShapeModel& model, const LatentPrior& prior, const LatentCode& z,
                                              const Sim3d& start, Eigen::Matrix3Xd points, Eigen::Matrix3Xd free_space,
                                              const SupportPlane* support_plane, const ShapeRefineOptions& options,
                                              DepthRefineSummary& s) {
  if (support_plane && !RestsOnAFace(start, *support_plane, options.support_max_tilt_deg)) support_plane = nullptr;
  const ShapeProblem problem(model, prior, z, start, std::move(points), std::move(free_space), support_plane, options);
  const State initial{start, problem.b0()};
  const Evaluation first = problem.Evaluate(initial);
  s.initial_cost = first.cost;
  s.initial_free_space_violations = first.violations;
  s.initial_support_gap_m = first.support_gap;
  const Solution best = Solve(problem, initial, first, options);
  s.latent_change = (best.state.b - problem.b0()).norm();
  s.final_support_gap_m = best.evaluation.support_gap;
  refine_internal::SummarizeSolution(best, s);
  return {problem.Latent(best.state), best.state.pose};
}

double SecondsSince(std::chrono::steady_clock::time_point start) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
}

}  // namespace

ShapeRefineResult RefineShapeToDepth(const ShapeModel& model, const LatentPrior& prior, const LatentCode& z,
                                     const Sim3d& camera_from_object, const Eigen::Matrix3Xd& points_in_camera,
                                     const RgbdFrame* frame, const SupportPlane* support_plane,
                                     const ShapeRefineOptions& options) {
  options.Check();
  CheckLatentSizes(model, prior, z, "RefineShapeToDepth");
  const auto start = std::chrono::steady_clock::now();
  ShapeRefineResult result{z, camera_from_object, {}};
  DepthRefineSummary& s = result.summary;
  Eigen::Matrix3Xd points = refine_internal::DrawColumns(points_in_camera, options.max_points, options.seed);
  s.num_points = static_cast<int>(points.cols());
  if (points.cols() == 0) {
    s.stop_reason = "no_points";
    return result;
  }
  Eigen::Matrix3Xd free_space = FreeSpaceSamples(camera_from_object, points_in_camera, frame, options);
  std::tie(result.z, result.camera_from_object) = RefineInOneFrame(
      model, prior, z, camera_from_object, std::move(points), std::move(free_space), support_plane, options, s);
  s.seconds = SecondsSince(start);
  return result;
}

ShapeViewsRefineResult RefineShapeToViews(const ShapeModel& model, const LatentPrior& prior, const LatentCode& z,
                                          const Sim3d& world_from_object, const std::vector<ShapeRefineView>& views,
                                          const SupportPlane* support_plane_in_world,
                                          const ShapeRefineOptions& options) {
  options.Check();
  CheckLatentSizes(model, prior, z, "RefineShapeToViews");
  if (views.empty()) throw std::invalid_argument("RefineShapeToViews: no views");
  const auto start = std::chrono::steady_clock::now();
  ShapeViewsRefineResult result{z, world_from_object, {}};
  DepthRefineSummary& s = result.summary;
  // Every view's points and free-space samples in the world's frame, each
  // view with draws of its own (view 0's are RefineShapeToDepth's).
  std::vector<Eigen::Matrix3Xd> points(views.size()), free_space(views.size());
  Eigen::Index num_points = 0, num_free = 0;
  for (size_t v = 0; v < views.size(); ++v) {
    const ShapeRefineView& view = views[v];
    ShapeRefineOptions view_options = options;
    view_options.seed = options.seed + 7919 * static_cast<uint64_t>(v);
    const Sim3d camera_from_object = view.world_from_camera.Inverse() * world_from_object;
    points[v] = view.world_from_camera *
                refine_internal::DrawColumns(view.points_in_camera, options.max_points, view_options.seed);
    free_space[v] =
        view.world_from_camera * FreeSpaceSamples(camera_from_object, view.points_in_camera, view.frame, view_options);
    num_points += points[v].cols();
    num_free += free_space[v].cols();
  }
  s.num_points = static_cast<int>(num_points);
  if (num_points == 0) {
    s.stop_reason = "no_points";
    return result;
  }
  Eigen::Matrix3Xd all_points(3, num_points), all_free(3, num_free);
  for (size_t v = 0, p = 0, f = 0; v < views.size(); p += points[v].cols(), f += free_space[v].cols(), ++v) {
    all_points.middleCols(p, points[v].cols()) = points[v];
    all_free.middleCols(f, free_space[v].cols()) = free_space[v];
  }
  std::tie(result.z, result.world_from_object) =
      RefineInOneFrame(model, prior, z, world_from_object, std::move(all_points), std::move(all_free),
                       support_plane_in_world, options, s);
  s.seconds = SecondsSince(start);
  return result;
}

SupportPlane TransformSupportPlane(const SupportPlane& plane, const Sim3d& b_from_a) {
  SupportPlane out = plane;
  out.normal_in_camera = b_from_a.rotation * plane.normal_in_camera;
  // A point x_a on the plane: n_a . x_a + d_a = 0; x_b = R x_a + t gives
  // n_b . x_b + d_a - n_b . t = 0.
  out.offset_m = plane.offset_m - out.normal_in_camera.dot(b_from_a.translation);
  return out;
}

}  // namespace gcasp
