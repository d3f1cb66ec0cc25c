#include "gcasp/eval/box_iou.h"

#include <algorithm>
#include <cmath>
#include <random>

#include <gtest/gtest.h>
#include <Eigen/Geometry>

#include "support/poses.h"

namespace gcasp {
namespace {

using testing::Pose;
using testing::RandomRotation;

Eigen::Matrix3d RotY(double angle) { return Eigen::AngleAxisd(angle, Eigen::Vector3d::UnitY()).toRotationMatrix(); }

// An independent transcription of the reference's asymmetric_3d_iou:
//   bbox = get_3d_bbox(scale) (3x8), transform_coordinates_3d(bbox, RT),
//   np.amax / np.amin over axis 0 (per corner, over x, y, z), overlap per
//   corner, intersection = prod(overlap) unless amin(overlap) < 0.
double ReferenceLegacyIoU(const Eigen::Matrix4d& rt_1, const Eigen::Matrix4d& rt_2, const Eigen::Vector3d& s_1,
                          const Eigen::Vector3d& s_2) {
  auto corners = [](const Eigen::Matrix4d& rt, const Eigen::Vector3d& s) {
    const double sign[8][3] = {{1, 1, 1},  {1, 1, -1},  {-1, 1, 1},  {-1, 1, -1},
                               {1, -1, 1}, {1, -1, -1}, {-1, -1, 1}, {-1, -1, -1}};
    Eigen::Matrix<double, 3, 8> out;
    for (int c = 0; c < 8; ++c) {
      const Eigen::Vector4d h(sign[c][0] * s(0) / 2, sign[c][1] * s(1) / 2, sign[c][2] * s(2) / 2, 1.0);
      const Eigen::Vector4d t = rt * h;
      out.col(c) = t.head<3>() / t(3);
    }
    return out;
  };
  const Eigen::Matrix<double, 3, 8> b1 = corners(rt_1, s_1), b2 = corners(rt_2, s_2);
  double overlap[8], range_1[8], range_2[8];
  for (int c = 0; c < 8; ++c) {
    const double max_1 = std::max({b1(0, c), b1(1, c), b1(2, c)});
    const double min_1 = std::min({b1(0, c), b1(1, c), b1(2, c)});
    const double max_2 = std::max({b2(0, c), b2(1, c), b2(2, c)});
    const double min_2 = std::min({b2(0, c), b2(1, c), b2(2, c)});
    overlap[c] = std::min(max_1, max_2) - std::max(min_1, min_2);
    range_1[c] = max_1 - min_1;
    range_2[c] = max_2 - min_2;
  }
  double intersection = 0.0;
  if (*std::min_element(overlap, overlap + 8) >= 0.0) {
    intersection = 1.0;
    for (double o : overlap) intersection *= o;
  }
  double v_1 = 1.0, v_2 = 1.0;
  for (int c = 0; c < 8; ++c) {
    v_1 *= range_1[c];
    v_2 *= range_2[c];
  }
  return intersection / (v_1 + v_2 - intersection);
}

TEST(NocsBoxIoUTest, LegacyModeIsTheReferenceFormula) {
  std::mt19937_64 rng(31);
  std::uniform_real_distribution<double> scale(0.1, 0.4), extent(0.2, 0.9), offset(-0.05, 0.05);
  int num_overlapping = 0;
  for (int k = 0; k < 200; ++k) {
    const Eigen::Vector3d t_1(offset(rng), offset(rng), 0.8 + offset(rng));
    const Eigen::Matrix4d rt_1 = Pose(scale(rng), RandomRotation(&rng), t_1);
    const Eigen::Matrix4d rt_2 =
        Pose(scale(rng), RandomRotation(&rng), t_1 + Eigen::Vector3d(offset(rng), offset(rng), offset(rng)));
    const Eigen::Vector3d s_1(extent(rng), extent(rng), extent(rng));
    const Eigen::Vector3d s_2(extent(rng), extent(rng), extent(rng));
    const double expected = ReferenceLegacyIoU(rt_1, rt_2, s_1, s_2);
    const double actual = NocsBoxIoU(rt_1, rt_2, s_1, s_2, IouMode::kLegacy);
    EXPECT_NEAR(actual, expected, 1e-12 * std::max(1.0, std::abs(expected))) << k;
    if (expected > 0.0) ++num_overlapping;
  }
  EXPECT_GT(num_overlapping, 50);  // the comparison is not only of zeros
}

TEST(NocsBoxIoUTest, LegacyModeOfIdenticalBoxesIsOne) {
  const Eigen::Matrix4d rt = Pose(0.3, RotY(0.4), {0.1, -0.1, 0.9});
  const Eigen::Vector3d size(0.5, 0.7, 0.5);
  EXPECT_NEAR(NocsBoxIoU(rt, rt, size, size, IouMode::kLegacy), 1.0, 1e-12);
}

TEST(NocsBoxIoUTest, ExactModeOfAxisAlignedBoxesIsTheTrueIoU) {
  // Box 1: scale 0.5, size (0.4, 0.6, 0.8) -> extents (0.2, 0.3, 0.4) at (0, 0, 1).
  // Box 2: scale 0.25, size (0.8, 0.8, 0.8) -> extents (0.2, 0.2, 0.2) at (0.05, 0.1, 1.1).
  // x: [-0.1, 0.1] vs [-0.05, 0.15] -> 0.15; y: [-0.15, 0.15] vs [0, 0.2] -> 0.15;
  // z: [0.8, 1.2] vs [1.0, 1.2] -> 0.2.
  const Eigen::Matrix4d rt_1 = Pose(0.5, Eigen::Matrix3d::Identity(), {0.0, 0.0, 1.0});
  const Eigen::Matrix4d rt_2 = Pose(0.25, Eigen::Matrix3d::Identity(), {0.05, 0.1, 1.1});
  const Eigen::Vector3d s_1(0.4, 0.6, 0.8), s_2(0.8, 0.8, 0.8);
  const double intersection = 0.15 * 0.15 * 0.2;
  const double expected = intersection / (0.2 * 0.3 * 0.4 + 0.2 * 0.2 * 0.2 - intersection);
  EXPECT_NEAR(NocsBoxIoU(rt_1, rt_2, s_1, s_2, IouMode::kExact), expected, 1e-12);
  EXPECT_NEAR(NocsBoxIoU(rt_2, rt_1, s_2, s_1, IouMode::kExact), expected, 1e-12);
  // Disjoint boxes have exact IoU 0.
  const Eigen::Matrix4d far = Pose(0.25, Eigen::Matrix3d::Identity(), {1.0, 0.0, 1.0});
  EXPECT_EQ(NocsBoxIoU(rt_1, far, s_1, s_2, IouMode::kExact), 0.0);
  // The legacy formula is not a box IoU: these disjoint boxes "overlap" (it
  // compares per corner the ranges of x, y and z). As the reference.
  EXPECT_NEAR(NocsBoxIoU(rt_1, far, s_1, s_2, IouMode::kLegacy), ReferenceLegacyIoU(rt_1, far, s_1, s_2), 1e-12);
  EXPECT_GT(NocsBoxIoU(rt_1, far, s_1, s_2, IouMode::kLegacy), 0.2);
  // Apart along (1, 1, 1), every coordinate range separates: legacy 0 too.
  const Eigen::Matrix4d far_diagonal = Pose(0.25, Eigen::Matrix3d::Identity(), {2.0, 2.0, 3.0});
  EXPECT_EQ(NocsBoxIoU(rt_1, far_diagonal, s_1, s_2, IouMode::kLegacy), 0.0);
  EXPECT_EQ(NocsBoxIoU(rt_1, far_diagonal, s_1, s_2, IouMode::kExact), 0.0);
}

TEST(NocsBoxIoUTest, ExactModeOfABoxAndItself45DegreesAboutY) {
  // A cube and the same cube turned 45° about y: an octagonal prism of
  // volume 2 (√2 - 1) (in units of the cube's side cubed).
  const Eigen::Matrix4d rt_1 = Pose(0.2, Eigen::Matrix3d::Identity(), {0.0, 0.0, 1.0});
  const Eigen::Matrix4d rt_2 = Pose(0.2, RotY(M_PI / 4), {0.0, 0.0, 1.0});
  const Eigen::Vector3d size = Eigen::Vector3d::Ones();
  const double octagon = 2.0 * (std::sqrt(2.0) - 1.0);
  EXPECT_NEAR(NocsBoxIoU(rt_1, rt_2, size, size, IouMode::kExact), octagon / (2.0 - octagon), 1e-12);
}

// A "bottle" (y-symmetric) box pair: ground truth, and the prediction turned
// about its own y axis.
struct SymmetricPair {
  Eigen::Matrix4d gt, pred;
  Eigen::Vector3d size;
};

SymmetricPair TurnedAboutY(double degrees) {
  SymmetricPair p;
  const Eigen::Matrix3d r = Eigen::AngleAxisd(0.3, Eigen::Vector3d(1.0, 0.5, -0.2).normalized()).toRotationMatrix();
  p.gt = Pose(0.25, r, {0.05, -0.02, 0.9});
  p.pred = Pose(0.25, r * RotY(degrees * M_PI / 180.0), {0.05, -0.02, 0.9});
  p.size = Eigen::Vector3d(0.3, 0.8, 0.5);  // non-square cross-section: turning matters
  return p;
}

// The reference's symmetric IoU, computed from the plain one: max over the
// 20 turns of box 1 about its y axis by 2πi/20.
double MaxOverTwentyTurns(const SymmetricPair& p, IouMode mode) {
  double best = 0.0;
  for (int i = 0; i < 20; ++i) {
    Eigen::Matrix4d turn = Eigen::Matrix4d::Identity();
    turn.topLeftCorner<3, 3>() = RotY(2.0 * M_PI * i / 20.0);
    best = std::max(best, NocsBoxIoU(p.pred * turn, p.gt, p.size, p.size, mode));
  }
  return best;
}

TEST(SymmetricNocsBoxIoUTest, BottleTurnedAboutY) {
  const SymmetricPair p = TurnedAboutY(37.0);
  for (IouMode mode : {IouMode::kLegacy, IouMode::kExact}) {
    SCOPED_TRACE(mode == IouMode::kLegacy ? "legacy" : "exact");
    const double plain = NocsBoxIoU(p.pred, p.gt, p.size, p.size, mode);
    const double symmetric = SymmetricNocsBoxIoU(p.pred, p.gt, p.size, p.size, Category::kBottle, Category::kBottle,
                                                 /*handle_visible=*/true, mode);
    EXPECT_GT(symmetric, plain);  // strictly: the 37° turn costs overlap
    if (mode == IouMode::kLegacy) {
      EXPECT_EQ(symmetric, MaxOverTwentyTurns(p, mode));
      // The best turn, -36°, leaves 1°: close to 1 but not 1.
      EXPECT_GT(symmetric, 0.95);
      EXPECT_LT(symmetric, 1.0 - 1e-6);
    } else {
      // Exact: every angle counts, so the 37° turn is undone entirely.
      EXPECT_GT(symmetric, MaxOverTwentyTurns(p, mode));
      EXPECT_NEAR(symmetric, 1.0, 1e-7);
    }
    for (Category category : {Category::kBowl, Category::kCan}) {
      EXPECT_EQ(SymmetricNocsBoxIoU(p.pred, p.gt, p.size, p.size, category, category, true, mode), symmetric);
    }
  }
}

TEST(SymmetricNocsBoxIoUTest, ExactModeFindsTheBestTurnBetweenTheTwenty) {
  // 9° is half a step: the farthest from the 20 turns.
  for (double degrees : {9.0, 27.0, 171.0, -81.0}) {
    const SymmetricPair p = TurnedAboutY(degrees);
    EXPECT_NEAR(
        SymmetricNocsBoxIoU(p.pred, p.gt, p.size, p.size, Category::kBowl, Category::kBowl, true, IouMode::kExact), 1.0,
        1e-7)
        << degrees;
    EXPECT_LT(MaxOverTwentyTurns(p, IouMode::kExact), 0.95) << degrees;
  }
}

TEST(SymmetricNocsBoxIoUTest, TurnByAMultipleOf18DegreesIsUndone) {
  // 36° = 2 steps of 2π/20: the turn by 324° brings the prediction back.
  const SymmetricPair p = TurnedAboutY(36.0);
  for (IouMode mode : {IouMode::kLegacy, IouMode::kExact}) {
    EXPECT_LT(NocsBoxIoU(p.pred, p.gt, p.size, p.size, mode), 0.95);
    EXPECT_NEAR(SymmetricNocsBoxIoU(p.pred, p.gt, p.size, p.size, Category::kBottle, Category::kBottle, true, mode),
                1.0, 1e-9);
  }
}

TEST(SymmetricNocsBoxIoUTest, AsymmetricCasesAreThePlainIoU) {
  const SymmetricPair p = TurnedAboutY(37.0);
  for (IouMode mode : {IouMode::kLegacy, IouMode::kExact}) {
    const double plain = NocsBoxIoU(p.pred, p.gt, p.size, p.size, mode);
    // Laptop and camera have no symmetry; a mug with a visible handle neither.
    EXPECT_EQ(SymmetricNocsBoxIoU(p.pred, p.gt, p.size, p.size, Category::kLaptop, Category::kLaptop, false, mode),
              plain);
    EXPECT_EQ(SymmetricNocsBoxIoU(p.pred, p.gt, p.size, p.size, Category::kCamera, Category::kCamera, false, mode),
              plain);
    EXPECT_EQ(SymmetricNocsBoxIoU(p.pred, p.gt, p.size, p.size, Category::kMug, Category::kMug, true, mode), plain);
    // A mug with its handle hidden is symmetric.
    EXPECT_EQ(SymmetricNocsBoxIoU(p.pred, p.gt, p.size, p.size, Category::kMug, Category::kMug, false, mode),
              SymmetricNocsBoxIoU(p.pred, p.gt, p.size, p.size, Category::kBottle, Category::kBottle, true, mode));
    // Different categories: no symmetry is used.
    EXPECT_EQ(SymmetricNocsBoxIoU(p.pred, p.gt, p.size, p.size, Category::kBottle, Category::kCan, true, mode), plain);
  }
}

}  // namespace
}  // namespace gcasp
