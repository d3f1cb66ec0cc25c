#include "gcasp/segment/primitive_labels.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <numbers>

namespace gcasp {
namespace {

// Four centres on the object's x and z axes, the object 2 m in front of the
// camera at scale 0.5, unrotated.
struct Fixture {
  Eigen::Matrix3Xd centers{3, 4};
  Sim3d camera_from_object{0.5, Eigen::Matrix3d::Identity(), Eigen::Vector3d(0, 0, 2)};
  Fixture() { centers << 0.4, -0.4, 0, 0, 0, 0, 0, 0, 0, 0, 0.4, -0.4; }
  // A point at object coordinates p, in the camera.
  Eigen::Vector3d InCamera(const Eigen::Vector3d& p) const { return camera_from_object * p; }
};

TEST(NearestPrimitiveLabels, LabelsEachObjectPointByTheNearestCentreAndTheRestDust) {
  const Fixture f;
  Eigen::Matrix3Xd points(3, 5);
  points.col(0) = f.InCamera({0.3, 0.05, 0.0});
  points.col(1) = f.InCamera({-0.35, 0.1, 0.05});
  points.col(2) = f.InCamera({0.02, -0.1, 0.3});
  points.col(3) = f.InCamera({0.0, 0.0, -0.45});
  points.col(4) = f.InCamera({0.3, 0.0, 0.0});
  const std::vector<int> labels = NearestPrimitiveLabels(points, {1, 1, 1, 1, 0}, f.camera_from_object, f.centers);
  EXPECT_THAT(labels, ::testing::ElementsAre(0, 1, 2, 3, kDustLabel));
}

TEST(NearestPrimitiveLabels, AYawTurnLabelsAsTheTurnedPose) {
  // A quarter turn about y takes object x to -z: the point near centre 0
  // (+x) is labelled as the point of the turned object, near centre 3 (-z).
  const Fixture f;
  Eigen::Matrix3Xd points(3, 1);
  points.col(0) = f.InCamera({0.38, 0.0, 0.02});
  const auto turned = NearestPrimitiveLabels(points, {1}, f.camera_from_object, f.centers, std::numbers::pi / 2);
  EXPECT_EQ(turned.at(0), 3);
  // Equivalent: the pose turned the other way, unturned labels.
  const Sim3d other = f.camera_from_object *
                      Sim3d(1.0, Eigen::AngleAxisd(-std::numbers::pi / 2, Eigen::Vector3d::UnitY()).toRotationMatrix(),
                            Eigen::Vector3d::Zero());
  EXPECT_EQ(NearestPrimitiveLabels(points, {1}, other, f.centers).at(0), 3);
}

TEST(NearestPrimitiveLabels, RefusesMismatchedSizesAndNoCentres) {
  const Fixture f;
  EXPECT_THROW(NearestPrimitiveLabels(Eigen::Matrix3Xd(3, 2), {1}, f.camera_from_object, f.centers),
               std::invalid_argument);
  EXPECT_THROW(NearestPrimitiveLabels(Eigen::Matrix3Xd(3, 1), {1}, f.camera_from_object, Eigen::Matrix3Xd(3, 0)),
               std::invalid_argument);
}

}  // namespace
}  // namespace gcasp
