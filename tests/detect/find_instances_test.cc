// The instances of frames without masks, with the bundled classifier, on the
// analytic tabletop of tests/support/sdf_scene.h: the example's four objects
// are found with their categories, a book beside a can is rejected as none
// of them, an object the candidates parted in two is joined back by the
// classifier, and two touching objects of other colours are parted.
#include "gcasp/detect/find_instances.h"

#include <gtest/gtest.h>

#include "gcasp/core/resources.h"
#include "gcasp/detect/classifier_examples.h"
#include "gcasp/io/dataset.h"
#include "gcasp/synth/sdf_primitives.h"
#include "support/scene_dataset.h"
#include "support/sdf_scene.h"
#include "support/test_data.h"

namespace gcasp {
namespace {

RgbdFrame Frame(const testing::SdfScene& scene) {
  return testing::RenderTestFrame(scene, testing::LookAtTable(0.75, 40.0, 20.0));
}

RgbdFrame ExampleFrame() { return Frame(testing::ExampleTabletop()); }

const ObjectClassifier& Classifier() {
  static const ObjectClassifier classifier = ObjectClassifier::Load(DefaultClassifierModelDir());
  return classifier;
}

// The found instances matched against the frame's masks.
std::vector<CandidateMatch> Matches(const FoundInstances& found, const RgbdFrame& frame) {
  return MatchFoundInstances(found, frame, 0.5);
}

TEST(FindInstances, TheExampleTabletopsObjectsAreFoundWithTheirCategories) {
  const RgbdFrame frame = ExampleFrame();
  const FoundInstances found = FindInstances(frame, Classifier(), {});
  ASSERT_TRUE(found.plane) << found.plane_reason;
  ASSERT_EQ(found.instances.size(), 4u);
  const std::vector<CandidateMatch> matches = Matches(found, frame);
  for (size_t k = 0; k < found.instances.size(); ++k) {
    const InstanceAnnotation* truth = frame.FindInstance(matches[k].instance_id);
    ASSERT_NE(truth, nullptr) << "instance " << k;
    EXPECT_EQ(found.instances[k].category, truth->category);
    EXPECT_GT(matches[k].iou, 0.85) << Name(truth->category);
    EXPECT_GT(found.instances[k].score, 0.8) << Name(truth->category);
  }
}

// A book lying on the table beside a can: both are candidates, the book is
// rejected as none of the six categories, the can is found.
TEST(FindInstances, ADistractorIsRejectedAsNoneOfTheCategories) {
  testing::SdfScene scene;
  scene.Add({.instance_id = 1,
             .category = Category::kCan,
             .sdf = testing::CappedCylinderSdf(0.035, 0.12),
             .world_from_object = Sim3d(1.0, Eigen::Matrix3d::Identity(), {-0.12, 0, 0})});
  // Not a category object: its instance id is left out of the frame's instances below.
  scene.Add({.instance_id = 2,
             .category = Category::kLaptop,
             .sdf = RoundedBox({0, 0.015, 0}, {0.08, 0.015, 0.11}, 0.002),
             .world_from_object = Sim3d(1.0, Eigen::Matrix3d::Identity(), {0.1, 0, 0.02}),
             .color = {0.2, 0.3, 0.7}});
  RgbdFrame frame = Frame(scene);
  frame.instances.pop_back();
  const FoundInstances found = FindInstances(frame, Classifier(), {});
  ASSERT_EQ(found.instances.size(), 1u);
  EXPECT_EQ(found.instances[0].category, Category::kCan);
  EXPECT_EQ(Matches(found, frame)[0].instance_id, 1);
  ASSERT_EQ(found.rejected.size(), 1u);
  ASSERT_TRUE(found.rejected[0].scores);
  EXPECT_EQ(found.rejected[0].scores->best, kNoneClass);
  EXPECT_NE(found.rejected[0].candidate.reason.find("none of the six"), std::string::npos);
}

// The mug's candidate cut in two along a row through its middle (as a
// depth jump parts a laptop's lid from its base): neither half covers the
// mug, their union does and is more surely a mug, and it is joined back.
TEST(FindInstances, AnObjectThatTheCandidatesPartedIsJoinedByItsClass) {
  const RgbdFrame frame = ExampleFrame();
  CandidateSegmentation c = FindCandidates(frame);
  int32_t mug_id = kNoInstance;
  for (const auto& a : frame.instances)
    if (a.category == Category::kMug) mug_id = a.instance_id;
  const std::vector<CandidateMatch> matches = MatchCandidates(c, frame, 0.5);
  size_t mug = c.candidates.size();
  for (size_t k = 0; k < matches.size(); ++k)
    if (matches[k].instance_id == mug_id) mug = k;
  ASSERT_LT(mug, c.candidates.size());
  Candidate upper = c.candidates[mug], lower = upper;
  lower.id = static_cast<int32_t>(c.candidates.size()) + 1;
  const int cut = upper.box.y + upper.box.height / 2;
  upper.num_pixels = lower.num_pixels = 0;
  for (int v = upper.box.y; v < upper.box.y + upper.box.height; ++v) {
    for (int u = upper.box.x; u < upper.box.x + upper.box.width; ++u) {
      int32_t& id = c.ids.at<int32_t>(v, u);
      if (id != upper.id) continue;
      if (v >= cut) id = lower.id;
      ++(v >= cut ? lower : upper).num_pixels;
    }
  }
  upper.box.height = cut - upper.box.y;
  lower.box.height -= upper.box.height;
  lower.box.y = cut;
  c.candidates[mug] = upper;
  c.candidates.push_back(lower);

  FindInstancesOptions apart;
  apart.join_by_class = false;
  for (const CandidateMatch& m : Matches(ClassifyCandidates(frame, c, Classifier(), apart), frame))
    EXPECT_NE(m.instance_id, mug_id) << "a half of the mug taken as the mug, IoU " << m.iou;

  const FoundInstances joined = ClassifyCandidates(frame, c, Classifier(), {});
  ASSERT_EQ(joined.instances.size(), 4u);
  const std::vector<CandidateMatch> joined_matches = Matches(joined, frame);
  bool found_mug = false;
  for (size_t k = 0; k < joined.instances.size(); ++k) {
    if (joined_matches[k].instance_id != mug_id) continue;
    found_mug = true;
    EXPECT_EQ(joined.instances[k].category, Category::kMug);
    EXPECT_GT(joined_matches[k].iou, 0.85);
    EXPECT_EQ(joined.instances[k].candidate.num_pixels, upper.num_pixels + lower.num_pixels);
  }
  EXPECT_TRUE(found_mug);
}

// Two cans of other colours standing in contact, seen where their seam is
// hidden: the candidates without colour edges hold both in one (at most one
// instance, covering neither can well); the second segmentation at colour
// edges parts them and finds both.
TEST(FindInstances, TwoObjectsOfOtherColoursTouchingArePartedByTheColourSplit) {
  RgbdFrame frame = testing::RenderTestFrame(testing::TwoCansInContact({0.8, 0.2, 0.2}, {0.2, 0.6, 0.3}),
                                             testing::LookAtTable(0.6, 35.0, 20.0));

  const CandidatePair pair = FindCandidatesAndColourSplit(frame, {}, 12.0);
  ASSERT_EQ(pair.plain.candidates.size(), 1u);
  ASSERT_TRUE(pair.colour_split);
  ASSERT_EQ(pair.colour_split->candidates.size(), 2u);
  FindInstancesOptions plain;
  plain.colour_split_edge = 0;
  const FoundInstances merged = FindInstances(frame, Classifier(), plain);
  EXPECT_LE(merged.instances.size(), 1u);
  for (const CandidateMatch& m : Matches(merged, frame)) EXPECT_LT(m.iou, 0.6) << "the pair as one";

  const FoundInstances found = FindInstances(frame, Classifier(), {});
  ASSERT_EQ(found.instances.size(), 2u);
  const std::vector<CandidateMatch> matches = Matches(found, frame);
  EXPECT_NE(matches[0].instance_id, matches[1].instance_id);
  for (size_t k = 0; k < 2; ++k) {
    EXPECT_NE(matches[k].instance_id, kNoInstance);
    EXPECT_EQ(found.instances[k].category, Category::kCan);
    EXPECT_GT(matches[k].iou, 0.85);
  }
  for (const ClassifiedCandidate& r : found.rejected)
    EXPECT_NE(r.candidate.box, pair.plain.candidates[0].box) << "the merged pair is no rejected candidate";
  // Without colour there is no second segmentation.
  frame.color = cv::Mat();
  EXPECT_FALSE(FindCandidatesAndColourSplit(frame, {}, 12.0).colour_split);
}

// The evaluation on frames of the data engine (4 objects and up to 2
// distractors each): its counts agree with each other, every missed object
// is listed once with a reason, and the candidates alone recall at least
// what the classifier keeps of them.
TEST(EvaluateInstanceFinding, CountsAgreeAndEveryMissHasAReason) {
  const std::filesystem::path dir = testing::MakeTempDir("evaluate_instance_finding");
  testing::WriteSmallSceneDataset(dir, {.frames = 3, .seed = 21, .objects = 4, .max_distractors = 2});
  const auto dataset = OpenDataset(dir, {.read_coord = false, .read_imperfect_mask = false});
  const InstanceFindingSummary s = EvaluateInstanceFinding(*dataset, &Classifier(), {});
  EXPECT_EQ(s.num_frames, 3);
  ASSERT_GE(s.num_objects, 6);
  EXPECT_EQ(static_cast<int>(s.missed.size()), s.num_objects - s.num_recalled);
  int by_reason = 0, by_category = 0, recalled_by_category = 0;
  for (const int n : s.missed_by_reason) by_reason += n;
  for (size_t c = 0; c < s.objects_by_category.size(); ++c) {
    by_category += s.objects_by_category[c];
    recalled_by_category += s.recalled_by_category[c];
  }
  EXPECT_EQ(by_reason, static_cast<int>(s.missed.size()));
  EXPECT_EQ(by_category, s.num_objects);
  EXPECT_EQ(recalled_by_category, s.num_recalled);
  EXPECT_EQ(s.num_found, s.num_matched + s.num_false);
  EXPECT_GE(s.recall(), 0.5);
  EXPECT_GE(s.category_accuracy(), 0.8);
  for (const MissedObject& m : s.missed) EXPECT_GE(m.visible_pixels, 400) << m.frame << " " << m.instance_id;
  const InstanceFindingSummary alone = EvaluateInstanceFinding(*dataset, nullptr, {});
  EXPECT_EQ(alone.num_objects, s.num_objects);
  EXPECT_GE(alone.num_recalled, s.num_recalled);
  EXPECT_EQ(alone.missed_by_reason[static_cast<size_t>(MissReason::kByClassifier)], 0);
}

}  // namespace
}  // namespace gcasp
