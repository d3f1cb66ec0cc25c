// Segmentation examples from a small synthetic dataset of training shapes:
// the labels are the oracle's, z* the shapes' own training latents, the
// label sets of symmetric objects are turns of each other.
#include "gcasp/pipeline/segment_examples.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <unistd.h>

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <map>
#include <numbers>

#include "gcasp/segment/primitive_labels.h"
#include "gcasp/segment/segment_training.h"
#include "gcasp/segment/segmentation_model.h"
#include "support/scene_dataset.h"

#ifndef GCASP_SOURCE_DIR
#error "GCASP_SOURCE_DIR must be defined"
#endif

namespace gcasp {
namespace {
namespace fs = std::filesystem;
using ::testing::HasSubstr;

// Two frames of 5 objects (and distractors) made of each category's shape
// of seed 0, a training shape of every bundled model (generated once per
// test binary).
const fs::path& TrainingShapeDataset() {
  static const fs::path dir = [] {
    const fs::path d = fs::temp_directory_path() / ("gcasp_segment_examples_test_" + std::to_string(::getpid()));
    testing::WriteSmallSceneDataset(
        d, {.first_shape_seed = 0, .seed = 3, .objects = 5, .max_distractors = 3, .split = "train"});
    return d;
  }();
  return dir;
}

SegmentExampleOptions Options() {
  SegmentExampleOptions o;
  o.dataset.data_dir = TrainingShapeDataset();
  o.dataset.models_root = fs::path(GCASP_SOURCE_DIR) / "assets/models/shape";
  o.dataset.observe.max_points_per_object = 1500;
  o.dataset.training_shapes_only = true;
  o.yaw_steps = 4;
  return o;
}

TEST(SegmentExamples, LabelTrainingShapesByTheirOwnLatentsInTurnedSets) {
  const SegmentExampleResult result = MakeSegmentExamples(Options());
  const SegmentExamples& data = result.examples;
  ASSERT_GE(data.examples.size(), 8u);
  EXPECT_EQ(data.yaw_steps, 4);
  EXPECT_EQ(data.num_primitives, 256);
  EXPECT_FALSE(data.shape_models_sha256.empty());
  int symmetric = 0, dust = 0, points = 0;
  for (const SegmentExample& e : data.examples) {
    SCOPED_TRACE(e.frame + " " + std::to_string(e.instance_id));
    ASSERT_EQ(e.labels.rows(), 4);
    ASSERT_EQ(e.labels.cols(), e.points_in_camera.cols());
    EXPECT_LE(e.points_in_camera.cols(), 1500);
    if (e.category != Category::kMug) EXPECT_EQ(e.symmetric, IsSymmetricAboutY(e.category, true));
    // Dust is the same in every set; the object's labels change with a turn
    // wherever the turned point has another nearest sphere.
    int changed = 0;
    for (Eigen::Index p = 0; p < e.labels.cols(); ++p) {
      for (int k = 1; k < 4; ++k) EXPECT_EQ(e.labels(k, p) == kDustLabel, e.labels(0, p) == kDustLabel);
      changed += e.labels(2, p) != e.labels(0, p);
      dust += e.labels(0, p) == kDustLabel;
    }
    EXPECT_GT(changed, e.labels.cols() / 3) << "a half turn moves most points to other spheres";
    symmetric += e.symmetric;
    points += static_cast<int>(e.labels.cols());
  }
  EXPECT_GT(symmetric, 0);
  // Every object stands on the frame's table: each has the plane's normal
  // as its up, the same for all of a frame's objects.
  std::map<std::string, Eigen::Vector3f> up_of_frame;
  for (const SegmentExample& e : data.examples) {
    ASSERT_TRUE(e.up_in_camera) << e.frame << " " << e.instance_id;
    const auto it = up_of_frame.emplace(e.frame, *e.up_in_camera).first;
    EXPECT_GT(it->second.dot(*e.up_in_camera), std::cos(2.0 * std::numbers::pi / 180)) << e.frame;
  }
  // The imperfect masks let background in: some dust, far from all of it.
  EXPECT_GT(dust, 0);
  EXPECT_LT(dust, points / 3);
}

// The bundled network names the bundled shape models' spheres and labels
// frames it has not seen (a new scene seed) far better than chance (1/257):
// its held-out accuracy is 39 % (assets/models/segment/MANIFEST.md).
TEST(SegmentExamples, TheBundledNetworkMatchesTheShapeModelsAndLabelsNewFrames) {
  const SegmentExampleResult result = MakeSegmentExamples(Options());
  const SegmentationModel model = SegmentationModel::Load(fs::path(GCASP_SOURCE_DIR) / "assets/models/segment");
  for (const auto& [category, sha] : result.examples.shape_models_sha256) {
    EXPECT_EQ(model.provenance().shape_models_sha256.at(category), sha) << Name(category);
  }
  const SegmentationMetrics m = EvaluateSegmentation(model, result.examples);
  std::printf("bundled network on %d objects: accuracy %.3f, dust precision %.3f, recall %.3f\n", m.num_objects,
              m.accuracy, m.dust_precision, m.dust_recall);
  EXPECT_GT(m.accuracy, 0.3);
  EXPECT_GT(m.dust_recall, 0.8);
  EXPECT_GT(m.dust_precision, 0.5);
}

TEST(SegmentExamples, TrainingShapesOnlyLeavesOutOtherShapesWithTheReason) {
  SegmentExampleOptions o = Options();
  // Shapes of seed 500 are no model's training shapes.
  const fs::path d = TrainingShapeDataset().string() + "_other";
  testing::WriteSmallSceneDataset(d, {.frames = 1, .seed = 4, .objects = 4, .split = "train"});
  o.dataset.data_dir = d;
  const SegmentExampleResult result = MakeSegmentExamples(o);
  EXPECT_TRUE(result.examples.examples.empty());
  ASSERT_FALSE(result.problems.empty());
  EXPECT_THAT(result.problems.front(), HasSubstr("is not a training shape"));
  fs::remove_all(d);
}

}  // namespace
}  // namespace gcasp
