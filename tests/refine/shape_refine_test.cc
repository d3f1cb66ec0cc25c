// Joint refinement of z and the pose through g_f, on the bundled mug model:
// a shape of the model comes back from a perturbed z and pose, z alone moves
// when the pose is held (from one side's points), and the free-space term
// alone pushes the shape out of space the depth shows empty.
#include "gcasp/refine/shape_refine.h"

#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <cmath>
#include <filesystem>

#include "gcasp/core/camera.h"
#include "gcasp/mesh/triangle_mesh.h"
#include "gcasp/shape/shape_mesh.h"
#include "gcasp/shape/shape_model.h"
#include "support/visible_points.h"

#ifndef GCASP_SOURCE_DIR
#error "GCASP_SOURCE_DIR must be defined"
#endif

namespace gcasp {
namespace {

namespace fs = std::filesystem;
constexpr double kPi = 3.14159265358979323846;

const ShapeModel& Mug() {
  static const ShapeModel model =
      ShapeModel::Load(ShapeModelDir(fs::path(GCASP_SOURCE_DIR) / "assets/models/shape", Category::kMug));
  return model;
}

// A solid shape (a mug's walls are thin: little of its volume to test
// free space with).
const ShapeModel& Can() {
  static const ShapeModel model =
      ShapeModel::Load(ShapeModelDir(fs::path(GCASP_SOURCE_DIR) / "assets/models/shape", Category::kCan));
  return model;
}

const LatentPrior& MugPrior() {
  static const LatentPrior prior = MakeLatentPrior(Mug());
  return prior;
}

Sim3d TruePose() {
  const Eigen::Quaterniond r(Eigen::AngleAxisd(2.4, Eigen::Vector3d(0.2, 1.0, -0.1).normalized()));
  return Sim3d(0.15, r, Eigen::Vector3d(0.03, -0.02, 0.7));
}

// z = mean + basis * diag(stddev) * b for the first coordinates given.
LatentCode LatentAt(const std::vector<float>& b) {
  const LatentPrior& p = MugPrior();
  LatentCode z = p.mean;
  for (size_t k = 0; k < b.size(); ++k) z += p.basis.col(static_cast<Eigen::Index>(k)) * p.stddev(k) * b[k];
  return z;
}

// Surface points of z's mesh, placed by `pose`; with `visible_only`, those
// on faces turned to the camera (at the origin): one side of the object, as
// a depth camera sees it.
Eigen::Matrix3Xd SurfacePoints(const LatentCode& z, const Sim3d& pose, int n, bool visible_only = true) {
  return testing::PosedSurfacePoints(ExtractLatentMesh(Mug(), z).mesh, pose, n, 5, visible_only);
}

// z's whitened coordinates along the first `k` directions.
Eigen::VectorXd Whitened(const LatentCode& z, int k) {
  const LatentPrior& p = MugPrior();
  return (p.basis.leftCols(k).transpose() * (z - p.mean)).cwiseQuotient(p.stddev.head(k)).cast<double>();
}

// RMS of g_f(z) at the points (metres, through the pose): how far they lie
// off the shape.
double RmsDistance(const LatentCode& z, const Sim3d& pose, const Eigen::Matrix3Xd& points_in_camera) {
  const Eigen::Matrix3Xf x =
      (pose.Inverse().ToMatrix() * points_in_camera.colwise().homogeneous()).topRows(3).cast<float>();
  return pose.scale * std::sqrt(Mug().Sdf(z, x).squaredNorm() / static_cast<double>(x.cols()));
}

double AngleDeg(const Sim3d& a, const Sim3d& b) {
  return Eigen::AngleAxisd(a.rotation.inverse() * b.rotation).angle() * 180.0 / kPi;
}

// A small frame whose depth is a wall at `depth_m` everywhere.
RgbdFrame WallFrame(double depth_m) {
  RgbdFrame frame;
  frame.intrinsics = {.width = 160, .height = 120, .fx = 150, .fy = 150, .cx = 80, .cy = 60};
  frame.depth_m = cv::Mat(120, 160, CV_32F, cv::Scalar(static_cast<float>(depth_m)));
  return frame;
}

TEST(MakeLatentPrior, OrthonormalDirectionsByDecreasingVariance) {
  const LatentPrior& p = MugPrior();
  ASSERT_EQ(p.mean.size(), Mug().architecture().latent_dim);
  ASSERT_GE(p.basis.cols(), 16);
  EXPECT_LT(
      (p.basis.transpose() * p.basis - Eigen::MatrixXf::Identity(p.basis.cols(), p.basis.cols())).cwiseAbs().maxCoeff(),
      1e-4);
  for (Eigen::Index k = 1; k < p.stddev.size(); ++k) EXPECT_LE(p.stddev(k), p.stddev(k - 1));
  // The directions span the covariance: u^T C u is the variance of each.
  const Eigen::MatrixXf c = Mug().LatentCovariance();
  for (int k = 0; k < 4; ++k) {
    EXPECT_NEAR(p.basis.col(k).dot(c * p.basis.col(k)), p.stddev(k) * p.stddev(k), 1e-3 * p.stddev(0) * p.stddev(0));
  }
}

TEST(SdfWithDerivatives, MatchesSdfAndFiniteDifferences) {
  const LatentCode z = LatentAt({0.5f, -0.3f});
  const Eigen::Matrix3Xf x = Eigen::Matrix3Xf::Random(3, 7) * 0.4f;
  const ShapeModel::SdfDerivatives d = Mug().SdfWithDerivatives(z, x);
  EXPECT_LT((d.sdf - Mug().Sdf(z, x)).cwiseAbs().maxCoeff(), 1e-5);
  const float h = 1e-3f;
  for (int axis = 0; axis < 3; ++axis) {
    Eigen::Matrix3Xf xp = x, xm = x;
    xp.row(axis).array() += h;
    xm.row(axis).array() -= h;
    const Eigen::VectorXf numeric = (Mug().Sdf(z, xp) - Mug().Sdf(z, xm)) / (2 * h);
    EXPECT_LT((numeric - d.d_point.row(axis).transpose()).cwiseAbs().maxCoeff(), 2e-2) << "axis " << axis;
  }
  const Eigen::VectorXf u = MugPrior().basis.col(0);
  const Eigen::VectorXf numeric = (Mug().Sdf(z + h * u, x) - Mug().Sdf(z - h * u, x)) / (2 * h);
  EXPECT_LT((numeric - d.d_latent.transpose() * u).cwiseAbs().maxCoeff(), 2e-2);
  // Along given directions: the same derivatives, projected.
  const Eigen::MatrixXf directions = MugPrior().basis.leftCols(3);
  const ShapeModel::SdfDerivatives along = Mug().SdfWithDerivatives(z, x, directions);
  ASSERT_EQ(along.d_latent.rows(), 3);
  EXPECT_LT((along.d_latent - directions.transpose() * d.d_latent).cwiseAbs().maxCoeff(), 1e-6);
  EXPECT_EQ(along.sdf, d.sdf);
  EXPECT_EQ(along.d_point, d.d_point);
  EXPECT_THROW(Mug().SdfWithDerivatives(z, x, Eigen::MatrixXf::Zero(5, 2)), std::invalid_argument);
}

TEST(RefineShapeToDepth, APerturbedShapeAndPoseComeBack) {
  const LatentCode z_true = LatentAt({1.0f, -0.8f, 0.6f});
  const Sim3d truth = TruePose();
  const Eigen::Matrix3Xd points = SurfacePoints(z_true, truth, 2000, /*visible_only=*/false);
  const LatentCode z_start = LatentAt({0.2f, 0.0f, 0.0f});
  const Eigen::Quaterniond tilt(Eigen::AngleAxisd(3.0 * kPi / 180, Eigen::Vector3d(1, 0.5, -0.3).normalized()));
  const Sim3d start(truth.scale * 1.03, tilt * truth.rotation,
                    truth.translation + Eigen::Vector3d(0.006, -0.004, 0.008));
  ShapeRefineOptions options;
  options.max_iterations = 20;
  // Clean points: the priors only bias the answer.
  options.translation_prior_m = options.log_scale_prior = 0;
  options.latent_prior_weight = 0.1;
  const ShapeRefineResult r = RefineShapeToDepth(Mug(), MugPrior(), z_start, start, points, nullptr, nullptr, options);

  EXPECT_LT(AngleDeg(r.camera_from_object, truth), 1.0);
  EXPECT_LT((r.camera_from_object.translation - truth.translation).norm(), 2e-3);
  EXPECT_NEAR(r.camera_from_object.scale / truth.scale, 1.0, 0.01);
  // The shape: half the way back to the truth or better, along the
  // directions it may move, and the points on its surface.
  const double start_error = (Whitened(z_start, 16) - Whitened(z_true, 16)).norm();
  EXPECT_LT((Whitened(r.z, 16) - Whitened(z_true, 16)).norm(), 0.5 * start_error);
  EXPECT_LT(RmsDistance(r.z, r.camera_from_object, points), 1e-3);
  EXPECT_GT(RmsDistance(z_start, start, points), 4e-3);
  EXPECT_GT(r.summary.latent_change, 0.3);
  EXPECT_LT(r.summary.final_cost, 0.1 * r.summary.initial_cost);
  EXPECT_EQ(r.summary.num_points, options.max_points);
  EXPECT_GT(r.summary.num_inliers, options.max_points * 9 / 10);
  EXPECT_GT(r.summary.iterations, 0);
  EXPECT_FALSE(r.summary.stop_reason.empty());
}

TEST(RefineShapeToDepth, HeldPoseMovesOnlyTheShape) {
  const LatentCode z_true = LatentAt({1.0f, -0.8f});
  const Sim3d truth = TruePose();
  const Eigen::Matrix3Xd points = SurfacePoints(z_true, truth, 4000);
  ShapeRefineOptions options;
  options.refine_pose = false;
  const LatentCode z_start = LatentAt({});
  const ShapeRefineResult r = RefineShapeToDepth(Mug(), MugPrior(), z_start, truth, points, nullptr, nullptr, options);
  EXPECT_EQ(r.camera_from_object.ToMatrix(), truth.ToMatrix());
  EXPECT_LT(RmsDistance(r.z, truth, points), 0.5 * RmsDistance(z_start, truth, points));
  // Along the directions left out, z does not move.
  const LatentPrior& p = MugPrior();
  const Eigen::VectorXf rest = p.basis.rightCols(p.basis.cols() - 16).transpose() * (r.z - z_start);
  EXPECT_LT(rest.cwiseAbs().maxCoeff(), 1e-4);
}

TEST(RefineShapeToDepth, FreeSpacePushesTheShapeBehindTheObservedDepth) {
  // The free-space term alone: the depth shows a wall through the object's
  // centre (its front half is where the depth says there is nothing), the
  // one observed point lies far from the shape (truncated: no pull), and the
  // shape is held. The pose must go back until the shape is behind the
  // wall, to within the margin.
  const LatentCode z = Can().LatentMean();
  const LatentPrior prior = MakeLatentPrior(Can());
  const Sim3d start = TruePose();
  const RgbdFrame frame = WallFrame(start.translation.z());
  const Eigen::Matrix3Xd far_point = Eigen::Vector3d(0.5, 0.4, 1.2);
  ShapeRefineOptions options;
  options.refine_latent = false;
  options.translation_prior_m = options.log_scale_prior = 0;
  options.free_space_samples = 3000;
  options.max_iterations = 30;
  const ShapeRefineResult with = RefineShapeToDepth(Can(), prior, z, start, far_point, &frame, nullptr, options);
  EXPECT_GT(with.summary.initial_free_space_violations, 50);
  EXPECT_LT(with.summary.final_free_space_violations, with.summary.initial_free_space_violations / 10);
  // What of the shape was in front of the wall, less the margin, is gone
  // but for what fits between the samples (~1.1 cm apart): its nearest
  // vertex was 4 cm in front of the wall.
  const TriangleMesh mesh = ExtractLatentMesh(Can(), z).mesh;
  auto nearest = [&](const Sim3d& pose) {
    double z_min = 1e9;
    for (Eigen::Index i = 0; i < mesh.vertices.cols(); ++i) {
      z_min = std::min(z_min, (pose * Eigen::Vector3d(mesh.vertices.col(i))).z());
    }
    return z_min;
  };
  const double wall = start.translation.z();
  EXPECT_LT(nearest(start), wall - 0.035);
  EXPECT_GT(nearest(with.camera_from_object), wall - options.free_space_margin_m - 0.011);
  EXPECT_LT(nearest(with.camera_from_object), wall);
  // Without the depth nothing pulls: the estimate stays.
  const ShapeRefineResult without = RefineShapeToDepth(Can(), prior, z, start, far_point, nullptr, nullptr, options);
  EXPECT_EQ(without.summary.initial_free_space_violations, 0);
  EXPECT_EQ(without.summary.stop_reason, "no_improvement");
  EXPECT_EQ(without.camera_from_object.ToMatrix(), start.ToMatrix());
}

TEST(RefineShapeToDepth, FreeSpaceOnTheRaysOfThePointsAlone) {
  // As above, with the cube's samples off: the observed points lie on the
  // wall where the shape stands in front of it, and only the samples on
  // their rays (up to 5 cm in front) say that the space there is free.
  const LatentCode z = Can().LatentMean();
  const LatentPrior prior = MakeLatentPrior(Can());
  const Sim3d start = TruePose();
  const double wall = start.translation.z();
  const RgbdFrame frame = WallFrame(wall);
  Eigen::Matrix3Xd on_wall(3, 400);
  for (int i = 0; i < 400; ++i) {
    on_wall.col(i) = start.translation + Eigen::Vector3d(0.004 * (i % 20) - 0.04, 0.004 * (i / 20) - 0.04, 0.0);
  }
  ShapeRefineOptions options;
  options.refine_latent = false;
  options.translation_prior_m = options.log_scale_prior = 0;
  options.free_space_samples = 0;
  options.free_space_ray_samples = 2000;
  options.max_iterations = 30;
  const ShapeRefineResult r = RefineShapeToDepth(Can(), prior, z, start, on_wall, &frame, nullptr, options);
  EXPECT_GT(r.summary.initial_free_space_violations, 100);
  EXPECT_LT(r.summary.final_free_space_violations, r.summary.initial_free_space_violations / 10);
  EXPECT_GT(r.camera_from_object.translation.z(), start.translation.z() + 0.02);  // pushed back, behind the wall
  options.free_space_ray_samples = 0;
  EXPECT_EQ(RefineShapeToDepth(Can(), prior, z, start, on_wall, &frame, nullptr, options)
                .summary.initial_free_space_violations,
            0);
}

TEST(RefineShapeToDepth, TheContactPutsAFloatingObjectOnItsPlane) {
  // A can standing on a tilted table, seen only on a band of its side (the
  // band says nothing of its height), its estimate 2 cm above the table:
  // the contact term brings it down onto the table against the estimate's
  // translation prior (1 cm); without the plane the prior holds it where it
  // was, a plane 5 cm below it (beyond max_distance_m) does not pull, and a
  // tilted estimate has no contact.
  const LatentCode z = Can().LatentMean();
  const LatentPrior prior = MakeLatentPrior(Can());
  const TriangleMesh mesh = ExtractLatentMesh(Can(), z).mesh;
  const double y_min = mesh.vertices.row(1).minCoeff(), y_max = mesh.vertices.row(1).maxCoeff();
  SupportPlane plane;
  plane.normal_in_camera = Eigen::Vector3d(0.1, -0.8, -0.6).normalized();
  Eigen::Matrix3d r;
  r.col(1) = plane.normal_in_camera;  // upright: the can's y along the table's normal
  r.col(0) = (Eigen::Vector3d::UnitX() - r.col(1).dot(Eigen::Vector3d::UnitX()) * r.col(1)).normalized();
  r.col(2) = r.col(0).cross(r.col(1));
  const Sim3d truth(0.15, Eigen::Quaterniond(r), Eigen::Vector3d(0.0, 0.05, 0.7));
  plane.offset_m = -(plane.normal_in_camera.dot(truth.translation) + truth.scale * y_min);  // its bottom on the table
  ASSERT_GT(plane.offset_m, 0);
  const Eigen::Matrix3Xd seen = testing::PosedSurfacePoints(mesh, truth, 4000, 9);
  Eigen::Matrix3Xd band(3, seen.cols());
  Eigen::Index k = 0;
  for (Eigen::Index i = 0; i < seen.cols(); ++i) {
    const double y = (truth.Inverse() * Eigen::Vector3d(seen.col(i))).y();
    if (y > y_min + 0.35 * (y_max - y_min) && y < y_max - 0.25 * (y_max - y_min)) band.col(k++) = seen.col(i);
  }
  band.conservativeResize(3, k);
  ASSERT_GT(k, 300);
  ShapeRefineOptions options;
  options.refine_latent = false;
  options.max_iterations = 20;
  const auto lifted = [&](double up) {
    return Sim3d(truth.scale, truth.rotation, truth.translation + up * plane.normal_in_camera);
  };
  const auto height_error = [&](const Sim3d& pose) {
    return plane.normal_in_camera.dot(pose.translation - truth.translation);
  };
  const ShapeRefineResult on = RefineShapeToDepth(Can(), prior, z, lifted(0.02), band, nullptr, &plane, options);
  EXPECT_NEAR(on.summary.initial_support_gap_m, 0.02, 0.003);
  EXPECT_LT(std::abs(on.summary.final_support_gap_m), 0.002);
  EXPECT_LT(std::abs(height_error(on.camera_from_object)), 0.003);
  EXPECT_LT(AngleDeg(on.camera_from_object, truth), 1.0);
  EXPECT_NEAR(on.camera_from_object.scale, truth.scale, 0.003);
  const ShapeRefineResult off = RefineShapeToDepth(Can(), prior, z, lifted(0.02), band, nullptr, nullptr, options);
  EXPECT_TRUE(std::isnan(off.summary.final_support_gap_m));
  EXPECT_GT(height_error(off.camera_from_object), 0.015);
  SupportPlane below = plane;  // 5 cm below the can (it stands on something else)
  below.offset_m += 0.05;
  const ShapeRefineResult far = RefineShapeToDepth(Can(), prior, z, truth, band, nullptr, &below, options);
  EXPECT_GT(far.summary.initial_support_gap_m, 0.045);
  EXPECT_LT(std::abs(height_error(far.camera_from_object)), 0.002);
  // Tilted 25° on the plane, the estimate rests on no face of its box: no
  // contact (it would touch on an edge, not below its origin).
  const Sim3d tilted(truth.scale, Eigen::AngleAxisd(25 * kPi / 180, r.col(0)) * truth.rotation,
                     lifted(0.02).translation);
  const ShapeRefineResult edge = RefineShapeToDepth(Can(), prior, z, tilted, band, nullptr, &plane, options);
  EXPECT_TRUE(std::isnan(edge.summary.initial_support_gap_m));
  options.support_max_tilt_deg = 30;
  EXPECT_FALSE(std::isnan(
      RefineShapeToDepth(Can(), prior, z, tilted, band, nullptr, &plane, options).summary.initial_support_gap_m));
}

// One view at the world's origin: the single-frame refinement, bit for bit
// (with the depth's free space and the points' draw).
TEST(RefineShapeToViews, OneViewAtTheOriginIsRefineShapeToDepth) {
  const LatentCode z = Can().LatentMean();
  const LatentPrior prior = MakeLatentPrior(Can());
  const Sim3d start = TruePose();
  const RgbdFrame frame = WallFrame(start.translation.z());
  const Eigen::Matrix3Xd points =
      testing::PosedSurfacePoints(ExtractLatentMesh(Can(), z).mesh, start, 800, 5, /*visible_only=*/true);
  const ShapeRefineResult one = RefineShapeToDepth(Can(), prior, z, start, points, &frame, nullptr);
  const ShapeViewsRefineResult views = RefineShapeToViews(Can(), prior, z, start, {{points, &frame, Sim3d()}}, nullptr);
  EXPECT_EQ(views.world_from_object.ToMatrix(), one.camera_from_object.ToMatrix());
  EXPECT_EQ(views.z, one.z);
  EXPECT_EQ(views.summary.final_cost, one.summary.final_cost);
  EXPECT_GT(one.summary.initial_free_space_violations, 0);
  EXPECT_EQ(views.summary.initial_free_space_violations, one.summary.initial_free_space_violations);
  EXPECT_THROW(RefineShapeToViews(Can(), prior, z, start, {}, nullptr), std::invalid_argument);
}

// Two cameras on opposite sides of a mug, each seeing its own half: one z
// and one pose against both halves (each in its own camera's frame) fit
// the whole shape, better than either half alone fits it.
TEST(RefineShapeToViews, TwoSidesFitTheWholeShape) {
  const LatentCode z_true = LatentAt({1.0f, -0.8f, 0.6f});
  const Sim3d world_from_object = TruePose();  // the world: camera a's frame
  // Camera b looks at the object's origin from the other side, 0.7 m away.
  const Eigen::Vector3d centre = world_from_object.translation;
  const Sim3d b_from_world = CameraLookAt(centre + Eigen::Vector3d(0.3, -0.2, 0.6), centre, Eigen::Vector3d(0, -1, 0));
  const Sim3d world_from_b = b_from_world.Inverse();
  const Eigen::Matrix3Xd points_a = SurfacePoints(z_true, world_from_object, 1500);
  const Eigen::Matrix3Xd points_b = SurfacePoints(z_true, b_from_world * world_from_object, 1500);
  const Eigen::Matrix3Xd all_in_world = SurfacePoints(z_true, world_from_object, 3000, /*visible_only=*/false);
  const LatentCode z_start = LatentAt({0.0f, 0.0f, 0.0f});
  const Sim3d start(world_from_object.scale * 1.03,
                    Eigen::Quaterniond(Eigen::AngleAxisd(0.05, Eigen::Vector3d::UnitY())) * world_from_object.rotation,
                    world_from_object.translation + Eigen::Vector3d(0.005, -0.004, 0.006));
  ShapeRefineOptions options;
  options.max_iterations = 20;
  options.latent_prior_weight = 0.1;
  options.translation_prior_m = options.log_scale_prior = 0;
  const ShapeViewsRefineResult both =
      RefineShapeToViews(Mug(), MugPrior(), z_start, start,
                         {{points_a, nullptr, Sim3d()}, {points_b, nullptr, world_from_b}}, nullptr, options);
  const ShapeViewsRefineResult a_alone =
      RefineShapeToViews(Mug(), MugPrior(), z_start, start, {{points_a, nullptr, Sim3d()}}, nullptr, options);
  EXPECT_EQ(both.summary.num_points, 2 * options.max_points);
  EXPECT_LT(AngleDeg(both.world_from_object, world_from_object), 1.0);
  EXPECT_LT((both.world_from_object.translation - world_from_object.translation).norm(), 2e-3);
  EXPECT_NEAR(both.world_from_object.scale / world_from_object.scale, 1.0, 0.01);
  const double rms_both = RmsDistance(both.z, both.world_from_object, all_in_world);
  const double rms_a = RmsDistance(a_alone.z, a_alone.world_from_object, all_in_world);
  EXPECT_LT(rms_both, 1e-3);
  EXPECT_LT(rms_both, 0.8 * rms_a);
  EXPECT_LT((Whitened(both.z, 16) - Whitened(z_true, 16)).norm(),
            (Whitened(a_alone.z, 16) - Whitened(z_true, 16)).norm());
}

// A plane moved to another frame keeps every point's height.
TEST(TransformSupportPlane, KeepsHeights) {
  SupportPlane plane;
  plane.normal_in_camera = Eigen::Vector3d(0.1, -0.9, -0.3).normalized();
  plane.offset_m = 0.4;
  const Sim3d b_from_a(1.0, Eigen::Quaterniond(Eigen::AngleAxisd(0.7, Eigen::Vector3d(1, 2, 3).normalized())),
                       Eigen::Vector3d(0.2, -0.1, 0.5));
  const SupportPlane in_b = TransformSupportPlane(plane, b_from_a);
  for (const Eigen::Vector3d& x : {Eigen::Vector3d(0, 0, 1), Eigen::Vector3d(0.3, 0.2, 0.6)}) {
    EXPECT_NEAR(in_b.Height(b_from_a * x), plane.Height(x), 1e-12);
  }
}

TEST(RefineShapeToDepth, NoPointsLeavesTheEstimate) {
  const LatentCode z = LatentAt({0.3f});
  const ShapeRefineResult r = RefineShapeToDepth(Mug(), MugPrior(), z, TruePose(), Eigen::Matrix3Xd(3, 0), nullptr,
                                                 nullptr, ShapeRefineOptions{});
  EXPECT_EQ(r.summary.stop_reason, "no_points");
  EXPECT_EQ(r.z, z);
  EXPECT_EQ(r.camera_from_object.ToMatrix(), TruePose().ToMatrix());
}

TEST(ShapeRefineOptions, CheckNamesTheField) {
  ShapeRefineOptions o;
  o.refine_latent = o.refine_pose = false;
  EXPECT_THROW(
      {
        try {
          o.Check();
        } catch (const std::invalid_argument& e) {
          EXPECT_NE(std::string(e.what()).find("refine_latent"), std::string::npos);
          throw;
        }
      },
      std::invalid_argument);
  o = {};
  o.max_distance_m = o.huber_m;
  EXPECT_THROW(o.Check(), std::invalid_argument);
  o = {};
  o.support_weight = -1;
  EXPECT_THROW(o.Check(), std::invalid_argument);
  o = {};
  o.support_max_tilt_deg = 91;
  EXPECT_THROW(o.Check(), std::invalid_argument);
  LatentPrior wrong = MugPrior();
  wrong.mean.resize(3);
  EXPECT_THROW(
      RefineShapeToDepth(Mug(), wrong, MugPrior().mean, TruePose(), Eigen::Matrix3Xd::Zero(3, 5), nullptr, nullptr),
      std::invalid_argument);
}

}  // namespace
}  // namespace gcasp
