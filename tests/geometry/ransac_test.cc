#include "gcasp/geometry/ransac.h"

#include <gtest/gtest.h>

#include <optional>
#include <vector>

namespace gcasp {
namespace {

struct Count {
  int num_inliers = -1;
  bool BetterThan(const Count& other) const { return num_inliers > other.num_inliers; }
};

TEST(RunRansacLoop, KeepsTheFirstBestModelAndRunsEveryIterationWithoutConfidence) {
  // Models 0, 1, 2, ... score 3, 7, 7, 2, 7, ...: the first 7 is kept.
  const std::vector<int> inliers = {3, 7, 7, 2, 7, 1};
  int next = 0;
  const auto result = RunRansacLoop<int, Count>(
      {.max_iterations = 6}, [&]() -> std::optional<int> { return next++; },
      [&](int model) { return Count{inliers[static_cast<size_t>(model)]}; });
  ASSERT_TRUE(result.model);
  EXPECT_EQ(*result.model, 1);
  EXPECT_EQ(result.score.num_inliers, 7);
  EXPECT_EQ(result.iterations, 6);
  EXPECT_FALSE(result.converged);
}

TEST(RunRansacLoop, StopsOnceASampleOfInliersOnlyIsLikelyEnough) {
  // 90 of 100 data inliers, samples of 3: log(0.001) / log(1 - 0.9^3) = 5.3,
  // so 6 iterations; all inliers: at once.
  int draws = 0;
  const auto fit = [&]() -> std::optional<int> { return draws++; };
  const auto most =
      RunRansacLoop<int, Count>({.max_iterations = 1000, .confidence = 0.999, .sample_size = 3, .num_data = 100}, fit,
                                [](int) { return Count{90}; });
  EXPECT_EQ(most.iterations, 6);
  EXPECT_TRUE(most.converged);
  const auto all =
      RunRansacLoop<int, Count>({.max_iterations = 1000, .confidence = 0.999, .sample_size = 3, .num_data = 100}, fit,
                                [](int) { return Count{100}; });
  EXPECT_EQ(all.iterations, 1);
}

TEST(RunRansacLoop, DegenerateSamplesGiveNoModel) {
  const auto result = RunRansacLoop<int, Count>(
      {.max_iterations = 5, .confidence = 0.99, .sample_size = 3, .num_data = 10},
      []() -> std::optional<int> { return std::nullopt; }, [](int) { return Count{10}; });
  EXPECT_FALSE(result.model);
  EXPECT_EQ(result.iterations, 5);
  EXPECT_FALSE(result.converged);
}

}  // namespace
}  // namespace gcasp
