#include "gcasp/eval/map.h"

#include <cmath>
#include <fstream>
#include <limits>
#include <stdexcept>
#include <string>
#include <vector>

#include <gtest/gtest.h>
#include <Eigen/Geometry>

#include <nlohmann/json.hpp>
#include "support/poses.h"

#include "gcasp/eval/eval_input.h"
#include "support/test_data.h"

namespace gcasp {
namespace {
using nlohmann::json;

const char* const kCategoryKeys[kNumCategories + 1] = {"bottle", "bowl", "camera", "can", "laptop", "mug", "mean"};

std::optional<Category> CategoryOfIndex(int c) {
  return c < kNumCategories ? std::optional<Category>(static_cast<Category>(c + 1)) : std::nullopt;
}

// ---------------------------------------------------------------------------
// The reference fixture: 80 frames evaluated by the reference (SPD) code.

TEST(ComputeMapFixtureTest, ReproducesTheReferenceEvaluator) {
  GCASP_REQUIRE_SHARED(fixture, "fixtures/nocs_eval.json");
  const std::vector<EvalFrame> frames = ReadEvalFrames(fixture);
  ASSERT_EQ(frames.size(), 80u);
  std::ifstream in(fixture);
  const json root = json::parse(in);
  const json& expected = root.at("expected");
  // Despite its name, this holds APs in 0..1, indexed by the IoU threshold in
  // percent (index 25 is IoU25).
  const json& curves = root.at("expected_iou_aps_by_threshold_percent");

  const MapResult result = ComputeMap(frames);  // the reference settings
  int total_gt = 0;
  for (int c = 0; c < kNumCategories; ++c) {
    EXPECT_GT(result.num_gt[c], 0) << kCategoryKeys[c];
    EXPECT_GT(result.num_pred[c], 0) << kCategoryKeys[c];
    total_gt += result.num_gt[c];
  }
  EXPECT_GT(total_gt, 80);

  for (int c = 0; c <= kNumCategories; ++c) {
    const std::string key = kCategoryKeys[c];
    SCOPED_TRACE(key);
    const json& e = expected.at(key);
    const StandardMetrics m = GetStandardMetrics(result, CategoryOfIndex(c));
    EXPECT_NEAR(m.iou25, e.at("IoU25").get<double>(), 1e-9);
    EXPECT_NEAR(m.iou50, e.at("IoU50").get<double>(), 1e-9);
    EXPECT_NEAR(m.iou75, e.at("IoU75").get<double>(), 1e-9);
    EXPECT_NEAR(m.deg5_cm2, e.at("5deg2cm").get<double>(), 1e-9);
    EXPECT_NEAR(m.deg5_cm5, e.at("5deg5cm").get<double>(), 1e-9);
    EXPECT_NEAR(m.deg10_cm2, e.at("10deg2cm").get<double>(), 1e-9);
    EXPECT_NEAR(m.deg10_cm5, e.at("10deg5cm").get<double>(), 1e-9);

    const std::vector<double> curve = curves.at(key).get<std::vector<double>>();
    ASSERT_EQ(curve.size(), 101u);
    ASSERT_EQ(result.iou_ap[c].size(), 101u);
    // The fixture is self-consistent (and in 0..1, not percent).
    EXPECT_EQ(curve[25], e.at("IoU25").get<double>());
    EXPECT_EQ(curve[50], e.at("IoU50").get<double>());
    EXPECT_EQ(curve[75], e.at("IoU75").get<double>());
    for (size_t t = 0; t < curve.size(); ++t) {
      EXPECT_GE(curve[t], 0.0);
      EXPECT_LE(curve[t], 1.0);
      EXPECT_NEAR(result.iou_ap[c][t], curve[t], 1e-9) << "IoU threshold " << t << " %";
      EXPECT_EQ(result.IouAp(CategoryOfIndex(c), t / 100.0), result.iou_ap[c][t]);
    }
  }
}

TEST(ComputeMapFixtureTest, ExactIouModeRunsOnTheFixture) {
  GCASP_REQUIRE_SHARED(fixture, "fixtures/nocs_eval.json");
  const std::vector<EvalFrame> frames = ReadEvalFrames(fixture);
  const MapResult legacy = ComputeMap(frames);
  MapOptions options;
  options.iou_mode = IouMode::kExact;
  const MapResult exact = ComputeMap(frames, options);
  EXPECT_EQ(exact.num_gt, legacy.num_gt);
  EXPECT_EQ(exact.num_pred, legacy.num_pred);
  for (int c = 0; c <= kNumCategories; ++c) {
    SCOPED_TRACE(kCategoryKeys[c]);
    ASSERT_EQ(exact.iou_ap[c].size(), 101u);
    for (double ap : exact.iou_ap[c]) {
      EXPECT_TRUE(std::isfinite(ap));
      EXPECT_GE(ap, 0.0);
      EXPECT_LE(ap, 1.0);
    }
    for (double ap : exact.pose_ap[c]) {
      EXPECT_GE(ap, 0.0);
      EXPECT_LE(ap, 1.0);
    }
    // No box overlaps another by more than all of it.
    EXPECT_EQ(exact.iou_ap[c][100], 0.0);
  }
  // The two IoU formulas differ on real data.
  EXPECT_NE(exact.iou_ap[kNumCategories][50], legacy.iou_ap[kNumCategories][50]);
}

// ---------------------------------------------------------------------------
// Synthetic cases with known answers.

using testing::Pose;

Eigen::Matrix3d Rot(double degrees, const Eigen::Vector3d& axis) {
  return Eigen::AngleAxisd(degrees * M_PI / 180.0, axis.normalized()).toRotationMatrix();
}

void AddGt(EvalFrame* f, Category category, const Eigen::Matrix4d& pose, const Eigen::Vector3d& size,
           bool handle_visible = true) {
  f->gt_categories.push_back(category);
  f->gt_camera_from_object.push_back(pose);
  f->gt_sizes.push_back(size);
  f->gt_handle_visible.push_back(handle_visible);
}

void AddPred(EvalFrame* f, Category category, const Eigen::Matrix4d& pose, const Eigen::Vector3d& size, double score) {
  f->pred_categories.push_back(category);
  f->pred_camera_from_object.push_back(pose);
  f->pred_sizes.push_back(size);
  f->pred_scores.push_back(score);
}

const Eigen::Vector3d kSize(0.5, 0.6, 0.62);

// An object in slot `slot`. Slots are 3 m apart along (1, 1, 1), so that
// boxes in different slots do not overlap even by the legacy formula (which
// compares, per corner, the range of its x, y, z coordinates: two boxes
// merely apart along one axis can have a legacy IoU > 0).
Eigen::Matrix4d SlotPose(int slot, double tilt_degrees = 20.0) {
  return Pose(0.25, Rot(tilt_degrees + 7.0 * slot, {0.2, 1.0, 0.3}),
              Eigen::Vector3d(0.0, 0.1, 1.5) + 3.0 * slot * Eigen::Vector3d::Ones());
}

// Two frames, each with one object of every category (mug handles visible in
// one, hidden in the other), and predictions equal to the ground truth.
std::vector<EvalFrame> PerfectFrames() {
  std::vector<EvalFrame> frames(2);
  for (int k = 0; k < 2; ++k) {
    for (int c = 0; c < kNumCategories; ++c) {
      const Category category = static_cast<Category>(c + 1);
      const Eigen::Matrix4d pose = SlotPose(c, 10.0 * k);
      AddGt(&frames[k], category, pose, kSize, /*handle_visible=*/k == 0);
      AddPred(&frames[k], category, pose, kSize, 0.5 + 0.05 * c - 0.2 * k);
    }
  }
  return frames;
}

TEST(ComputeMapTest, PerfectPredictionsGiveApOne) {
  for (IouMode mode : {IouMode::kLegacy, IouMode::kExact}) {
    SCOPED_TRACE(mode == IouMode::kLegacy ? "legacy" : "exact");
    MapOptions options;
    options.iou_mode = mode;
    const MapResult result = ComputeMap(PerfectFrames(), options);
    for (int c = 0; c <= kNumCategories; ++c) {
      SCOPED_TRACE(kCategoryKeys[c]);
      if (c < kNumCategories) {
        EXPECT_EQ(result.num_gt[c], 2);
        EXPECT_EQ(result.num_pred[c], 2);
      }
      // A match needs IoU > threshold (strictly, as the reference): IoU 1
      // matches at every threshold but 1.
      for (size_t t = 0; t + 1 < result.iou_thresholds.size(); ++t) {
        EXPECT_EQ(result.iou_ap[c][t], 1.0) << result.iou_thresholds[t];
      }
      EXPECT_EQ(result.iou_ap[c].back(), 0.0);
      // Zero error is within every threshold from 1 degree (0 degrees would
      // need an exact 0 from acos, which rounding does not give).
      for (double degrees = 1; degrees <= 60; ++degrees) {
        for (double shift = 0; shift <= 10; shift += 0.5) {
          EXPECT_EQ(result.PoseAp(CategoryOfIndex(c), degrees, shift), 1.0) << degrees << " " << shift;
        }
      }
      const StandardMetrics m = GetStandardMetrics(result, CategoryOfIndex(c));
      for (double v : {m.iou25, m.iou50, m.iou75, m.deg5_cm2, m.deg5_cm5, m.deg10_cm2, m.deg10_cm5}) {
        EXPECT_EQ(v, 1.0);
      }
    }
  }
}

TEST(ComputeMapTest, NoPredictionsGiveApZero) {
  std::vector<EvalFrame> frames = PerfectFrames();
  for (EvalFrame& f : frames) {
    f.pred_categories.clear();
    f.pred_camera_from_object.clear();
    f.pred_sizes.clear();
    f.pred_scores.clear();
  }
  const MapResult result = ComputeMap(frames);
  for (int c = 0; c <= kNumCategories; ++c) {
    for (double ap : result.iou_ap[c]) EXPECT_EQ(ap, 0.0) << kCategoryKeys[c];
    for (double ap : result.pose_ap[c]) EXPECT_EQ(ap, 0.0) << kCategoryKeys[c];
  }
  // And with no frames at all.
  const MapResult empty = ComputeMap({});
  for (int c = 0; c <= kNumCategories; ++c) {
    EXPECT_EQ(empty.iou_ap[c].size(), 101u);
    for (double ap : empty.iou_ap[c]) EXPECT_EQ(ap, 0.0);
    EXPECT_EQ(empty.pose_ap[c].size(), 61u * 21u);
  }
}

TEST(ComputeMapTest, PredictionOfTheWrongClassDoesNotMatch) {
  // Ground truth: a bottle in slot 0 and a can in slot 3. One prediction,
  // exactly on the bottle, labelled as a can.
  EvalFrame frame;
  AddGt(&frame, Category::kBottle, SlotPose(0), kSize);
  AddGt(&frame, Category::kCan, SlotPose(3), kSize);
  AddPred(&frame, Category::kCan, SlotPose(0), kSize, 0.9);
  const MapResult wrong = ComputeMap({frame});
  EXPECT_EQ(wrong.IouAp(Category::kBottle, 0.25), 0.0);
  EXPECT_EQ(wrong.IouAp(Category::kCan, 0.25), 0.0);
  EXPECT_EQ(wrong.IouAp(Category::kBottle, 0.0), 0.0);
  EXPECT_EQ(wrong.IouAp(Category::kCan, 0.0), 0.0);
  EXPECT_EQ(wrong.PoseAp(Category::kBottle, 60, 10), 0.0);
  EXPECT_EQ(wrong.PoseAp(Category::kCan, 60, 10), 0.0);
  // Control: labelled as a bottle, it matches.
  frame.pred_categories[0] = Category::kBottle;
  const MapResult right = ComputeMap({frame});
  EXPECT_EQ(right.IouAp(Category::kBottle, 0.75), 1.0);
  EXPECT_EQ(right.PoseAp(Category::kBottle, 5, 2), 1.0);
  EXPECT_EQ(right.IouAp(Category::kCan, 0.25), 0.0);  // the can was not found
}

TEST(ComputeMapTest, ApOfARankedListWithAFalsePositive) {
  // Two bottles; predictions by score: hit (0.9), miss (0.8), hit (0.7).
  // Precision 1, 1/2, 2/3 at recall 1/2, 1/2, 1; with the envelope
  // AP = 1/2 * 1 + 1/2 * 2/3 = 5/6. Given out of order, and split over frames.
  EvalFrame a, b;
  AddGt(&a, Category::kBottle, SlotPose(0), kSize);
  AddGt(&b, Category::kBottle, SlotPose(1), kSize);
  AddPred(&b, Category::kBottle, SlotPose(1), kSize, 0.7);
  AddPred(&b, Category::kBottle, SlotPose(4), kSize, 0.8);  // where no bottle is
  AddPred(&a, Category::kBottle, SlotPose(0), kSize, 0.9);
  const MapResult result = ComputeMap({a, b});
  for (double t : {0.0, 0.25, 0.5, 0.75, 0.99}) {
    EXPECT_NEAR(result.IouAp(Category::kBottle, t), 5.0 / 6.0, 1e-15) << t;
  }
  // Pose APs only see the pairs matched at IoU 0.1: the false positive is not
  // among them, so both remaining predictions are exact hits.
  EXPECT_EQ(result.PoseAp(Category::kBottle, 5, 2), 1.0);
  MapOptions all_pairs;
  all_pairs.use_matches_for_pose = false;  // now the false positive counts
  EXPECT_NEAR(ComputeMap({a, b}, all_pairs).PoseAp(Category::kBottle, 5, 2), 5.0 / 6.0, 1e-15);
  // The other classes have neither ground truth nor predictions: AP 0, and
  // the mean is the plain average of the six.
  EXPECT_EQ(result.IouAp(Category::kMug, 0.5), 0.0);
  EXPECT_NEAR(result.IouAp(std::nullopt, 0.5), (5.0 / 6.0) / 6.0, 1e-15);

  // A false positive ranked first halves the AP; one ranked last costs nothing.
  EvalFrame c;
  AddGt(&c, Category::kLaptop, SlotPose(2), kSize);
  AddPred(&c, Category::kLaptop, SlotPose(2), kSize, 0.5);
  AddPred(&c, Category::kLaptop, SlotPose(5), kSize, 0.6);
  EXPECT_EQ(ComputeMap({c}).IouAp(Category::kLaptop, 0.5), 0.5);
  c.pred_scores[1] = 0.4;
  EXPECT_EQ(ComputeMap({c}).IouAp(Category::kLaptop, 0.5), 1.0);
}

TEST(ComputeMapTest, DuplicateDetectionIsAFalsePositive) {
  // Two predictions on one ground truth: the higher-scored matches, the
  // other is a false positive at recall 1 already reached (AP 1); with two
  // ground truths and a missed one, precision at recall 1/2 is 1 -> AP 1/2.
  EvalFrame frame;
  AddGt(&frame, Category::kCamera, SlotPose(0), kSize);
  AddPred(&frame, Category::kCamera, SlotPose(0), kSize, 0.9);
  AddPred(&frame, Category::kCamera, SlotPose(0), kSize, 0.8);
  EXPECT_EQ(ComputeMap({frame}).IouAp(Category::kCamera, 0.5), 1.0);
  AddGt(&frame, Category::kCamera, SlotPose(3), kSize);
  EXPECT_EQ(ComputeMap({frame}).IouAp(Category::kCamera, 0.5), 0.5);
}

TEST(ComputeMapTest, PoseThresholds) {
  // A camera predicted 7 degrees (about its x axis) and 3 cm off.
  EvalFrame frame;
  const Eigen::Matrix3d r = Rot(30.0, {0.0, 1.0, 0.2});
  const Eigen::Vector3d t(0.0, 0.0, 1.0);
  AddGt(&frame, Category::kCamera, Pose(0.3, r, t), kSize);
  AddPred(&frame, Category::kCamera,
          Pose(0.3, r * Rot(7.0, Eigen::Vector3d::UnitX()), t + Eigen::Vector3d(0.0, 0.03, 0.0)), kSize, 0.8);
  const MapResult result = ComputeMap({frame});
  ASSERT_EQ(result.IouAp(Category::kCamera, 0.1), 1.0);  // matched at the pose IoU threshold
  const StandardMetrics m = GetStandardMetrics(result, Category::kCamera);
  EXPECT_EQ(m.deg5_cm2, 0.0);
  EXPECT_EQ(m.deg5_cm5, 0.0);
  EXPECT_EQ(m.deg10_cm2, 0.0);
  EXPECT_EQ(m.deg10_cm5, 1.0);
  for (double degrees = 0; degrees <= 60; ++degrees) {
    for (double shift = 0; shift <= 10; shift += 0.5) {
      // At exactly 7 degrees or 3 cm rounding decides: skip those.
      if (degrees == 7 || shift == 3) continue;
      const double expected = degrees > 7 && shift > 3 ? 1.0 : 0.0;
      EXPECT_EQ(result.PoseAp(Category::kCamera, degrees, shift), expected) << degrees << " " << shift;
    }
  }
  // Layout of pose_ap: [degree index * number of shifts + shift index].
  EXPECT_EQ(result.pose_ap[Id(Category::kCamera) - 1][10 * 21 + 10], 1.0);
  EXPECT_EQ(result.pose_ap[Id(Category::kCamera) - 1][5 * 21 + 10], 0.0);

  // A pose is only scored when its box matched at iou_pose_threshold: a
  // prediction with a tiny box (exact IoU ~ 0.001 < 0.1) has no pose AP...
  // (exact mode: the legacy formula hardly depends on the box size.)
  frame.pred_sizes[0] = 0.1 * kSize;
  MapOptions options;
  options.iou_mode = IouMode::kExact;
  const MapResult tiny = ComputeMap({frame}, options);
  EXPECT_EQ(tiny.IouAp(Category::kCamera, 0.1), 0.0);
  EXPECT_EQ(tiny.PoseAp(Category::kCamera, 10, 5), 0.0);
  // ...unless use_matches_for_pose is off.
  options.use_matches_for_pose = false;
  const MapResult unrestricted = ComputeMap({frame}, options);
  EXPECT_EQ(unrestricted.PoseAp(Category::kCamera, 10, 5), 1.0);
  EXPECT_EQ(unrestricted.PoseAp(Category::kCamera, 5, 5), 0.0);
}

TEST(ComputeMapTest, SymmetricCategoriesIgnoreTurnsAboutY) {
  // A bowl predicted turned 90 degrees about y: no rotation error; a laptop
  // turned the same: 90 degrees. Both boxes are square about y, so the
  // turned box is the same box: exact IoU 1. (The legacy formula depends on
  // the corner order and would not give 1 for the laptop.)
  MapOptions exact;
  exact.iou_mode = IouMode::kExact;
  EvalFrame frame;
  const Eigen::Matrix3d r = Rot(15.0, {1.0, 0.0, 0.0});
  const Eigen::Vector3d square(0.6, 0.4, 0.6);  // square about y: the box is unchanged
  AddGt(&frame, Category::kBowl, Pose(0.3, r, {0.0, 0.0, 1.0}), square);
  AddPred(&frame, Category::kBowl, Pose(0.3, r * Rot(90.0, Eigen::Vector3d::UnitY()), {0.0, 0.0, 1.0}), square, 0.5);
  AddGt(&frame, Category::kLaptop, Pose(0.3, r, {2.0, 0.0, 1.0}), square);
  AddPred(&frame, Category::kLaptop, Pose(0.3, r * Rot(90.0, Eigen::Vector3d::UnitY()), {2.0, 0.0, 1.0}), square, 0.5);
  const MapResult result = ComputeMap({frame}, exact);
  EXPECT_EQ(result.IouAp(Category::kBowl, 0.75), 1.0);
  EXPECT_EQ(result.IouAp(Category::kLaptop, 0.75), 1.0);
  EXPECT_EQ(result.PoseAp(Category::kBowl, 1, 0.5), 1.0);
  EXPECT_EQ(result.PoseAp(Category::kLaptop, 60, 10), 0.0);
}

TEST(ComputeMapTest, IouApSwitchesAtTheBoxIou) {
  // One camera, the prediction shifted along its x axis by d: the exact IoU
  // is (e - d) / (e + d) = 0.555 (e = metric extent along x), so AP is 1 at
  // thresholds up to 0.55 and 0 from 0.56.
  constexpr double kIou = 0.555;
  const double scale = 0.3;
  const double e = scale * kSize.x();
  const double d = e * (1.0 - kIou) / (1.0 + kIou);
  EvalFrame frame;
  AddGt(&frame, Category::kCamera, Pose(scale, Eigen::Matrix3d::Identity(), {0.0, 0.0, 1.0}), kSize);
  AddPred(&frame, Category::kCamera, Pose(scale, Eigen::Matrix3d::Identity(), {d, 0.0, 1.0}), kSize, 0.5);
  ASSERT_NEAR(
      NocsBoxIoU(frame.pred_camera_from_object[0], frame.gt_camera_from_object[0], kSize, kSize, IouMode::kExact), kIou,
      1e-12);
  MapOptions exact;
  exact.iou_mode = IouMode::kExact;
  const MapResult result = ComputeMap({frame}, exact);
  for (size_t t = 0; t < result.iou_thresholds.size(); ++t) {
    EXPECT_EQ(result.iou_ap[Id(Category::kCamera) - 1][t], t <= 55 ? 1.0 : 0.0) << t;
  }
  // In legacy mode the switch is at the legacy formula's value (as float).
  const float legacy = static_cast<float>(
      NocsBoxIoU(frame.pred_camera_from_object[0], frame.gt_camera_from_object[0], kSize, kSize, IouMode::kLegacy));
  const MapResult legacy_result = ComputeMap({frame});
  for (size_t t = 0; t < legacy_result.iou_thresholds.size(); ++t) {
    const double threshold = legacy_result.iou_thresholds[t];
    EXPECT_EQ(legacy_result.iou_ap[Id(Category::kCamera) - 1][t], legacy > threshold ? 1.0 : 0.0) << t;
  }
}

TEST(ComputeMapTest, ResultLayoutAndLookups) {
  const MapResult result = ComputeMap(PerfectFrames());
  EXPECT_EQ(result.iou_thresholds.size(), 101u);
  EXPECT_EQ(result.degree_thresholds.size(), 61u);
  EXPECT_EQ(result.shift_thresholds_cm.size(), 21u);
  for (int c = 0; c <= kNumCategories; ++c) {
    EXPECT_EQ(result.iou_ap[c].size(), 101u);
    EXPECT_EQ(result.pose_ap[c].size(), 61u * 21u);
  }
  EXPECT_THROW(result.IouAp(Category::kBottle, 0.333), std::invalid_argument);
  EXPECT_THROW(result.PoseAp(Category::kBottle, 360, 5), std::invalid_argument);  // appended, not reported
  EXPECT_THROW(result.PoseAp(Category::kBottle, 5, 100), std::invalid_argument);
  EXPECT_THROW(result.PoseAp(std::nullopt, 5.5, 5), std::invalid_argument);
}

TEST(MapOptionsTest, DefaultsAreTheReferenceSettings) {
  const MapOptions options;
  ASSERT_EQ(options.iou_thresholds.size(), 101u);
  for (int i = 0; i <= 100; ++i) EXPECT_EQ(options.iou_thresholds[i], i / 100.0);
  ASSERT_EQ(options.degree_thresholds.size(), 61u);
  for (int i = 0; i <= 60; ++i) EXPECT_EQ(options.degree_thresholds[i], i);
  ASSERT_EQ(options.shift_thresholds_cm.size(), 21u);
  for (int i = 0; i <= 20; ++i) EXPECT_EQ(options.shift_thresholds_cm[i], 0.5 * i);
  EXPECT_EQ(options.iou_pose_threshold, 0.1);
  EXPECT_TRUE(options.use_matches_for_pose);
  EXPECT_EQ(options.iou_mode, IouMode::kLegacy);
  EXPECT_NO_THROW(options.Check());
}

TEST(MapOptionsTest, CheckThrowsNamingTheField) {
  auto message_of = [](const MapOptions& options) -> std::string {
    try {
      options.Check();
    } catch (const std::invalid_argument& e) {
      return e.what();
    }
    return "";
  };
  MapOptions options;
  options.iou_pose_threshold = 0.125;  // not among i / 100
  EXPECT_NE(message_of(options).find("iou_pose_threshold"), std::string::npos) << message_of(options);
  EXPECT_THROW(ComputeMap(PerfectFrames(), options), std::invalid_argument);
  options.use_matches_for_pose = false;  // then it is not needed
  EXPECT_NO_THROW(options.Check());

  options = MapOptions();
  options.iou_thresholds.clear();
  EXPECT_NE(message_of(options).find("iou_thresholds"), std::string::npos);
  options = MapOptions();
  options.degree_thresholds.push_back(-1.0);
  EXPECT_NE(message_of(options).find("degree_thresholds"), std::string::npos);
  options = MapOptions();
  options.shift_thresholds_cm[3] = std::numeric_limits<double>::quiet_NaN();
  EXPECT_NE(message_of(options).find("shift_thresholds_cm"), std::string::npos);
  options = MapOptions();
  options.shift_thresholds_cm.clear();
  EXPECT_NE(message_of(options).find("shift_thresholds_cm"), std::string::npos);
  EXPECT_THROW(ComputeMap({}, options), std::invalid_argument);
}

TEST(MapOptionsTest, CustomThresholdsAreReported) {
  MapOptions options;
  options.iou_thresholds = {0.1, 0.5};
  options.degree_thresholds = {5.0, 10.0};
  options.shift_thresholds_cm = {2.0, 5.0};
  const MapResult result = ComputeMap(PerfectFrames(), options);
  EXPECT_EQ(result.iou_thresholds, options.iou_thresholds);
  EXPECT_EQ(result.degree_thresholds, options.degree_thresholds);
  EXPECT_EQ(result.shift_thresholds_cm, options.shift_thresholds_cm);
  for (int c = 0; c <= kNumCategories; ++c) {
    EXPECT_EQ(result.iou_ap[c], (std::vector<double>{1.0, 1.0}));
    EXPECT_EQ(result.pose_ap[c], (std::vector<double>{1.0, 1.0, 1.0, 1.0}));
  }
  EXPECT_THROW(GetStandardMetrics(result, std::nullopt), std::invalid_argument);  // no IoU25
}

TEST(ComputeMapTest, MismatchedFrameThrows) {
  std::vector<EvalFrame> frames = PerfectFrames();
  frames[1].pred_scores.pop_back();
  EXPECT_THROW(ComputeMap(frames), std::invalid_argument);
  frames = PerfectFrames();
  frames[0].gt_handle_visible.pop_back();
  EXPECT_THROW(frames[0].Check(), std::invalid_argument);
  EXPECT_THROW(ComputeMap(frames), std::invalid_argument);
}

}  // namespace
}  // namespace gcasp
