#include "gcasp/eval/pose_error.h"

#include <cmath>
#include <random>

#include <gtest/gtest.h>
#include <Eigen/Geometry>

#include "support/poses.h"

namespace gcasp {
namespace {

using testing::Pose;

Eigen::Matrix3d Rot(double degrees, const Eigen::Vector3d& axis) {
  return Eigen::AngleAxisd(degrees * M_PI / 180.0, axis.normalized()).toRotationMatrix();
}

// An arbitrary base orientation, so that nothing is tested only at identity.
Eigen::Matrix3d Base() { return Rot(63.0, {0.3, -1.0, 0.4}); }

// acos near 0 and 180 degrees amplifies rounding: cos = 1 - 1e-16 is 8e-7 degrees.
constexpr double kNearZeroDeg = 1e-5;

TEST(PoseErrorTest, KnownRotationAboutX) {
  const Eigen::Vector3d t(0.1, 0.2, 0.8);
  const Eigen::Matrix4d gt = Pose(1.0, Base(), t);
  const Eigen::Matrix4d pred = Pose(1.0, Base() * Rot(10.0, Eigen::Vector3d::UnitX()), t);
  for (Category category : {Category::kCamera, Category::kLaptop}) {
    const PoseError e = ComputePoseError(pred, gt, category, true);
    EXPECT_NEAR(e.rotation_deg, 10.0, 1e-9);
    EXPECT_EQ(e.translation_cm, 0.0);
  }
  // A tilt about x moves the y axis by the same 10 degrees: symmetric
  // categories see it too.
  for (Category category : {Category::kBottle, Category::kBowl, Category::kCan}) {
    EXPECT_NEAR(ComputePoseError(pred, gt, category, true).rotation_deg, 10.0, 1e-9);
  }
  EXPECT_NEAR(ComputePoseError(pred, gt, Category::kMug, false).rotation_deg, 10.0, 1e-9);
}

TEST(PoseErrorTest, RotationAboutYIsInvisibleForSymmetricCategories) {
  const Eigen::Vector3d t(0.0, 0.0, 1.0);
  const Eigen::Matrix4d gt = Pose(0.3, Base(), t);
  const Eigen::Matrix4d pred = Pose(0.3, Base() * Rot(90.0, Eigen::Vector3d::UnitY()), t);
  for (Category category : {Category::kBottle, Category::kBowl, Category::kCan}) {
    EXPECT_NEAR(ComputePoseError(pred, gt, category, true).rotation_deg, 0.0, kNearZeroDeg);
  }
  EXPECT_NEAR(ComputePoseError(pred, gt, Category::kCamera, true).rotation_deg, 90.0, 1e-9);
  EXPECT_NEAR(ComputePoseError(pred, gt, Category::kLaptop, false).rotation_deg, 90.0, 1e-9);
}

TEST(PoseErrorTest, MugHandleVisibilityDecidesTheSymmetry) {
  const Eigen::Vector3d t(0.0, 0.0, 1.0);
  const Eigen::Matrix4d gt = Pose(0.2, Base(), t);
  const Eigen::Matrix4d pred = Pose(0.2, Base() * Rot(90.0, Eigen::Vector3d::UnitY()), t);
  EXPECT_NEAR(ComputePoseError(pred, gt, Category::kMug, /*handle_visible=*/true).rotation_deg, 90.0, 1e-9);
  EXPECT_NEAR(ComputePoseError(pred, gt, Category::kMug, /*handle_visible=*/false).rotation_deg, 0.0, kNearZeroDeg);
}

TEST(PoseErrorTest, SymmetricErrorIsTheAngleBetweenTheYAxes) {
  std::mt19937_64 rng(5);
  std::normal_distribution<double> normal;
  for (int k = 0; k < 20; ++k) {
    const Eigen::Matrix3d r_1 =
        Eigen::Quaterniond(normal(rng), normal(rng), normal(rng), normal(rng)).normalized().toRotationMatrix();
    const Eigen::Matrix3d r_2 =
        Eigen::Quaterniond(normal(rng), normal(rng), normal(rng), normal(rng)).normalized().toRotationMatrix();
    const double y_angle = std::acos(std::clamp(r_1.col(1).dot(r_2.col(1)), -1.0, 1.0)) * 180.0 / M_PI;
    const double full_angle = Eigen::AngleAxisd(r_1 * r_2.transpose()).angle() * 180.0 / M_PI;
    const Eigen::Matrix4d a = Pose(0.7, r_1, Eigen::Vector3d::Zero());
    const Eigen::Matrix4d b = Pose(1.3, r_2, Eigen::Vector3d::Zero());
    EXPECT_NEAR(ComputePoseError(a, b, Category::kCan, true).rotation_deg, y_angle, 1e-7) << k;
    EXPECT_NEAR(ComputePoseError(a, b, Category::kCamera, true).rotation_deg, full_angle, 1e-7) << k;
    // The angle is symmetric in its arguments and within [0, 180].
    EXPECT_NEAR(ComputePoseError(b, a, Category::kCamera, true).rotation_deg, full_angle, 1e-7) << k;
    EXPECT_LE(full_angle, 180.0);
  }
}

TEST(PoseErrorTest, HalfTurnIs180Degrees) {
  const Eigen::Matrix4d gt = Pose(1.0, Base(), Eigen::Vector3d::Zero());
  const Eigen::Matrix4d pred = Pose(1.0, Base() * Rot(180.0, Eigen::Vector3d::UnitZ()), Eigen::Vector3d::Zero());
  const double error = ComputePoseError(pred, gt, Category::kLaptop, true).rotation_deg;
  EXPECT_NEAR(error, 180.0, kNearZeroDeg);
  EXPECT_LE(error, 180.0);
  // Upside down about x flips y: 180 degrees for a symmetric category too.
  const Eigen::Matrix4d flipped = Pose(1.0, Base() * Rot(180.0, Eigen::Vector3d::UnitX()), Eigen::Vector3d::Zero());
  EXPECT_NEAR(ComputePoseError(flipped, gt, Category::kBottle, true).rotation_deg, 180.0, kNearZeroDeg);
}

TEST(PoseErrorTest, TranslationErrorInCentimetres) {
  const Eigen::Matrix4d gt = Pose(0.5, Base(), {0.1, 0.2, 0.9});
  const Eigen::Matrix4d pred = Pose(0.5, Base(), {0.13, 0.24, 0.9});  // (3, 4, 0) cm off
  const PoseError e = ComputePoseError(pred, gt, Category::kCamera, true);
  EXPECT_NEAR(e.translation_cm, 5.0, 1e-12);
  EXPECT_NEAR(e.rotation_deg, 0.0, kNearZeroDeg);
  EXPECT_NEAR(ComputePoseError(gt, pred, Category::kBottle, true).translation_cm, 5.0, 1e-12);
}

TEST(PoseErrorTest, ScaleDoesNotChangeTheRotationError) {
  const Eigen::Matrix3d r_pred = Base() * Rot(25.0, {1.0, 1.0, 0.0});
  const Eigen::Vector3d t(0.0, 0.0, 0.7);
  const double unscaled =
      ComputePoseError(Pose(1.0, r_pred, t), Pose(1.0, Base(), t), Category::kCamera, true).rotation_deg;
  EXPECT_NEAR(unscaled, 25.0, 1e-9);
  for (double s_pred : {0.05, 0.37, 3.0}) {
    for (double s_gt : {0.1, 2.0}) {
      const PoseError e = ComputePoseError(Pose(s_pred, r_pred, t), Pose(s_gt, Base(), t), Category::kCamera, true);
      EXPECT_NEAR(e.rotation_deg, unscaled, 1e-9) << s_pred << " " << s_gt;
      const PoseError sym = ComputePoseError(Pose(s_pred, r_pred, t), Pose(s_gt, Base(), t), Category::kBowl, true);
      EXPECT_NEAR(sym.rotation_deg,
                  ComputePoseError(Pose(1.0, r_pred, t), Pose(1.0, Base(), t), Category::kBowl, true).rotation_deg,
                  1e-9);
    }
  }
}

}  // namespace
}  // namespace gcasp
