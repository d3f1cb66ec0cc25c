// The dataset pipeline end to end on a small synthetic dataset with the
// bundled shape models: oracle labels, estimates scored by the benchmark,
// the z* cache, and the ablation study's files.
#include <unistd.h>

#include <filesystem>

#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "gcasp/core/file_util.h"
#include "gcasp/eval/eval_input.h"
#include "gcasp/pipeline/estimate_dataset.h"
#include "gcasp/pipeline/estimate_study.h"
#include "support/scene_dataset.h"

#ifndef GCASP_SOURCE_DIR
#error "GCASP_SOURCE_DIR must be defined"
#endif

namespace gcasp {
namespace {
namespace fs = std::filesystem;
using ::testing::HasSubstr;

// Two frames of 4 objects, no distractors (generated once per test binary).
const fs::path& SmallDataset() {
  static const fs::path dir = [] {
    const fs::path d = fs::temp_directory_path() / ("gcasp_pipeline_test_" + std::to_string(::getpid()));
    testing::WriteSmallSceneDataset(d, {});
    return d;
  }();
  return dir;
}

DatasetEstimateOptions SmallOptions() {
  DatasetEstimateOptions o;
  o.data_dir = SmallDataset();
  o.models_root = fs::path(GCASP_SOURCE_DIR) / "assets/models/shape";
  o.oracle_fit.iterations = 60;
  o.oracle_fit.points_per_iteration = 1024;
  o.oracle_surface_points = 2000;
  o.chamfer_points = 1000;
  return o;
}

TEST(EstimateDataset, OracleEstimatesScoreWellAndTheCacheGivesTheSameResults) {
  const fs::path cache = SmallDataset() / "oracle_cache.json";
  fs::remove(cache);
  DatasetEstimateOptions options = SmallOptions();
  options.oracle_cache = cache;
  const DatasetObservations fitted = ReadDatasetObservations(options);
  ASSERT_TRUE(fs::exists(cache));
  ASSERT_EQ(fitted.frames.size(), 2u);
  ASSERT_EQ(fitted.objects.size(), 8u);
  const DatasetObservations cached = ReadDatasetObservations(options);
  ASSERT_EQ(cached.oracle_shapes.size(), fitted.oracle_shapes.size());
  for (size_t i = 0; i < fitted.oracle_shapes.size(); ++i) {
    EXPECT_TRUE(cached.oracle_shapes[i].z.isApprox(fitted.oracle_shapes[i].z, 1e-6f)) << i;
    EXPECT_DOUBLE_EQ(cached.oracle_shapes[i].chamfer, fitted.oracle_shapes[i].chamfer) << i;
  }

  const DatasetEstimateResult a = EstimateObservations(fitted, options), b = EstimateObservations(cached, options);
  ASSERT_EQ(a.objects.size(), 8u);
  int estimated = 0;
  for (size_t i = 0; i < a.objects.size(); ++i) {
    const ObjectRecord& r = a.objects[i];
    EXPECT_EQ(r.reason, b.objects[i].reason);
    EXPECT_DOUBLE_EQ(r.score, b.objects[i].score);
    if (!r.reason.empty()) continue;
    ++estimated;
    // z* reconstructs the ground truth; the estimate is close to it.
    EXPECT_GT(r.oracle_chamfer, 0.0);
    EXPECT_LT(r.oracle_chamfer, 1.5e-3) << r.model;
    EXPECT_LT(r.chamfer, 6e-3) << r.model;
  }
  EXPECT_EQ(estimated, 8);
  // Poses under oracle labels: within 10 degrees and 2 cm (symmetric
  // categories by the benchmark's rules) for nearly every object.
  const MapResult map = ComputeMap(a.frames);
  EXPECT_GT(GetStandardMetrics(map, std::nullopt).deg10_cm2, 0.0);
  int good = 0, total = 0;
  for (const EvalFrame& f : a.frames) {
    for (size_t g = 0; g < f.gt_categories.size(); ++g) {
      ++total;
      for (size_t p = 0; p < f.pred_categories.size(); ++p) {
        if (f.pred_categories[p] != f.gt_categories[g]) continue;
        const Eigen::Vector3d dt =
            f.pred_camera_from_object[p].block<3, 1>(0, 3) - f.gt_camera_from_object[g].block<3, 1>(0, 3);
        if (dt.norm() < 0.02) ++good;
      }
    }
  }
  EXPECT_GE(good, total - 1);
}

TEST(EstimateStudy, WritesEveryVariantAndTheMeanShapeIsWorse) {
  EstimateStudyOptions options;
  options.dataset = SmallOptions();
  options.output_dir = SmallDataset() / "study";
  for (EstimateVariant& v : PaperAblations(ObjectEstimateOptions(), 1)) {
    if (v.name == "optimised" || v.name == "mean_shape" || v.name == "descriptors_1000000") {
      options.variants.push_back(std::move(v));
    }
  }
  ASSERT_EQ(options.variants.size(), 3u);
  const EstimateStudyResult result = RunEstimateStudy(options);
  ASSERT_EQ(result.variants.size(), 3u);
  EXPECT_EQ(result.num_objects, 8);
  const VariantOutcome& optimised = result.variants[0];
  const VariantOutcome& mean = result.variants[1];
  EXPECT_EQ(optimised.num_estimated, 8);
  EXPECT_EQ(mean.num_estimated, 8);
  EXPECT_EQ(result.variants[2].num_frames, 1);  // heavy variants: the first frames only
  // The optimised shape beats the mean shape (the paper's Table 2).
  EXPECT_LT(optimised.chamfer_x1e3[kNumCategories], mean.chamfer_x1e3[kNumCategories]);
  // Files: the tables, the JSON and each variant's predictions, which
  // gcasp eval reads back.
  EXPECT_THAT(ReadTextFile(options.output_dir / "study.md"), HasSubstr("| optimised | 8/8 |"));
  const nlohmann::json j = nlohmann::json::parse(ReadTextFile(options.output_dir / "study.json"));
  EXPECT_EQ(j.at("variants").size(), 3u);
  EXPECT_EQ(ReadEvalFrames(options.output_dir / "mean_shape.json").size(), 2u);
}

TEST(EstimateStudy, OptionErrorsNameTheField) {
  EstimateStudyOptions options;
  options.dataset = SmallOptions();
  options.output_dir = "unused";
  EXPECT_THROW(
      {
        try {
          options.Check();
        } catch (const std::invalid_argument& e) {
          EXPECT_THAT(e.what(), HasSubstr("variants is empty"));
          throw;
        }
      },
      std::invalid_argument);
  options.variants = PaperAblations(ObjectEstimateOptions(), 1);
  options.variants.push_back(options.variants.front());
  try {
    options.Check();
    FAIL() << "duplicate accepted";
  } catch (const std::invalid_argument& e) {
    EXPECT_THAT(e.what(), HasSubstr("duplicate name 'optimised'"));
  }
}

}  // namespace
}  // namespace gcasp
