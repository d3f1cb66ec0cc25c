#include "gcasp/segment/segment_input.h"

#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <algorithm>
#include <map>

namespace gcasp {
namespace {

// A cloud of `n` points uniform in a ball of radius 0.1 m around `center`.
Eigen::Matrix3Xd Ball(const Eigen::Vector3d& center, int n, uint64_t seed) {
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> u(-1, 1);
  Eigen::Matrix3Xd points(3, n);
  for (int i = 0; i < n;) {
    const double x = u(rng), y = u(rng), z = u(rng);
    if (x * x + y * y + z * z > 1) continue;
    points.col(i++) = center + 0.1 * Eigen::Vector3d(x, y, z);
  }
  return points;
}

TEST(CloudFrame, IsCentredOnTheMedianAlongTheRayScaledByTheNinetiethPercentile) {
  const Eigen::Vector3d center(0.3, -0.2, 1.2);
  const CloudFrame frame = ComputeCloudFrame(Ball(center, 4000, 1));
  EXPECT_LT((frame.center_in_camera - center).norm(), 0.006);
  EXPECT_LT((frame.cloud_from_camera.row(2).transpose() - center.normalized()).norm(), 0.005);
  EXPECT_NEAR((frame.cloud_from_camera * frame.cloud_from_camera.transpose() - Eigen::Matrix3d::Identity()).norm(), 0,
              1e-12);
  EXPECT_NEAR(frame.cloud_from_camera.determinant(), 1.0, 1e-12);
  // The x axis stays in the plane of the camera's x and the ray, so the
  // frame's y axis is normal to the camera's x.
  EXPECT_NEAR(frame.cloud_from_camera(1, 0), 0.0, 1e-12);
  EXPECT_GT(frame.cloud_from_camera(0, 0), 0.9);
  // The 90th percentile radius of a uniform ball is 0.9^(1/3) of its radius.
  EXPECT_NEAR(frame.scale, 0.1 * std::cbrt(0.9), 0.002);
}

TEST(CloudFrame, ALooseMaskMovesNeitherCentreNorScaleMuch) {
  // 8 % of the points are a wall 2 m behind the object.
  Eigen::Matrix3Xd points = Ball(Eigen::Vector3d(0, 0, 1), 1000, 2);
  Eigen::Matrix3Xd wall(3, 87);
  for (int i = 0; i < 87; ++i) wall.col(i) = Eigen::Vector3d(0.01 * (i % 10), 0.01 * (i / 10), 3.0);
  Eigen::Matrix3Xd all(3, points.cols() + wall.cols());
  all << points, wall;
  const CloudFrame frame = ComputeCloudFrame(all);
  EXPECT_LT((frame.center_in_camera - Eigen::Vector3d(0, 0, 1)).norm(), 0.02);
  EXPECT_LT(frame.scale, 0.11);
  const Eigen::Matrix3Xf cloud = ToCloudFrame(frame, all);
  EXPECT_FLOAT_EQ(cloud.rightCols(87).row(2).maxCoeff(), kCloudClamp);  // clamped
  EXPECT_LE(cloud.leftCols(1000).cwiseAbs().maxCoeff(), 1.0f / std::cbrt(0.9f) * 1.3f);
}

TEST(CloudFrame, TheSameObjectAnywhereInTheImageGivesTheSameCloud) {
  // Turning the whole cloud about the camera centre (the object elsewhere
  // in the image, seen from the same distance) keeps the cloud frame's view,
  // up to the coordinate-wise median, which does not turn with the points
  // (here 0.5 mm of centre).
  const Eigen::Matrix3Xd points = Ball(Eigen::Vector3d(0, 0, 0.9), 500, 3);
  const Eigen::Matrix3Xf a = ToCloudFrame(ComputeCloudFrame(points), points);
  for (const Eigen::Vector3d& axis : {Eigen::Vector3d::UnitX(), Eigen::Vector3d::UnitY()}) {
    const Eigen::Matrix3Xd turned = Eigen::AngleAxisd(0.3, axis).toRotationMatrix() * points;
    const Eigen::Matrix3Xf b = ToCloudFrame(ComputeCloudFrame(turned), turned);
    EXPECT_LT((a - b).cwiseAbs().maxCoeff(), 0.03f) << axis.transpose();
  }
}

TEST(CloudFrame, GravityAxesPutUpAlongMinusYAndLookHorizontally) {
  const Eigen::Vector3d center(0.2, 0.1, 0.8);
  // A camera pitched down by 40 degrees and rolled a little.
  const Eigen::Vector3d up = (Eigen::AngleAxisd(0.1, Eigen::Vector3d::UnitZ()) *
                              Eigen::AngleAxisd(-0.7, Eigen::Vector3d::UnitX()) * -Eigen::Vector3d::UnitY());
  const CloudFrame frame = ComputeCloudFrame(Ball(center, 2000, 5), CloudAxes::kGravity, 3.0 * up);
  const Eigen::Matrix3d& axes = frame.cloud_from_camera;
  EXPECT_NEAR((axes * axes.transpose() - Eigen::Matrix3d::Identity()).norm(), 0, 1e-12);
  EXPECT_NEAR(axes.determinant(), 1.0, 1e-12);
  EXPECT_LT((axes.row(1).transpose() + up).norm(), 1e-12);
  EXPECT_NEAR(axes.row(2).dot(up), 0.0, 1e-12);
  // z is the ray's horizontal part.
  const Eigen::Vector3d ray = frame.center_in_camera.normalized();
  EXPECT_LT((axes.row(2).transpose() - (ray - ray.dot(up) * up).normalized()).norm(), 1e-12);
  // Straight down the ray: still a frame, y down, z the image's up.
  const Eigen::Vector3d below(0.0, 0.0, 1.0);
  const CloudFrame top = ComputeCloudFrame(Ball(below, 500, 6), CloudAxes::kGravity, -Eigen::Vector3d::UnitZ());
  EXPECT_NEAR(top.cloud_from_camera.determinant(), 1.0, 1e-12);
  EXPECT_LT((top.cloud_from_camera.row(1).transpose() - Eigen::Vector3d::UnitZ()).norm(), 1e-12);
  EXPECT_LT((top.cloud_from_camera.row(2).transpose() + Eigen::Vector3d::UnitY()).norm(), 0.05);
  EXPECT_THROW(ComputeCloudFrame(Ball(below, 10, 7), CloudAxes::kGravity, Eigen::Vector3d::Zero()),
               std::invalid_argument);
}

TEST(CloudFrame, GravityAxesGiveTheSameCloudHoweverTheCameraIsRolled) {
  // An elongated object seen by a camera, then by the same camera rolled by
  // 30 degrees about its axis (up turns with it): the gravity cloud stays,
  // the view cloud turns.
  Eigen::Matrix3Xd points = Ball(Eigen::Vector3d(0, 0, 0.9), 800, 8);
  points.row(1) *= 2.0;  // twice as tall as wide
  const Eigen::Vector3d up = -Eigen::Vector3d::UnitY();
  const Eigen::Matrix3d roll = Eigen::AngleAxisd(0.5236, Eigen::Vector3d::UnitZ()).toRotationMatrix();
  const Eigen::Matrix3Xd rolled = roll * points;
  const Eigen::Matrix3Xf a = ToCloudFrame(ComputeCloudFrame(points, CloudAxes::kGravity, up), points);
  const Eigen::Matrix3Xf b = ToCloudFrame(ComputeCloudFrame(rolled, CloudAxes::kGravity, roll * up), rolled);
  EXPECT_LT((a - b).cwiseAbs().maxCoeff(), 0.03f);
  const Eigen::Matrix3Xf c = ToCloudFrame(ComputeCloudFrame(points), points);
  const Eigen::Matrix3Xf d = ToCloudFrame(ComputeCloudFrame(rolled), rolled);
  EXPECT_GT((c - d).cwiseAbs().maxCoeff(), 0.3f);
  // With the view axes nothing depends on up.
  EXPECT_EQ(ToCloudFrame(ComputeCloudFrame(points, CloudAxes::kView, roll * up), points), c);
}

TEST(CloudFrame, RefusesAnEmptyCloud) {
  EXPECT_THROW(ComputeCloudFrame(Eigen::Matrix3Xd(3, 0)), std::invalid_argument);
}

TEST(CloudAxes, NamesRoundTripAndAnUnknownNameIsRefused) {
  for (const CloudAxes axes : {CloudAxes::kView, CloudAxes::kGravity}) EXPECT_EQ(ParseCloudAxes(Name(axes)), axes);
  EXPECT_THROW(ParseCloudAxes("camera"), std::invalid_argument);
}

TEST(SampleCloudIndices, DrawsDistinctPointsThenEachAgainAtMostOnceMore) {
  std::mt19937_64 rng(4);
  const std::vector<int> few = SampleCloudIndices(1000, 300, rng);
  EXPECT_EQ(std::set<int>(few.begin(), few.end()).size(), 300u);
  const std::vector<int> many = SampleCloudIndices(100, 250, rng);
  std::map<int, int> counts;
  for (int i : many) ++counts[i];
  EXPECT_EQ(counts.size(), 100u);
  for (const auto& [index, count] : counts) {
    EXPECT_GE(count, 2);
    EXPECT_LE(count, 3);
  }
  std::mt19937_64 a(9), b(9);
  EXPECT_EQ(SampleCloudIndices(500, 64, a), SampleCloudIndices(500, 64, b));
}

}  // namespace
}  // namespace gcasp
