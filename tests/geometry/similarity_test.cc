#include "gcasp/geometry/similarity.h"

#include <cmath>
#include <limits>
#include <random>
#include <stdexcept>
#include <string>
#include <vector>

#include <gtest/gtest.h>
#include <Eigen/Geometry>

namespace gcasp {
namespace {

Sim3d KnownSim3() {
  return Sim3d(1.7, Eigen::Matrix3d(Eigen::AngleAxisd(0.9, Eigen::Vector3d(1.0, 2.0, -0.5).normalized())),
               Eigen::Vector3d(0.3, -1.2, 2.0));
}

Eigen::Matrix3Xd RandomPoints(int n, std::mt19937_64* rng) {
  std::uniform_real_distribution<double> uniform(-1.0, 1.0);
  Eigen::Matrix3Xd points(3, n);
  for (int i = 0; i < n; ++i) points.col(i) << uniform(*rng), uniform(*rng), uniform(*rng);
  return points;
}

// Angle of R_a R_b^T in radians.
double RotationAngle(const Eigen::Matrix3d& a, const Eigen::Matrix3d& b) {
  return Eigen::AngleAxisd(a * b.transpose()).angle();
}

void ExpectSim3Near(const Sim3d& actual, const Sim3d& expected, double tolerance) {
  EXPECT_NEAR(actual.scale, expected.scale, tolerance * expected.scale);
  EXPECT_LT((actual.RotationMatrix() - expected.RotationMatrix()).cwiseAbs().maxCoeff(), tolerance);
  EXPECT_LT((actual.translation - expected.translation).cwiseAbs().maxCoeff(), tolerance);
}

TEST(EstimateSim3Test, RecoversAKnownSim3FromNoiseFreePoints) {
  std::mt19937_64 rng(7);
  const Eigen::Matrix3Xd source = RandomPoints(20, &rng);
  const Sim3d truth = KnownSim3();
  const std::optional<Sim3d> estimate = EstimateSim3(source, truth * source);
  ASSERT_TRUE(estimate.has_value());
  ExpectSim3Near(*estimate, truth, 1e-9);
  EXPECT_NEAR(estimate->rotation.norm(), 1.0, 1e-15);
}

TEST(EstimateSim3Test, ThreeOrCoplanarPointsSuffice) {
  const Sim3d truth = KnownSim3();
  Eigen::Matrix3Xd three(3, 3);
  three << 0.0, 1.0, 0.0,  //
      0.0, 0.0, 2.0,       //
      0.0, 0.5, 0.0;
  const std::optional<Sim3d> from_three = EstimateSim3(three, truth * three);
  ASSERT_TRUE(from_three.has_value());
  ExpectSim3Near(*from_three, truth, 1e-9);

  // Points on the plane z = 0.3 (rank-2 covariance).
  std::mt19937_64 rng(11);
  Eigen::Matrix3Xd planar = RandomPoints(12, &rng);
  planar.row(2).setConstant(0.3);
  const std::optional<Sim3d> from_planar = EstimateSim3(planar, truth * planar);
  ASSERT_TRUE(from_planar.has_value());
  ExpectSim3Near(*from_planar, truth, 1e-9);
}

TEST(EstimateSim3Test, IsTheLeastSquaresFitForNoisyPoints) {
  // The Umeyama solution minimises the sum of squared residuals: any small
  // change of the estimate increases it.
  std::mt19937_64 rng(3);
  std::normal_distribution<double> noise(0.0, 0.01);
  const Eigen::Matrix3Xd source = RandomPoints(50, &rng);
  Eigen::Matrix3Xd target = KnownSim3() * source;
  for (Eigen::Index i = 0; i < target.size(); ++i) target.data()[i] += noise(rng);
  const std::optional<Sim3d> estimate = EstimateSim3(source, target);
  ASSERT_TRUE(estimate.has_value());
  auto cost = [&](const Sim3d& t) { return (t * source - target).squaredNorm(); };
  const double best = cost(*estimate);
  for (int k = 0; k < 7; ++k) {
    for (double delta : {-1e-4, 1e-4}) {
      Sim3d perturbed = *estimate;
      if (k == 0) perturbed.scale += delta;
      if (k >= 1 && k <= 3) perturbed.translation(k - 1) += delta;
      if (k >= 4) {
        perturbed.rotation =
            Eigen::Quaterniond(Eigen::AngleAxisd(delta, Eigen::Vector3d::Unit(k - 4))) * perturbed.rotation;
      }
      EXPECT_GT(cost(perturbed), best) << "parameter " << k << " delta " << delta;
    }
  }
  ExpectSim3Near(*estimate, KnownSim3(), 0.02);
}

TEST(EstimateSim3Test, DegenerateInputGivesNothing) {
  const Sim3d truth = KnownSim3();
  std::mt19937_64 rng(5);
  const Eigen::Matrix3Xd random = RandomPoints(10, &rng);
  EXPECT_FALSE(EstimateSim3(Eigen::Matrix3Xd(3, 0), Eigen::Matrix3Xd(3, 0)).has_value());
  EXPECT_FALSE(EstimateSim3(random.leftCols(1), (truth * random).leftCols(1)).has_value());
  EXPECT_FALSE(EstimateSim3(random.leftCols(2), (truth * random).leftCols(2)).has_value());

  // Collinear points: p = a + t d.
  Eigen::Matrix3Xd line(3, 10);
  for (int i = 0; i < 10; ++i) {
    line.col(i) = Eigen::Vector3d(0.1, 0.2, 0.3) + (0.25 * i - 1.0) * Eigen::Vector3d(1.0, -2.0, 0.5);
  }
  EXPECT_FALSE(EstimateSim3(line, truth * line).has_value());
  // Coincident points.
  const Eigen::Matrix3Xd same = Eigen::Matrix3Xd::Constant(3, 5, 0.4);
  EXPECT_FALSE(EstimateSim3(same, truth * same).has_value());
  // A non-degenerate source mapped onto a line.
  EXPECT_FALSE(EstimateSim3(random, line).has_value());

  for (double bad : {std::numeric_limits<double>::quiet_NaN(), std::numeric_limits<double>::infinity()}) {
    Eigen::Matrix3Xd source = random;
    Eigen::Matrix3Xd target = truth * random;
    source(1, 3) = bad;
    EXPECT_FALSE(EstimateSim3(source, truth * random).has_value()) << bad;
    target(2, 7) = bad;
    EXPECT_FALSE(EstimateSim3(random, target).has_value()) << bad;
  }
}

// 100 pairs: 60 inliers with small Gaussian noise, 40 gross outliers displaced
// by 0.1 .. 1.0 (10 to 100 times the inlier threshold) from the true target.
struct OutlierProblem {
  Eigen::Matrix3Xd source;
  Eigen::Matrix3Xd target;
  std::vector<char> is_inlier;
};

OutlierProblem MakeOutlierProblem(double noise_sigma) {
  constexpr int kNumPairs = 100;
  std::mt19937_64 rng(2024);
  std::normal_distribution<double> noise(0.0, noise_sigma);
  std::uniform_real_distribution<double> uniform(0.0, 1.0);
  OutlierProblem p;
  p.source = RandomPoints(kNumPairs, &rng);
  p.target = KnownSim3() * p.source;
  p.is_inlier.assign(kNumPairs, 1);
  // Outliers scattered through the set, not in a block.
  for (int i = 0; i < kNumPairs; ++i) p.is_inlier[i] = (i % 5 == 1 || i % 5 == 3) ? 0 : 1;
  for (int i = 0; i < kNumPairs; ++i) {
    if (p.is_inlier[i]) {
      for (int r = 0; r < 3; ++r) p.target(r, i) += noise(rng);
    } else {
      const Eigen::Vector3d direction = RandomPoints(1, &rng).col(0).normalized();
      p.target.col(i) += (0.1 + 0.9 * uniform(rng)) * direction;
    }
  }
  return p;
}

Eigen::Matrix3Xd Select(const Eigen::Matrix3Xd& points, const std::vector<char>& mask) {
  Eigen::Matrix3Xd out(3, std::count(mask.begin(), mask.end(), 1));
  Eigen::Index j = 0;
  for (Eigen::Index i = 0; i < points.cols(); ++i) {
    if (mask[i]) out.col(j++) = points.col(i);
  }
  return out;
}

TEST(EstimateSim3RansacTest, RecoversTheSim3Despite40PercentOutliers) {
  constexpr double kSigma = 1e-4;
  const OutlierProblem p = MakeOutlierProblem(kSigma);
  RansacSim3Options options;
  options.inlier_threshold = 0.01;
  options.seed = 17;
  const std::optional<RansacSim3Result> result = EstimateSim3Ransac(p.source, p.target, options);
  ASSERT_TRUE(result.has_value());

  // The inlier set is exactly the true one.
  EXPECT_EQ(result->inlier_mask, p.is_inlier);
  EXPECT_EQ(result->num_inliers, 60);

  // The model is the least-squares fit to the true inliers...
  const std::optional<Sim3d> least_squares = EstimateSim3(Select(p.source, p.is_inlier), Select(p.target, p.is_inlier));
  ASSERT_TRUE(least_squares.has_value());
  ExpectSim3Near(result->target_from_source, *least_squares, 1e-12);

  // ...so it is within the noise of the truth: with 60 points of unit spread
  // and sigma = 1e-4 the parameter errors are ~sigma / sqrt(60) ~ 1.3e-5;
  // allow ~8 standard deviations.
  const Sim3d truth = KnownSim3();
  EXPECT_NEAR(result->target_from_source.scale, truth.scale, 1e-4 * truth.scale);
  EXPECT_LT(RotationAngle(result->target_from_source.RotationMatrix(), truth.RotationMatrix()), 1e-4);
  EXPECT_LT((result->target_from_source.translation - truth.translation).norm(), 1e-4);

  // The reported RMSE is that of the inliers under the returned model, and of
  // the order of the noise (sqrt(3) sigma per point).
  const Eigen::Matrix3Xd residuals =
      result->target_from_source * Select(p.source, p.is_inlier) - Select(p.target, p.is_inlier);
  EXPECT_NEAR(result->inlier_rmse, std::sqrt(residuals.colwise().squaredNorm().mean()), 1e-15);
  EXPECT_GT(result->inlier_rmse, 0.5 * std::sqrt(3.0) * kSigma);
  EXPECT_LT(result->inlier_rmse, 2.0 * std::sqrt(3.0) * kSigma);

  // With 60 % inliers adaptive RANSAC needs ~log(0.001) / log(1 - 0.6^3) = 29
  // iterations, far below the cap.
  EXPECT_EQ(result->termination, RansacSim3Result::Termination::kConverged);
  EXPECT_GE(result->num_iterations, 1);
  EXPECT_LT(result->num_iterations, options.max_iterations);
}

// Without the scale, a rigid motion: s = 1 exactly, and the motion of
// points that moved rigidly comes back, outliers and all.
TEST(EstimateSim3RansacTest, WithoutScaleARigidMotion) {
  std::mt19937_64 rng(5);
  Sim3d rigid = KnownSim3();
  rigid.scale = 1.0;
  Eigen::Matrix3Xd source = RandomPoints(50, &rng);
  Eigen::Matrix3Xd target = rigid * source;
  for (int i = 0; i < 50; i += 5) target.col(i) += Eigen::Vector3d(0.3, -0.2, 0.5);
  RansacSim3Options options;
  options.with_scale = false;
  const std::optional<RansacSim3Result> result = EstimateSim3Ransac(source, target, options);
  ASSERT_TRUE(result.has_value());
  EXPECT_EQ(result->target_from_source.scale, 1.0);
  EXPECT_EQ(result->num_inliers, 40);
  ExpectSim3Near(result->target_from_source, rigid, 1e-9);
  // The same points scaled are no rigid motion: the scale is not taken up.
  const std::optional<Sim3d> scaled = EstimateSim3(source, 2.0 * target, /*with_scale=*/false);
  ASSERT_TRUE(scaled.has_value());
  EXPECT_EQ(scaled->scale, 1.0);
}

TEST(EstimateSim3RansacTest, NoiseFreeInliersAreFitExactly) {
  const OutlierProblem p = MakeOutlierProblem(0.0);
  const std::optional<RansacSim3Result> result = EstimateSim3Ransac(p.source, p.target, RansacSim3Options());
  ASSERT_TRUE(result.has_value());
  EXPECT_EQ(result->inlier_mask, p.is_inlier);
  ExpectSim3Near(result->target_from_source, KnownSim3(), 1e-9);
  EXPECT_LT(result->inlier_rmse, 1e-12);
}

TEST(EstimateSim3RansacTest, SameSeedSameResult) {
  const OutlierProblem p = MakeOutlierProblem(1e-3);
  RansacSim3Options options;
  options.seed = 99;
  const std::optional<RansacSim3Result> a = EstimateSim3Ransac(p.source, p.target, options);
  const std::optional<RansacSim3Result> b = EstimateSim3Ransac(p.source, p.target, options);
  ASSERT_TRUE(a.has_value());
  ASSERT_TRUE(b.has_value());
  EXPECT_EQ(a->num_iterations, b->num_iterations);
  EXPECT_EQ(a->inlier_mask, b->inlier_mask);
  EXPECT_EQ(a->num_inliers, b->num_inliers);
  EXPECT_EQ(a->inlier_rmse, b->inlier_rmse);
  EXPECT_EQ(a->target_from_source.ToMatrix(), b->target_from_source.ToMatrix());
  EXPECT_EQ(a->termination, b->termination);
  // Other seeds find the same inliers on this easy problem.
  for (uint64_t seed : {1u, 2u, 3u}) {
    options.seed = seed;
    const std::optional<RansacSim3Result> c = EstimateSim3Ransac(p.source, p.target, options);
    ASSERT_TRUE(c.has_value());
    EXPECT_EQ(c->inlier_mask, p.is_inlier) << seed;
  }
}

TEST(EstimateSim3RansacTest, TerminationAndIterationCount) {
  // All pairs are exact inliers: the first sample explains every pair, the
  // adaptive count drops to 1, and RANSAC stops after one iteration.
  std::mt19937_64 rng(8);
  const Eigen::Matrix3Xd source = RandomPoints(30, &rng);
  const Eigen::Matrix3Xd target = KnownSim3() * source;
  RansacSim3Options options;
  std::optional<RansacSim3Result> result = EstimateSim3Ransac(source, target, options);
  ASSERT_TRUE(result.has_value());
  EXPECT_EQ(result->num_iterations, 1);
  EXPECT_EQ(result->termination, RansacSim3Result::Termination::kConverged);
  EXPECT_EQ(result->num_inliers, 30);
  ExpectSim3Near(result->target_from_source, KnownSim3(), 1e-9);
  // The same with a cap of one iteration: the cap was what ended the loop.
  options.max_iterations = 1;
  result = EstimateSim3Ransac(source, target, options);
  ASSERT_TRUE(result.has_value());
  EXPECT_EQ(result->num_iterations, 1);
  EXPECT_EQ(result->termination, RansacSim3Result::Termination::kMaxIterations);
}

TEST(EstimateSim3RansacTest, TooFewInliersGivesNothing) {
  const OutlierProblem p = MakeOutlierProblem(1e-4);
  RansacSim3Options options;
  options.min_num_inliers = 61;  // only 60 inliers exist
  EXPECT_FALSE(EstimateSim3Ransac(p.source, p.target, options).has_value());
  options.min_num_inliers = 60;
  EXPECT_TRUE(EstimateSim3Ransac(p.source, p.target, options).has_value());

  // Fewer pairs than min_num_inliers.
  options = RansacSim3Options();
  EXPECT_FALSE(EstimateSim3Ransac(p.source.leftCols(2), p.target.leftCols(2), options).has_value());
  options.min_num_inliers = 10;
  EXPECT_FALSE(EstimateSim3Ransac(p.source.leftCols(9), p.target.leftCols(9), options).has_value());

  // Unrelated point sets: no Sim3 explains 10 pairs within 1 mm.
  std::mt19937_64 rng(1);
  const Eigen::Matrix3Xd a = RandomPoints(50, &rng);
  const Eigen::Matrix3Xd b = RandomPoints(50, &rng);
  options.inlier_threshold = 1e-3;
  options.max_iterations = 200;
  EXPECT_FALSE(EstimateSim3Ransac(a, b, options).has_value());
}

TEST(RansacSim3OptionsTest, CheckThrowsNamingTheField) {
  EXPECT_NO_THROW(RansacSim3Options().Check());
  struct Case {
    const char* field;
    RansacSim3Options options;
  };
  std::vector<Case> cases;
  auto add = [&](const char* field, auto mutate) {
    RansacSim3Options o;
    mutate(o);
    cases.push_back({field, o});
  };
  constexpr double kNan = std::numeric_limits<double>::quiet_NaN();
  constexpr double kInf = std::numeric_limits<double>::infinity();
  add("inlier_threshold", [](RansacSim3Options& o) { o.inlier_threshold = 0.0; });
  add("inlier_threshold", [](RansacSim3Options& o) { o.inlier_threshold = -0.01; });
  add("inlier_threshold", [&](RansacSim3Options& o) { o.inlier_threshold = kNan; });
  add("inlier_threshold", [&](RansacSim3Options& o) { o.inlier_threshold = kInf; });
  add("max_iterations", [](RansacSim3Options& o) { o.max_iterations = 0; });
  add("max_iterations", [](RansacSim3Options& o) { o.max_iterations = -5; });
  add("confidence", [](RansacSim3Options& o) { o.confidence = 0.0; });
  add("confidence", [](RansacSim3Options& o) { o.confidence = 1.0; });
  add("confidence", [](RansacSim3Options& o) { o.confidence = 1.5; });
  add("confidence", [&](RansacSim3Options& o) { o.confidence = kNan; });
  add("min_num_inliers", [](RansacSim3Options& o) { o.min_num_inliers = 2; });
  add("min_num_inliers", [](RansacSim3Options& o) { o.min_num_inliers = 0; });
  const OutlierProblem p = MakeOutlierProblem(0.0);
  for (const Case& c : cases) {
    try {
      c.options.Check();
      ADD_FAILURE() << "no throw for a bad " << c.field;
    } catch (const std::invalid_argument& e) {
      EXPECT_NE(std::string(e.what()).find(c.field), std::string::npos) << e.what();
    }
    // The estimator checks its options too.
    EXPECT_THROW(EstimateSim3Ransac(p.source, p.target, c.options), std::invalid_argument) << c.field;
  }
}

}  // namespace
}  // namespace gcasp
