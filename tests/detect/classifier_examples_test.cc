// The classifier's examples from frames of the data engine: every
// candidate gives one, labelled by the instance it covers; with cut copies
// a share of them gives a second one, cut at an image row or column, whose
// border share is counted at that edge and stays within what
// FindCandidates keeps; the file carries the border share; unions of
// neighbouring candidates and the colour split's candidates can be
// examples too.
#include "gcasp/detect/classifier_examples.h"

#include <gtest/gtest.h>

#include <algorithm>

#include "gcasp/detect/object_classifier.h"
#include "gcasp/io/dataset.h"
#include "support/scene_dataset.h"
#include "support/sdf_scene.h"
#include "support/test_data.h"

namespace gcasp {
namespace {

int CountWithBorder(const ClassifierExamples& e) {
  return static_cast<int>(std::count_if(e.examples.begin(), e.examples.end(),
                                        [](const ClassifierExample& x) { return x.border_share > 0; }));
}

TEST(ClassifierExamples, CutCopiesTouchTheirNewBorderAndKeepTheirLabels) {
  const std::filesystem::path dir = testing::MakeTempDir("classifier_examples_cut");
  testing::WriteSmallSceneDataset(dir, {.frames = 3, .seed = 21, .objects = 4, .max_distractors = 2});
  const auto dataset = OpenDataset(dir, {.read_coord = false, .read_imperfect_mask = false});
  ClassifierExampleOptions o;
  o.points_per_example = 64;
  const ClassifierExamples plain = MakeClassifierExamples(*dataset, o);
  o.cut_share = 1.0;
  const ClassifierExamples cut = MakeClassifierExamples(*dataset, o);
  ASSERT_GE(plain.examples.size(), 9u);
  const int copies = static_cast<int>(cut.examples.size() - plain.examples.size());
  // Most candidates give a copy (a cut keeping fewer than min_pixels does not).
  EXPECT_GE(copies, static_cast<int>(plain.examples.size()) / 2);
  // Every copy ends at its cut: it has pixels on the new border.
  EXPECT_GE(CountWithBorder(cut), CountWithBorder(plain) + copies);
  int objects_plain = 0, objects_cut = 0;
  for (const ClassifierExample& e : plain.examples) objects_plain += e.label != kNoneClass;
  for (const ClassifierExample& e : cut.examples) {
    objects_cut += e.label != kNoneClass;
    EXPECT_LE(e.border_share, o.candidates.max_border_share);
    EXPECT_EQ(e.points_in_camera.cols(), 64);
  }
  // The cut objects keep their category: cuts keep at least 35 % of the
  // pixels, and most of them still cover their object at IoU 0.5.
  EXPECT_GT(objects_cut, objects_plain + copies / 3);

  WriteClassifierExamples(dir / "cut.safetensors", cut);
  const ClassifierExamples read = ReadClassifierExamples(dir / "cut.safetensors");
  ASSERT_EQ(read.examples.size(), cut.examples.size());
  for (size_t i = 0; i < read.examples.size(); ++i)
    EXPECT_EQ(read.examples[i].border_share, cut.examples[i].border_share);
}

// Two cans of other colours in contact, their seam hidden (the capture's
// first view): one candidate, but the colour split's two candidates give
// examples too, each labelled as the can it covers.
TEST(ClassifierExamples, TheColourSplitsCandidatesGiveExamplesOfTheirOwn) {
  const std::filesystem::path dir = testing::MakeTempDir("classifier_examples_colour");
  testing::WriteExampleCapture(dir, testing::TwoCansInContact({0.8, 0.2, 0.2}, {0.2, 0.6, 0.3}), NocsRealIntrinsics(),
                               1);
  const auto dataset = OpenDataset(dir, {.read_coord = false, .read_imperfect_mask = false});
  ClassifierExampleOptions o;
  o.points_per_example = 64;
  ASSERT_EQ(MakeClassifierExamples(*dataset, o).examples.size(), 1u) << "the pair is one candidate";
  o.colour_split_edge = 12;
  const ClassifierExamples split = MakeClassifierExamples(*dataset, o);
  ASSERT_EQ(split.examples.size(), 3u);
  EXPECT_EQ(split.examples[1].label, Id(Category::kCan) - 1);
  EXPECT_EQ(split.examples[2].label, Id(Category::kCan) - 1);
}

// Neighbouring candidates also give their union (the data engine's frames
// have objects touching): the candidates' own examples stay as they were,
// and a share of the unions is added.
TEST(ClassifierExamples, UnionsOfNeighboursAreAddedToTheCandidatesOwnExamples) {
  const std::filesystem::path dir = testing::MakeTempDir("classifier_examples_union");
  testing::WriteSmallSceneDataset(dir, {.frames = 3, .seed = 21, .objects = 4, .max_distractors = 2});
  const auto dataset = OpenDataset(dir, {.read_coord = false, .read_imperfect_mask = false});
  ClassifierExampleOptions o;
  o.points_per_example = 64;
  const ClassifierExamples plain = MakeClassifierExamples(*dataset, o);
  o.union_share = 1.0;
  const ClassifierExamples unions = MakeClassifierExamples(*dataset, o);
  ASSERT_GT(unions.examples.size(), plain.examples.size());
  // The candidates' own examples come first in each frame, as without unions.
  size_t i = 0;
  for (const ClassifierExample& e : plain.examples) {
    while (i < unions.examples.size() && unions.examples[i].frame != e.frame) ++i;
    ASSERT_LT(i, unions.examples.size());
    EXPECT_EQ(unions.examples[i].label, e.label);
    EXPECT_EQ(unions.examples[i].points_in_camera, e.points_in_camera);
    ++i;
  }
  o.union_share = 0.5;
  const size_t half = MakeClassifierExamples(*dataset, o).examples.size();
  EXPECT_GE(half, plain.examples.size());
  EXPECT_LE(half, unions.examples.size());
}

TEST(ClassifierExamples, OptionsNameTheBadField) {
  ClassifierExampleOptions o;
  o.cut_share = 1.5;
  EXPECT_THROW(
      try { o.Check(); } catch (const std::invalid_argument& e) {
        EXPECT_NE(std::string(e.what()).find("cut_share"), std::string::npos) << e.what();
        throw;
      },
      std::invalid_argument);
  o.cut_share = 0.5;
  o.min_cut_keep = 0.95;
  EXPECT_THROW(o.Check(), std::invalid_argument);
}

}  // namespace
}  // namespace gcasp
