#include "gcasp/core/nocs.h"

#include <cmath>
#include <limits>
#include <stdexcept>

#include <gtest/gtest.h>

namespace gcasp {
namespace {

// The 8 corners of [1,3] x [0,4] x [-1,1] plus points inside it.
Eigen::Matrix3Xd BoxModel() {
  Eigen::Matrix3Xd v(3, 11);
  int k = 0;
  for (double x : {1.0, 3.0}) {
    for (double y : {0.0, 4.0}) {
      for (double z : {-1.0, 1.0}) v.col(k++) << x, y, z;
    }
  }
  v.col(k++) << 2.0, 2.0, 0.0;
  v.col(k++) << 1.5, 3.9, -0.2;
  v.col(k++) << 2.9, 0.1, 0.7;
  return v;
}

TEST(NocsTest, NormalisationOfAKnownBox) {
  const NocsNormalization n = ComputeNocsNormalization(BoxModel());
  const double diagonal = std::sqrt(2.0 * 2.0 + 4.0 * 4.0 + 2.0 * 2.0);  // sqrt(24)
  EXPECT_EQ(n.box_center, Eigen::Vector3d(2.0, 2.0, 0.0));
  EXPECT_NEAR(n.box_diagonal, diagonal, 1e-15);
  EXPECT_LT((n.nocs_size - Eigen::Vector3d(2.0, 4.0, 2.0) / diagonal).norm(), 1e-15);
  EXPECT_NEAR(n.nocs_size.norm(), 1.0, 1e-15);
}

TEST(NocsTest, NormalisationDoesNotDependOnVertexOrder) {
  Eigen::Matrix3Xd v = BoxModel();
  const NocsNormalization a = ComputeNocsNormalization(v);
  v = v.rowwise().reverse().eval();
  const NocsNormalization b = ComputeNocsNormalization(v);
  EXPECT_EQ(a.box_center, b.box_center);
  EXPECT_EQ(a.box_diagonal, b.box_diagonal);
  EXPECT_EQ(a.nocs_size, b.nocs_size);
}

TEST(NocsTest, NocsFromModelMapsTheBoxCornersToHalfTheNocsSize) {
  const NocsNormalization n = ComputeNocsNormalization(BoxModel());
  const Sim3d nocs_from_model = n.nocs_from_model();
  EXPECT_NEAR(nocs_from_model.scale, 1.0 / std::sqrt(24.0), 1e-15);
  EXPECT_LT((nocs_from_model.RotationMatrix() - Eigen::Matrix3d::Identity()).norm(), 1e-15);
  const Eigen::Vector3d half = 0.5 * n.nocs_size;
  for (double sx : {-1.0, 1.0}) {
    for (double sy : {-1.0, 1.0}) {
      for (double sz : {-1.0, 1.0}) {
        const Eigen::Vector3d corner(2.0 + sx, 2.0 + 2.0 * sy, sz);
        const Eigen::Vector3d mapped = nocs_from_model * corner;
        const Eigen::Vector3d expected(sx * half.x(), sy * half.y(), sz * half.z());
        EXPECT_LT((mapped - expected).norm(), 1e-15) << corner.transpose();
      }
    }
  }
  // The box centre goes to the origin; the mapped vertices span a box of
  // diagonal 1 centred at the origin.
  EXPECT_LT((nocs_from_model * n.box_center).norm(), 1e-15);
  const Eigen::Matrix3Xd mapped = nocs_from_model * BoxModel();
  const Eigen::Vector3d lo = mapped.rowwise().minCoeff();
  const Eigen::Vector3d hi = mapped.rowwise().maxCoeff();
  EXPECT_LT((hi + lo).norm(), 1e-15);
  EXPECT_NEAR((hi - lo).norm(), 1.0, 1e-15);
  // Normalising the normalised model is the identity.
  const NocsNormalization again = ComputeNocsNormalization(mapped);
  EXPECT_LT(again.box_center.norm(), 1e-15);
  EXPECT_NEAR(again.box_diagonal, 1.0, 1e-15);
  EXPECT_LT((again.nocs_size - n.nocs_size).norm(), 1e-15);
}

TEST(NocsTest, ThrowsOnEmptyDegenerateOrNonFiniteInput) {
  EXPECT_THROW(ComputeNocsNormalization(Eigen::Matrix3Xd(3, 0)), std::invalid_argument);
  // A single vertex, or many copies of one, span no box.
  EXPECT_THROW(ComputeNocsNormalization(Eigen::Matrix3Xd::Constant(3, 1, 0.5)), std::invalid_argument);
  EXPECT_THROW(ComputeNocsNormalization(Eigen::Matrix3Xd::Constant(3, 7, -2.0)), std::invalid_argument);
  for (double bad : {std::numeric_limits<double>::quiet_NaN(), std::numeric_limits<double>::infinity()}) {
    Eigen::Matrix3Xd v = BoxModel();
    v(1, 4) = bad;
    EXPECT_THROW(ComputeNocsNormalization(v), std::invalid_argument) << bad;
  }
}

TEST(NocsTest, ObjectFromNocsColor) {
  EXPECT_EQ(ObjectFromNocsColor(Eigen::Vector3d(0.5, 0.5, 0.5)), Eigen::Vector3d::Zero());
  EXPECT_EQ(ObjectFromNocsColor(Eigen::Vector3d(1.0, 0.0, 0.25)), Eigen::Vector3d(0.5, -0.5, -0.25));
}

}  // namespace
}  // namespace gcasp
