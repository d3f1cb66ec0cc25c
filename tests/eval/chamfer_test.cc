#include "gcasp/eval/chamfer.h"

#include <cmath>
#include <limits>
#include <random>
#include <stdexcept>

#include <gtest/gtest.h>

namespace gcasp {
namespace {

double BruteForceMeanSquaredNearest(const Eigen::Matrix3Xd& a, const Eigen::Matrix3Xd& b) {
  double sum = 0.0;
  for (Eigen::Index i = 0; i < a.cols(); ++i) {
    double best = std::numeric_limits<double>::infinity();
    for (Eigen::Index j = 0; j < b.cols(); ++j) best = std::min(best, (a.col(i) - b.col(j)).squaredNorm());
    sum += best;
  }
  return sum / static_cast<double>(a.cols());
}

Eigen::Matrix3Xd RandomPoints(int n, double spread, const Eigen::Vector3d& center, std::mt19937_64* rng) {
  std::uniform_real_distribution<double> uniform(-spread, spread);
  Eigen::Matrix3Xd points(3, n);
  for (int i = 0; i < n; ++i) points.col(i) = center + Eigen::Vector3d(uniform(*rng), uniform(*rng), uniform(*rng));
  return points;
}

TEST(ChamferTest, MatchesBruteForceOnRandomSets) {
  std::mt19937_64 rng(77);
  for (int k = 0; k < 3; ++k) {
    const Eigen::Matrix3Xd a = RandomPoints(400, 0.5, Eigen::Vector3d::Zero(), &rng);
    const Eigen::Matrix3Xd b = RandomPoints(250 + 50 * k, 0.4, Eigen::Vector3d(0.1, 0.0, -0.05), &rng);
    const double ab = BruteForceMeanSquaredNearest(a, b);
    const double ba = BruteForceMeanSquaredNearest(b, a);
    EXPECT_NEAR(MeanSquaredNearestDistance(a, b), ab, 1e-12 * ab) << k;
    EXPECT_NEAR(MeanSquaredNearestDistance(b, a), ba, 1e-12 * ba) << k;
    EXPECT_NEAR(ChamferDistance(a, b), ab + ba, 1e-12 * (ab + ba)) << k;
    EXPECT_NEAR(ChamferDistance(b, a), ab + ba, 1e-12 * (ab + ba)) << k;
  }
}

TEST(ChamferTest, NearestDistancesMatchBruteForce) {
  std::mt19937_64 rng(78);
  const Eigen::Matrix3Xd queries = RandomPoints(300, 0.5, Eigen::Vector3d::Zero(), &rng);
  const Eigen::Matrix3Xd points = RandomPoints(200, 0.4, Eigen::Vector3d(0.1, 0.0, -0.05), &rng);
  const Eigen::VectorXd d = NearestDistances(queries, points);
  ASSERT_EQ(d.size(), 300);
  for (Eigen::Index i = 0; i < queries.cols(); ++i) {
    EXPECT_NEAR(d(i), (points.colwise() - queries.col(i)).colwise().norm().minCoeff(), 1e-12) << i;
  }
  EXPECT_THROW(NearestDistances(queries, Eigen::Matrix3Xd(3, 0)), std::invalid_argument);
}

TEST(ChamferTest, FarFromTheOriginKeepsDoublePrecision) {
  // Sets a kilometre from the origin, with millimetre spacing.
  std::mt19937_64 rng(3);
  const Eigen::Vector3d far(1000.0, -1000.0, 500.0);
  const Eigen::Matrix3Xd a = RandomPoints(300, 0.05, far, &rng);
  const Eigen::Matrix3Xd b = RandomPoints(300, 0.05, far, &rng);
  const double expected = BruteForceMeanSquaredNearest(a, b) + BruteForceMeanSquaredNearest(b, a);
  EXPECT_NEAR(ChamferDistance(a, b), expected, 1e-9 * expected);
}

TEST(ChamferTest, IdenticalSetsAreZero) {
  std::mt19937_64 rng(1);
  const Eigen::Matrix3Xd a = RandomPoints(500, 1.0, Eigen::Vector3d::Zero(), &rng);
  EXPECT_EQ(ChamferDistance(a, a), 0.0);
  // The same points in another order.
  const Eigen::Matrix3Xd reversed = a.rowwise().reverse();
  EXPECT_EQ(ChamferDistance(a, reversed), 0.0);
  EXPECT_EQ(ChamferDistance(a.leftCols(1), a.leftCols(1)), 0.0);
}

TEST(ChamferTest, ShiftedGridIsTwiceTheSquaredShift) {
  // A 6x6x6 grid of spacing 1, and the same shifted by d = 0.1 along x: each
  // point's nearest neighbour is its shifted copy, at distance d.
  Eigen::Matrix3Xd grid(3, 216);
  int k = 0;
  for (int x = 0; x < 6; ++x) {
    for (int y = 0; y < 6; ++y) {
      for (int z = 0; z < 6; ++z) grid.col(k++) << x, y, z;
    }
  }
  constexpr double kShift = 0.1;
  const Eigen::Matrix3Xd shifted = grid.colwise() + Eigen::Vector3d(kShift, 0.0, 0.0);
  EXPECT_NEAR(MeanSquaredNearestDistance(grid, shifted), kShift * kShift, 1e-14);
  EXPECT_NEAR(MeanSquaredNearestDistance(shifted, grid), kShift * kShift, 1e-14);
  EXPECT_NEAR(ChamferDistance(grid, shifted), 2.0 * kShift * kShift, 1e-14);
}

TEST(ChamferTest, OneSidedParts) {
  // b = a plus one extra point at distance 2 from its nearest point of a.
  Eigen::Matrix3Xd a(3, 4);
  a << 0.0, 1.0, 0.0, 0.0,  //
      0.0, 0.0, 1.0, 0.0,   //
      0.0, 0.0, 0.0, 1.0;
  Eigen::Matrix3Xd b(3, 5);
  b.leftCols(4) = a;
  b.col(4) << 3.0, 0.0, 0.0;  // nearest in a: (1, 0, 0), at 2
  EXPECT_EQ(MeanSquaredNearestDistance(a, b), 0.0);
  EXPECT_NEAR(MeanSquaredNearestDistance(b, a), 4.0 / 5.0, 1e-15);
  EXPECT_NEAR(ChamferDistance(a, b), 0.8, 1e-15);
}

TEST(ChamferTest, ThrowsOnEmptyOrNonFiniteSets) {
  const Eigen::Matrix3Xd some = Eigen::Matrix3Xd::Random(3, 5);
  const Eigen::Matrix3Xd empty(3, 0);
  EXPECT_THROW(ChamferDistance(empty, some), std::invalid_argument);
  EXPECT_THROW(ChamferDistance(some, empty), std::invalid_argument);
  EXPECT_THROW(ChamferDistance(empty, empty), std::invalid_argument);
  EXPECT_THROW(MeanSquaredNearestDistance(empty, some), std::invalid_argument);
  Eigen::Matrix3Xd bad = some;
  bad(1, 2) = std::numeric_limits<double>::quiet_NaN();
  EXPECT_THROW(ChamferDistance(bad, some), std::invalid_argument);
  EXPECT_THROW(ChamferDistance(some, bad), std::invalid_argument);
  bad(1, 2) = std::numeric_limits<double>::infinity();
  EXPECT_THROW(ChamferDistance(some, bad), std::invalid_argument);
}

}  // namespace
}  // namespace gcasp
