#include "gcasp/pipeline/estimate_dataset.h"

#include <gtest/gtest.h>

#include <map>
#include <string>

#include "gcasp/eval/map.h"
#include "support/scene_dataset.h"
#include "support/test_data.h"

namespace gcasp {
namespace {

// Frames without a ground-truth file take their poses from the coord map, and a mug's handle from what the map
// shows of it (NOCS counts a mug whose handle is hidden as symmetric). In the real frames: the CAMERA/train mug
// shows only its -x half (object x up to 0.13, the body ends at about 0.2), the REAL mug its handle.
TEST(EstimateDataset, MugHandleVisibilityFromTheCoordMap) {
  GCASP_REQUIRE_SHARED(nocs, "data/nocs");
  DatasetEstimateOptions options;
  options.data_dir = nocs;
  options.measure_shape = false;
  options.labels = LabelSource::kNetwork;  // no oracle z* fits: only the ground truth is read
  const DatasetObservations observations = ReadDatasetObservations(options);
  std::map<std::string, bool> handle;  // frame name, mug
  for (const ObservedObject& o : observations.objects) {
    if (o.ground_truth.category != Category::kMug) continue;
    handle[observations.frame_names[o.frame_index]] = o.ground_truth.handle_visible;
  }
  ASSERT_EQ(handle.count("CAMERA/train/00000/0000"), 1u);
  ASSERT_EQ(handle.count("Real/train/scene_1/0000"), 1u);
  EXPECT_FALSE(handle["CAMERA/train/00000/0000"]);
  EXPECT_TRUE(handle["Real/train/scene_1/0000"]);
}

// With found instances each ground-truth object is observed through the
// found mask that covers it (its IoU recorded) or said not to be found, the
// found ones that cover none are estimated as false objects, and the
// predictions carry the found categories; the objects found agree with the
// same objects observed through their given masks.
TEST(EstimateDataset, FoundInstancesAreMatchedToTheGroundTruthByTheirMasks) {
  const std::filesystem::path dir = testing::MakeTempDir("estimate_dataset_found");
  testing::WriteSmallSceneDataset(dir, {.frames = 3, .seed = 21, .objects = 4, .max_distractors = 2});
  DatasetEstimateOptions options;
  options.data_dir = dir;
  options.measure_shape = false;
  options.labels = LabelSource::kNetwork;
  options.refine = RefineMode::kNone;
  options.observe.use_imperfect_masks = false;
  options.instances = InstanceSource::kGiven;
  const DatasetEstimateResult given = EstimateDataset(options);
  options.instances = InstanceSource::kFound;
  const DatasetEstimateResult found = EstimateDataset(options);

  std::map<std::pair<std::string, int>, const ObjectRecord*> given_by_object;
  for (const ObjectRecord& r : given.objects) {
    EXPECT_EQ(r.mask_source, "given");
    given_by_object[{r.frame, r.instance_id}] = &r;
  }
  int covered = 0, not_found = 0, predictions = 0, agreeing = 0;
  for (const ObjectRecord& r : found.objects) {
    EXPECT_EQ(r.mask_source, "found");
    if (!r.gt_category) {  // a false object: estimated, without errors
      EXPECT_LT(r.found_iou, 0);
      EXPECT_LT(r.rotation_error_deg, 0);
      continue;
    }
    ASSERT_EQ(given_by_object.count({r.frame, r.instance_id}), 1u) << r.frame << " " << r.instance_id;
    if (r.found_iou < 0) {
      ++not_found;
      EXPECT_NE(r.reason.find("not found"), std::string::npos) << r.reason;
      continue;
    }
    ++covered;
    EXPECT_GE(r.found_iou, 0.5);
    const ObjectRecord& g = *given_by_object[{r.frame, r.instance_id}];
    if (r.category == *r.gt_category && r.reason.empty() && g.reason.empty() && r.found_iou >= 0.9) {
      // The same object through nearly its true mask: within a centimetre
      // or two of its given-mask estimate's error (a mask that misses a
      // laptop's lid can turn it over: not asked of lower IoUs).
      ++agreeing;
      EXPECT_LT(std::abs(r.translation_error_cm - g.translation_error_cm), 2.0)
          << r.frame << " " << r.instance_id << " " << Name(r.category) << " iou " << r.found_iou << " rotation "
          << r.rotation_error_deg << " vs " << g.rotation_error_deg << ", translation " << r.translation_error_cm
          << " vs " << g.translation_error_cm << ", points " << r.num_points << " vs " << g.num_points;
    }
  }
  EXPECT_EQ(covered + not_found, static_cast<int>(given.objects.size()));
  EXPECT_GE(covered, static_cast<int>(given.objects.size()) * 2 / 3);
  EXPECT_GE(agreeing, 3);
  for (const EvalFrame& f : found.frames) predictions += static_cast<int>(f.pred_categories.size());
  int estimated = 0;
  for (const ObjectRecord& r : found.objects) estimated += r.reason.empty();
  EXPECT_EQ(predictions, estimated);
}

TEST(EstimateDataset, OracleLabelsNeedGivenInstances) {
  DatasetEstimateOptions options;
  options.data_dir = "somewhere";
  options.labels = LabelSource::kOracle;
  options.instances = InstanceSource::kFound;
  try {
    options.Check();
    FAIL() << "oracle labels with found instances were taken";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("DatasetEstimateOptions.instances"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace gcasp
