#include "gcasp/core/sim3.h"

#include <cmath>
#include <limits>
#include <stdexcept>

#include <gtest/gtest.h>
#include <Eigen/Geometry>
#include <Eigen/LU>

namespace gcasp {
namespace {

Eigen::Matrix3d AxisAngle(double angle, const Eigen::Vector3d& axis) {
  return Eigen::AngleAxisd(angle, axis.normalized()).toRotationMatrix();
}

Sim3d ExampleA() { return Sim3d(2.5, AxisAngle(0.7, {1.0, -2.0, 0.5}), Eigen::Vector3d(0.3, -1.2, 4.0)); }
Sim3d ExampleB() { return Sim3d(0.37, AxisAngle(-2.1, {0.2, 0.9, -0.4}), Eigen::Vector3d(-0.8, 0.05, 1.5)); }

// Max-abs difference of two matrices.
double MaxDiff(const Eigen::MatrixXd& a, const Eigen::MatrixXd& b) { return (a - b).cwiseAbs().maxCoeff(); }

TEST(Sim3Test, DefaultIsIdentity) {
  const Sim3d identity;
  EXPECT_EQ(identity.scale, 1.0);
  EXPECT_EQ(identity.ToMatrix(), Eigen::Matrix4d::Identity());
  const Eigen::Vector3d p(1.0, 2.0, 3.0);
  EXPECT_EQ(identity * p, p);
}

TEST(Sim3Test, ConstructorsNormaliseTheRotation) {
  const Sim3d from_quaternion(2.0, Eigen::Quaterniond(2.0, 0.0, 0.0, 0.0), Eigen::Vector3d::Zero());
  EXPECT_NEAR(from_quaternion.rotation.norm(), 1.0, 1e-15);
  EXPECT_LT(MaxDiff(from_quaternion.RotationMatrix(), Eigen::Matrix3d::Identity()), 1e-15);

  const Eigen::Matrix3d r = AxisAngle(1.1, {0.0, 0.0, 1.0});
  const Sim3d from_matrix(1.0, r, Eigen::Vector3d::Zero());
  EXPECT_NEAR(from_matrix.rotation.norm(), 1.0, 1e-15);
  EXPECT_LT(MaxDiff(from_matrix.RotationMatrix(), r), 1e-15);
}

TEST(Sim3Test, ToMatrixLayout) {
  const Sim3d t = ExampleA();
  const Eigen::Matrix4d m = t.ToMatrix();
  EXPECT_LT(MaxDiff(m.topLeftCorner<3, 3>(), 2.5 * AxisAngle(0.7, {1.0, -2.0, 0.5})), 1e-15);
  EXPECT_EQ(Eigen::Vector3d(m.topRightCorner<3, 1>()), Eigen::Vector3d(0.3, -1.2, 4.0));
  EXPECT_EQ(Eigen::RowVector4d(m.row(3)), Eigen::RowVector4d(0, 0, 0, 1));
  EXPECT_NEAR((m.topLeftCorner<3, 3>().determinant()), std::pow(2.5, 3), 1e-12);
}

TEST(Sim3Test, FromMatrixInvertsToMatrix) {
  for (const Sim3d& t : {ExampleA(), ExampleB(), Sim3d()}) {
    const Sim3d back = Sim3d::FromMatrix(t.ToMatrix());
    EXPECT_NEAR(back.scale, t.scale, 1e-14 * t.scale);
    EXPECT_LT(MaxDiff(back.RotationMatrix(), t.RotationMatrix()), 1e-14);
    EXPECT_EQ(back.translation, t.translation);
    EXPECT_NEAR(back.rotation.norm(), 1.0, 1e-15);
    EXPECT_LT(MaxDiff(back.ToMatrix(), t.ToMatrix()), 1e-14);
  }
}

TEST(Sim3Test, FromMatrixRejectsNonSimilarities) {
  const Eigen::Matrix4d good = ExampleA().ToMatrix();
  ASSERT_NO_THROW(Sim3d::FromMatrix(good));

  Eigen::Matrix4d bottom = good;
  bottom(3, 3) = 2.0;
  EXPECT_THROW(Sim3d::FromMatrix(bottom), std::invalid_argument);
  bottom = good;
  bottom(3, 0) = 1e-3;
  EXPECT_THROW(Sim3d::FromMatrix(bottom), std::invalid_argument);

  // A reflection has det < 0; a zero block det = 0.
  Eigen::Matrix4d reflection = Eigen::Matrix4d::Identity();
  reflection(0, 0) = -1.0;
  EXPECT_THROW(Sim3d::FromMatrix(reflection), std::invalid_argument);
  Eigen::Matrix4d reflected = good;
  reflected.col(2).head<3>() *= -1.0;
  EXPECT_THROW(Sim3d::FromMatrix(reflected), std::invalid_argument);
  Eigen::Matrix4d zero = Eigen::Matrix4d::Identity();
  zero.topLeftCorner<3, 3>().setZero();
  EXPECT_THROW(Sim3d::FromMatrix(zero), std::invalid_argument);

  // Shear and anisotropic scale are not similarities.
  Eigen::Matrix4d shear = Eigen::Matrix4d::Identity();
  shear(0, 1) = 0.1;
  EXPECT_THROW(Sim3d::FromMatrix(shear), std::invalid_argument);
  Eigen::Matrix4d anisotropic = Eigen::Matrix4d::Identity();
  anisotropic.diagonal().head<3>() << 1.0, 2.0, 1.0;
  EXPECT_THROW(Sim3d::FromMatrix(anisotropic), std::invalid_argument);

  for (double bad : {std::numeric_limits<double>::quiet_NaN(), std::numeric_limits<double>::infinity()}) {
    for (int entry : {0, 5, 12, 15}) {  // rotation, rotation, translation, bottom row
      Eigen::Matrix4d m = good;
      m(entry % 4, entry / 4) = bad;
      EXPECT_THROW(Sim3d::FromMatrix(m), std::invalid_argument) << bad << " at " << entry;
    }
  }
}

TEST(Sim3Test, FromMatrixToleranceAndProjectionOntoSo3) {
  // sR with a small symmetric perturbation: |R^T R - I| ~ 2 * sqrt(2) * 1e-3.
  Eigen::Matrix4d m = ExampleB().ToMatrix();
  Eigen::Matrix3d perturbation = Eigen::Matrix3d::Zero();
  perturbation(0, 1) = perturbation(1, 0) = 1e-3;
  m.topLeftCorner<3, 3>() += 0.37 * perturbation * ExampleB().RotationMatrix();
  EXPECT_THROW(Sim3d::FromMatrix(m), std::invalid_argument);  // default 1e-4
  const Sim3d t = Sim3d::FromMatrix(m, 1e-2);
  // The result is an exact rotation, near the true one.
  EXPECT_LT(MaxDiff(t.RotationMatrix().transpose() * t.RotationMatrix(), Eigen::Matrix3d::Identity()), 1e-14);
  EXPECT_NEAR(t.RotationMatrix().determinant(), 1.0, 1e-14);
  EXPECT_LT(MaxDiff(t.RotationMatrix(), ExampleB().RotationMatrix()), 1e-5);
  EXPECT_NEAR(t.scale, 0.37, 1e-6);
}

TEST(Sim3Test, InverseUndoesTheTransform) {
  const Sim3d t = ExampleA();
  const Sim3d inverse = t.Inverse();
  EXPECT_NEAR(inverse.scale, 1.0 / 2.5, 1e-15);
  EXPECT_LT(MaxDiff(inverse.ToMatrix(), t.ToMatrix().inverse()), 1e-14);
  for (const Sim3d& identity : {t * inverse, inverse * t}) {
    EXPECT_NEAR(identity.scale, 1.0, 1e-15);
    EXPECT_LT(MaxDiff(identity.ToMatrix(), Eigen::Matrix4d::Identity()), 1e-14);
  }
  const Eigen::Vector3d p(0.4, -0.3, 2.2);
  EXPECT_LT((inverse * (t * p) - p).norm(), 1e-14);
  EXPECT_LT((t * (inverse * p) - p).norm(), 1e-14);
}

TEST(Sim3Test, CompositionIsTheMatrixProduct) {
  const Sim3d a = ExampleA();
  const Sim3d b = ExampleB();
  EXPECT_LT(MaxDiff((a * b).ToMatrix(), a.ToMatrix() * b.ToMatrix()), 1e-14);
  EXPECT_LT(MaxDiff((b * a).ToMatrix(), b.ToMatrix() * a.ToMatrix()), 1e-14);
  EXPECT_NEAR((a * b).scale, 2.5 * 0.37, 1e-15);
  const Eigen::Vector3d p(-0.9, 0.1, 0.6);
  EXPECT_LT(((a * b) * p - a * (b * p)).norm(), 1e-14);
  // Associativity.
  const Sim3d c(1.3, AxisAngle(0.2, {1.0, 1.0, 1.0}), Eigen::Vector3d(1.0, 2.0, 3.0));
  EXPECT_LT(MaxDiff(((a * b) * c).ToMatrix(), (a * (b * c)).ToMatrix()), 1e-13);
}

TEST(Sim3Test, ApplyingToPointColumns) {
  const Sim3d t = ExampleA();
  Eigen::Matrix3Xd points(3, 5);
  points << 0.0, 1.0, -2.0, 0.5, 3.0,  //
      0.0, 0.0, 1.5, -0.25, 3.0,       //
      0.0, 2.0, 0.1, 7.0, -3.0;
  const Eigen::Matrix3Xd transformed = t * points;
  ASSERT_EQ(transformed.cols(), 5);
  Eigen::Matrix4Xd homogeneous(4, 5);
  homogeneous.topRows<3>() = points;
  homogeneous.row(3).setOnes();
  const Eigen::Matrix4Xd expected = t.ToMatrix() * homogeneous;
  for (int i = 0; i < 5; ++i) {
    EXPECT_LT((transformed.col(i) - t * Eigen::Vector3d(points.col(i))).norm(), 1e-14) << i;
    EXPECT_LT((transformed.col(i) - expected.col(i).head<3>()).norm(), 1e-13) << i;
  }
  // The origin maps to the translation.
  EXPECT_EQ(Eigen::Vector3d(transformed.col(0)), t.translation);
  // An empty set stays empty.
  EXPECT_EQ((t * Eigen::Matrix3Xd(3, 0)).cols(), 0);
  // Distances scale by `scale`.
  EXPECT_NEAR((transformed.col(1) - transformed.col(2)).norm(), 2.5 * (points.col(1) - points.col(2)).norm(), 1e-13);
}

}  // namespace
}  // namespace gcasp
