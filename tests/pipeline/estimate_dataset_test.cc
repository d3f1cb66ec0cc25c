#include "gcasp/pipeline/estimate_dataset.h"

#include <gtest/gtest.h>

#include <map>
#include <string>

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

}  // namespace
}  // namespace gcasp
