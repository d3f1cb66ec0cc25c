// Refinement against depth on a box with known pose: a perturbed pose comes
// back, a turned one is re-aligned through the turns about y, and the
// summary says what happened.
#include "gcasp/refine/depth_refine.h"

#include <gtest/gtest.h>

#include <Eigen/Geometry>

#include "gcasp/mesh/triangle_mesh.h"
#include "support/visible_points.h"

namespace gcasp {
namespace {

const Eigen::Vector3d kSize(0.5, 0.7, 0.3);  // NOCS box, no symmetry but the box's own

Sim3d TruePose() {
  const Eigen::Quaterniond r(Eigen::AngleAxisd(0.6, Eigen::Vector3d(0.3, 1.0, 0.2).normalized()));
  return Sim3d(0.2, r, Eigen::Vector3d(0.05, -0.03, 0.8));
}

// Points of the box's faces that face the camera (at the origin).
Eigen::Matrix3Xd VisiblePoints(const TriangleMesh& mesh, const Sim3d& pose, int n) {
  return testing::PosedSurfacePoints(mesh, pose, n, 3);
}

double AngleDeg(const Sim3d& a, const Sim3d& b) {
  return Eigen::AngleAxisd(a.rotation.inverse() * b.rotation).angle() * 180.0 / 3.14159265358979;
}

TEST(RefinePoseToDepth, APerturbedPoseComesBack) {
  const TriangleMesh box = BoxMesh(kSize);
  const Sim3d truth = TruePose();
  const Eigen::Matrix3Xd points = VisiblePoints(box, truth, 3000);
  ASSERT_GT(points.cols(), 500);
  const Eigen::Quaterniond tilt(
      Eigen::AngleAxisd(4.0 * 3.14159265358979 / 180, Eigen::Vector3d(1, 0.5, -0.3).normalized()));
  const Sim3d start(truth.scale * 1.04, tilt * truth.rotation, truth.translation + Eigen::Vector3d(0.01, -0.005, 0.01));
  DepthRefineOptions options;
  options.max_iterations = 30;
  const DepthRefineResult r = RefinePoseToDepth(box, start, Category::kCan, points, nullptr, options);
  EXPECT_LT(AngleDeg(r.camera_from_object, truth), 0.3);
  EXPECT_LT((r.camera_from_object.translation - truth.translation).norm(), 1e-3);
  EXPECT_NEAR(r.camera_from_object.scale / truth.scale, 1.0, 3e-3);
  EXPECT_EQ(r.summary.hypothesis, 0);  // a can turns freely: no turns tried
  EXPECT_LT(r.summary.final_cost, 0.01 * r.summary.initial_cost);
  EXPECT_EQ(r.summary.num_points, options.max_points);
  EXPECT_GT(r.summary.num_inliers, options.max_points * 9 / 10);
  EXPECT_LT(r.summary.inlier_rmse_m, 5e-4);
  EXPECT_GT(r.summary.iterations, 0);
  EXPECT_FALSE(r.summary.stop_reason.empty());

  options.refine_scale = false;
  const DepthRefineResult fixed = RefinePoseToDepth(box, start, Category::kCan, points, nullptr, options);
  EXPECT_DOUBLE_EQ(fixed.camera_from_object.scale, start.scale);
}

// The box with a small box beside it on +x (a handle): no symmetry at all.
TriangleMesh BoxWithHandle() {
  TriangleMesh mesh = BoxMesh(kSize);
  TriangleMesh handle = BoxMesh(Eigen::Vector3d(0.12, 0.3, 0.12));
  handle.vertices.colwise() += Eigen::Vector3d(0.33, 0.0, 0.0);
  const Eigen::Index v = mesh.vertices.cols(), f = mesh.faces.cols();
  mesh.vertices.conservativeResize(3, v + handle.vertices.cols());
  mesh.vertices.rightCols(handle.vertices.cols()) = handle.vertices;
  mesh.faces.conservativeResize(3, f + handle.faces.cols());
  mesh.faces.rightCols(handle.faces.cols()) = handle.faces.array() + static_cast<int>(v);
  return mesh;
}

TEST(RefinePoseToDepth, TurnsAboutYFindTheHandleOnTheOtherSide) {
  const TriangleMesh mesh = BoxWithHandle();
  const Sim3d truth = TruePose();
  const Eigen::Matrix3Xd points = VisiblePoints(mesh, truth, 4000);
  const Eigen::Quaterniond half(Eigen::AngleAxisd(3.14159265358979, Eigen::Vector3d::UnitY()));
  const Sim3d start(truth.scale, truth.rotation * half, truth.translation);
  DepthRefineOptions options;
  options.max_iterations = 30;
  const DepthRefineResult turned = RefinePoseToDepth(mesh, start, Category::kMug, points, nullptr, options);
  EXPECT_EQ(turned.summary.hypothesis, 2);
  EXPECT_LT(AngleDeg(turned.camera_from_object, truth), 0.5);
  EXPECT_LT(turned.summary.inlier_rmse_m, 5e-4);
  options.try_turns = false;
  const DepthRefineResult stuck = RefinePoseToDepth(mesh, start, Category::kMug, points, nullptr, options);
  EXPECT_EQ(stuck.summary.hypothesis, 0);
  EXPECT_GT(AngleDeg(stuck.camera_from_object, truth), 90.0);
  EXPECT_GT(stuck.summary.final_cost, 2 * turned.summary.final_cost);
}

TEST(RefinePoseToDepth, NoPointsLeavesTheEstimate) {
  const Sim3d start = TruePose();
  const DepthRefineResult r = RefinePoseToDepth(BoxMesh(kSize), start, Category::kMug, Eigen::Matrix3Xd(3, 0), nullptr);
  EXPECT_EQ(r.summary.stop_reason, "no_points");
  EXPECT_EQ(r.camera_from_object.translation, start.translation);
}

TEST(DepthRefineOptions, ErrorsNameTheField) {
  DepthRefineOptions options;
  options.max_distance_m = options.huber_m;
  try {
    options.Check();
    FAIL();
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("max_distance_m"), std::string::npos);
  }
}

}  // namespace
}  // namespace gcasp
