#include "gcasp/core/camera.h"

#include <cmath>
#include <functional>
#include <limits>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

#include <gtest/gtest.h>

namespace gcasp {
namespace {

constexpr double kNan = std::numeric_limits<double>::quiet_NaN();
constexpr double kInf = std::numeric_limits<double>::infinity();

Intrinsics Valid() { return {.width = 64, .height = 48, .fx = 500.0, .fy = 450.0, .cx = 31.5, .cy = 23.5}; }

// The message of the std::invalid_argument thrown by Check(), or "" if none.
std::string CheckMessage(const Intrinsics& intrinsics) {
  try {
    intrinsics.Check();
  } catch (const std::invalid_argument& e) {
    return e.what();
  }
  return "";
}

TEST(IntrinsicsTest, ValidIntrinsicsPass) {
  EXPECT_NO_THROW(Valid().Check());
  EXPECT_NO_THROW(NocsCameraIntrinsics().Check());
  EXPECT_NO_THROW(NocsRealIntrinsics().Check());
  // The principal point only needs to be finite (it may lie outside the image).
  Intrinsics outside = Valid();
  outside.cx = -100.0;
  outside.cy = 1e4;
  EXPECT_NO_THROW(outside.Check());
}

TEST(IntrinsicsTest, CheckThrowsNamingTheOffendingField) {
  struct Case {
    const char* field;
    std::function<void(Intrinsics&)> mutate;
  };
  const std::vector<Case> cases = {
      {"width", [](Intrinsics& k) { k.width = 0; }},   {"width", [](Intrinsics& k) { k.width = -640; }},
      {"height", [](Intrinsics& k) { k.height = 0; }}, {"height", [](Intrinsics& k) { k.height = -1; }},
      {"fx", [](Intrinsics& k) { k.fx = 0.0; }},       {"fx", [](Intrinsics& k) { k.fx = -500.0; }},
      {"fx", [](Intrinsics& k) { k.fx = kNan; }},      {"fx", [](Intrinsics& k) { k.fx = kInf; }},
      {"fy", [](Intrinsics& k) { k.fy = 0.0; }},       {"fy", [](Intrinsics& k) { k.fy = -1e-9; }},
      {"fy", [](Intrinsics& k) { k.fy = kNan; }},      {"fy", [](Intrinsics& k) { k.fy = -kInf; }},
      {"cx", [](Intrinsics& k) { k.cx = kNan; }},      {"cx", [](Intrinsics& k) { k.cx = kInf; }},
      {"cy", [](Intrinsics& k) { k.cy = kNan; }},      {"cy", [](Intrinsics& k) { k.cy = -kInf; }},
  };
  for (const Case& c : cases) {
    Intrinsics k = Valid();
    c.mutate(k);
    const std::string message = CheckMessage(k);
    ASSERT_FALSE(message.empty()) << "no throw for a bad " << c.field;
    EXPECT_NE(message.find(std::string("Intrinsics.") + c.field), std::string::npos)
        << "field " << c.field << " not named in: " << message;
  }
  // A default-constructed Intrinsics is invalid.
  EXPECT_THROW(Intrinsics().Check(), std::invalid_argument);
}

TEST(IntrinsicsTest, KMatrix) {
  const Intrinsics k = Valid();
  Eigen::Matrix3d expected;
  expected << 500.0, 0.0, 31.5, 0.0, 450.0, 23.5, 0.0, 0.0, 1.0;
  EXPECT_EQ(k.K(), expected);
}

TEST(IntrinsicsTest, UnprojectFollowsThePinholeModel) {
  const Intrinsics k = Valid();
  // The principal point lies on the optical axis.
  EXPECT_EQ(k.Unproject(k.cx, k.cy, 2.0), Eigen::Vector3d(0.0, 0.0, 2.0));
  // One focal length away from the principal point is 45 degrees at z = 1.
  const Eigen::Vector3d p = k.Unproject(k.cx + k.fx, k.cy - k.fy, 1.0);
  EXPECT_NEAR(p.x(), 1.0, 1e-15);
  EXPECT_NEAR(p.y(), -1.0, 1e-15);
  EXPECT_EQ(p.z(), 1.0);
  // Consistent with K: K * X = z * (u, v, 1).
  const Eigen::Vector3d q = k.Unproject(10.0, 40.0, 0.75);
  const Eigen::Vector3d uvz = k.K() * q;
  EXPECT_NEAR(uvz.x() / uvz.z(), 10.0, 1e-12);
  EXPECT_NEAR(uvz.y() / uvz.z(), 40.0, 1e-12);
  EXPECT_DOUBLE_EQ(uvz.z(), 0.75);
}

TEST(IntrinsicsTest, UnitRaysAreTheNormalisedUnprojectionsBitForBit) {
  Intrinsics intrinsics{.width = 7, .height = 5, .fx = 591.0125, .fy = 590.16775, .cx = 3.3, .cy = 1.7};
  const Eigen::Matrix3Xd rays = intrinsics.UnitRays();
  ASSERT_EQ(rays.cols(), 35);
  for (int v = 0; v < 5; ++v) {
    for (int u = 0; u < 7; ++u) {
      const Eigen::Vector3d expected = intrinsics.Unproject(u, v, 1.0).normalized();
      EXPECT_EQ(rays.col(v * 7 + u), expected) << u << ", " << v;
      EXPECT_NEAR(rays.col(v * 7 + u).norm(), 1.0, 1e-15);
    }
  }
  intrinsics.fx = 0.0;
  EXPECT_THROW(intrinsics.UnitRays(), std::invalid_argument);
}

TEST(IntrinsicsTest, ProjectUnprojectRoundTrip) {
  for (const Intrinsics& k : {Valid(), NocsCameraIntrinsics(), NocsRealIntrinsics()}) {
    for (double u : {0.0, 0.5, 17.0, 319.5, 639.0}) {
      for (double v : {0.0, 23.25, 479.0}) {
        for (double z : {0.1, 0.8, 3.0, 25.0}) {
          const Eigen::Vector3d point = k.Unproject(u, v, z);
          EXPECT_DOUBLE_EQ(point.z(), z);
          const Eigen::Vector2d pixel = k.Project(point);
          EXPECT_NEAR(pixel.x(), u, 1e-10) << u << " " << v << " " << z;
          EXPECT_NEAR(pixel.y(), v, 1e-10) << u << " " << v << " " << z;
        }
      }
    }
    // And the other way: a point projects to the pixel it unprojects from.
    const Eigen::Vector3d point(0.12, -0.07, 0.93);
    const Eigen::Vector2d pixel = k.Project(point);
    EXPECT_LT((k.Unproject(pixel.x(), pixel.y(), point.z()) - point).norm(), 1e-14);
  }
}

TEST(IntrinsicsTest, NocsIntrinsicsAreThoseOfTheNocsCode) {
  const Intrinsics camera = NocsCameraIntrinsics();
  EXPECT_EQ(camera.width, 640);
  EXPECT_EQ(camera.height, 480);
  EXPECT_EQ(camera.fx, 577.5);
  EXPECT_EQ(camera.fy, 577.5);
  EXPECT_EQ(camera.cx, 319.5);
  EXPECT_EQ(camera.cy, 239.5);

  const Intrinsics real = NocsRealIntrinsics();
  EXPECT_EQ(real.width, 640);
  EXPECT_EQ(real.height, 480);
  EXPECT_EQ(real.fx, 591.0125);
  EXPECT_EQ(real.fy, 590.16775);
  EXPECT_EQ(real.cx, 322.525);
  EXPECT_EQ(real.cy, 244.11084);

  EXPECT_FALSE(camera == real);
  EXPECT_TRUE(camera == NocsCameraIntrinsics());
}

TEST(CameraLookAtTest, LookingAlongWorldZ) {
  // From (1, 2, 3) towards +z with y up: the camera's z is world z, its y
  // (down in the image) is world -y, its x is world -x.
  const Eigen::Vector3d eye(1.0, 2.0, 3.0);
  const Sim3d camera_from_world = CameraLookAt(eye, Eigen::Vector3d(1.0, 2.0, 5.0));
  EXPECT_EQ(camera_from_world.scale, 1.0);
  Eigen::Matrix3d expected_rotation;  // rows: camera axes in world coordinates
  expected_rotation << -1, 0, 0,      //
      0, -1, 0,                       //
      0, 0, 1;
  EXPECT_LT((camera_from_world.RotationMatrix() - expected_rotation).cwiseAbs().maxCoeff(), 1e-15);
  EXPECT_LT((camera_from_world * eye).norm(), 1e-15);
  EXPECT_LT((camera_from_world * Eigen::Vector3d(1.0, 2.0, 5.0) - Eigen::Vector3d(0, 0, 2)).norm(), 1e-15);
}

TEST(CameraLookAtTest, TargetOnTheOpticalAxisAndUpIsUpInTheImage) {
  const std::vector<std::pair<Eigen::Vector3d, Eigen::Vector3d>> views = {
      {{0.5, 0.4, -1.0}, {0.0, 0.0, 0.0}},
      {{-2.0, 1.0, 0.3}, {0.1, -0.2, 0.4}},
      {{0.0, -3.0, 0.1}, {0.0, 0.0, 0.0}},  // looking almost straight up
  };
  const Eigen::Vector3d up = Eigen::Vector3d::UnitY();
  for (const auto& [eye, target] : views) {
    const Sim3d camera_from_world = CameraLookAt(eye, target, up);
    const Eigen::Matrix3d r = camera_from_world.RotationMatrix();
    EXPECT_LT((r.transpose() * r - Eigen::Matrix3d::Identity()).cwiseAbs().maxCoeff(), 1e-14);
    EXPECT_NEAR(r.determinant(), 1.0, 1e-14);
    // The target is straight ahead at its distance.
    const Eigen::Vector3d t = camera_from_world * target;
    EXPECT_LT((t - Eigen::Vector3d(0.0, 0.0, (target - eye).norm())).norm(), 1e-12) << eye.transpose();
    // A point above the eye is above the image centre (y down): x = 0, y < 0.
    const Eigen::Vector3d above = camera_from_world * Eigen::Vector3d(eye + up);
    EXPECT_NEAR(above.x(), 0.0, 1e-12);
    EXPECT_LT(above.y(), 0.0);
    // Projected through any pinhole, the target is at the principal point.
    const Intrinsics k = NocsCameraIntrinsics();
    EXPECT_LT((k.Project(t) - Eigen::Vector2d(k.cx, k.cy)).norm(), 1e-9);
  }
}

TEST(CameraLookAtTest, ThrowsOnDegenerateViews) {
  const Eigen::Vector3d eye(0.0, 1.0, 0.0);
  EXPECT_THROW(CameraLookAt(eye, eye), std::invalid_argument);
  EXPECT_THROW(CameraLookAt(eye, Eigen::Vector3d(0.0, 3.0, 0.0)), std::invalid_argument);   // straight up
  EXPECT_THROW(CameraLookAt(eye, Eigen::Vector3d(0.0, -3.0, 0.0)), std::invalid_argument);  // straight down
  EXPECT_THROW(CameraLookAt(eye, Eigen::Vector3d(0.0, 1.0, 1.0), Eigen::Vector3d::UnitZ()), std::invalid_argument);
  EXPECT_NO_THROW(CameraLookAt(eye, Eigen::Vector3d(0.0, 1.0, 1.0), Eigen::Vector3d::UnitY()));
}

}  // namespace
}  // namespace gcasp
