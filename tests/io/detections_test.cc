// COCO-format detector results as a frame's masks: RLE strings as
// pycocotools writes them, polygons, matching detections to frames, scores,
// categories, overlaps and errors.
#include "gcasp/io/detections.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <opencv2/core.hpp>

#include "support/test_data.h"

namespace gcasp {
namespace {
namespace fs = std::filesystem;
using nlohmann::json;
using ::testing::HasSubstr;

// pycocotools' rleToString (the encoder), to check the decoder against.
std::string EncodeCocoRle(const std::vector<int64_t>& counts) {
  std::string s;
  for (size_t i = 0; i < counts.size(); ++i) {
    int64_t x = counts[i];
    if (i > 2) x -= counts[i - 2];
    bool more = true;
    while (more) {
      int64_t c = x & 0x1f;
      x >>= 5;
      more = (c & 0x10) ? x != -1 : x != 0;
      if (more) c |= 0x20;
      s += static_cast<char>(c + 48);
    }
  }
  return s;
}

TEST(DecodeCocoRleString, DecodesWhatPycocotoolsEncodes) {
  EXPECT_EQ(DecodeCocoRleString("32"), (std::vector<uint32_t>{3, 2}));
  EXPECT_EQ(DecodeCocoRleString("X1"), (std::vector<uint32_t>{40}));
  // Runs after the second are differences to the run two before, and may
  // be negative: 2 - 5 = -3 is "M".
  EXPECT_EQ(DecodeCocoRleString("1538"), (std::vector<uint32_t>{1, 5, 3, 13}));
  EXPECT_EQ(DecodeCocoRleString("153M"), (std::vector<uint32_t>{1, 5, 3, 2}));
  const std::vector<int64_t> runs = {0, 307200, 17, 4, 100000, 1, 1, 65537, 12};
  const std::vector<uint32_t> decoded = DecodeCocoRleString(EncodeCocoRle(runs));
  EXPECT_EQ(std::vector<int64_t>(decoded.begin(), decoded.end()), runs);
  EXPECT_THROW(DecodeCocoRleString("X"),
               std::invalid_argument);  // ends inside a number
  EXPECT_THROW(DecodeCocoRleString("1~"),
               std::invalid_argument);  // outside the alphabet
}

TEST(DetectionMask, RunsAreColumnMajorAndPolygonsAreFilled) {
  Detection d;
  d.width = 3;
  d.height = 4;
  d.rle_counts = {1, 2, 5, 1, 3};  // column 0 rows 1-2, column 2 row 0
  const cv::Mat mask = DetectionMask(d, 3, 4);
  EXPECT_EQ(cv::countNonZero(mask), 3);
  EXPECT_EQ(mask.at<uint8_t>(1, 0), 255);
  EXPECT_EQ(mask.at<uint8_t>(2, 0), 255);
  EXPECT_EQ(mask.at<uint8_t>(0, 2), 255);
  EXPECT_THROW(DetectionMask(d, 4, 3), std::invalid_argument);  // another size
  d.rle_counts = {1, 2};
  EXPECT_THROW(DetectionMask(d, 3, 4),
               std::invalid_argument);  // does not cover it

  Detection p;
  p.polygons = {{2, 2, 6, 2, 6, 5, 2, 5}};
  EXPECT_EQ(cv::countNonZero(DetectionMask(p, 10, 10)), 5 * 4);
}

class DetectionsTest : public ::testing::Test {
 protected:
  void SetUp() override { dir_ = testing::MakeTempDir("detections"); }
  fs::path Write(const json& j) {
    const fs::path path = dir_ / "detections.json";
    std::ofstream(path) << j.dump();
    return path;
  }
  // A frame of 8x6 pixels named `name`.
  static FrameData Frame(const std::string& name) {
    FrameData data;
    data.frame.name = name;
    data.frame.intrinsics = {.width = 8, .height = 6, .fx = 10, .fy = 10, .cx = 4, .cy = 3};
    data.frame.depth_m = cv::Mat(6, 8, CV_32FC1, cv::Scalar(1.0f));
    data.frame.instance_ids = cv::Mat(6, 8, CV_32SC1, cv::Scalar(7));
    data.frame.instances = {{7, Category::kCan, "", 1.0}};
    data.imperfect_instance_ids = data.frame.instance_ids.clone();
    return data;
  }
  fs::path dir_;
};

TEST_F(DetectionsTest, ObjectFormWithImagesCategoriesScoresAndOverlaps) {
  const json j = {
      {"images", {{{"id", 3}, {"file_name", "frames/0003_color.png"}}, {{"id", 4}, {"file_name", "0004.jpg"}}}},
      {"categories",
       {{{"id", 44}, {"name", "bottle"}}, {{"id", 47}, {"name", "cup"}}, {{"id", 1}, {"name", "person"}}}},
      {"annotations",
       {// a bottle on columns 0-3, a cup (-> mug) on columns 2-5
        // scoring higher, a person, a weak bottle
        {{"image_id", 3}, {"category_id", 44}, {"score", 0.8}, {"segmentation", {{0, 0, 3, 0, 3, 5, 0, 5}}}},
        {{"image_id", 3}, {"category_id", 47}, {"score", 0.9}, {"segmentation", {{2, 0, 5, 0, 5, 5, 2, 5}}}},
        {{"image_id", 3}, {"category_id", 1}, {"score", 0.99}, {"segmentation", {{0, 0, 7, 0, 7, 5}}}},
        {{"image_id", 4}, {"category_id", 44}, {"score", 0.2}, {"segmentation", {{0, 0, 3, 0, 3, 5}}}}}}};
  DetectionOptions options;
  options.path = Write(j);
  options.category_map = {{"cup", "mug"}};
  const Detections detections = Detections::Load(options);
  EXPECT_EQ(detections.size(), 2u);
  EXPECT_EQ(detections.num_below_score(), 1);
  EXPECT_EQ(detections.skipped_categories().at("person"), 1);

  FrameData data = Frame("frames/0003");
  detections.ApplyTo(data);
  ASSERT_EQ(data.frame.instances.size(), 2u);
  EXPECT_EQ(data.frame.instances[0].category,
            Category::kMug);  // id 1: the highest score
  EXPECT_DOUBLE_EQ(data.frame.instances[0].score, 0.9);
  EXPECT_EQ(data.frame.instances[1].category, Category::kBottle);
  EXPECT_TRUE(data.imperfect_instance_ids.empty());
  // Columns 2-3 belong to both: the mug, which scores higher, has them.
  EXPECT_EQ(data.frame.instance_ids.at<int32_t>(2, 2), 1);
  EXPECT_EQ(data.frame.instance_ids.at<int32_t>(2, 1), 2);
  EXPECT_EQ(data.frame.instance_ids.at<int32_t>(2, 7), kNoInstance);
  EXPECT_NO_THROW(data.frame.Check());

  FrameData other = Frame("0004");
  detections.ApplyTo(other);
  EXPECT_TRUE(other.frame.instances.empty());
  ASSERT_EQ(other.problems.size(), 1u);
  EXPECT_THAT(other.problems[0], HasSubstr("no detections"));
}

TEST_F(DetectionsTest, ResultsListMatchedByImageIdAndFileName) {
  const json rle = {{"size", {6, 8}}, {"counts", EncodeCocoRle({6, 12, 30})}};  // columns 1-2
  const json j = json::array(
      {{{"image_id", 12}, {"category_name", "can"}, {"score", 0.7}, {"segmentation", rle}},
       {{"file_name", "CAMERA/val/00000/0001_color.png"}, {"category_name", "bowl"}, {"segmentation", rle}}});
  DetectionOptions options;
  options.path = Write(j);
  const Detections detections = Detections::Load(options);
  EXPECT_EQ(detections.ForFrame("0012").size(),
            1u);  // image_id 12 = frame "0012"
  EXPECT_EQ(detections.ForFrame("12").size(), 1u);
  EXPECT_EQ(detections.ForFrame("CAMERA/val/00000/0001").size(), 1u);
  EXPECT_TRUE(detections.ForFrame("CAMERA/val/00000/0012").empty());
  FrameData data = Frame("0012");
  detections.ApplyTo(data);
  ASSERT_EQ(data.frame.instances.size(), 1u);
  EXPECT_EQ(cv::countNonZero(data.frame.instance_ids == 1), 12);
}

// The reason a file's only detection was left out, "" when it was kept.
std::string DroppedReason(const DetectionOptions& options) {
  const Detections detections = Detections::Load(options);
  return detections.dropped().empty() ? "" : detections.dropped()[0].reason;
}

TEST_F(DetectionsTest, ErrorsNameTheFileAndTheDetection) {
  DetectionOptions options;
  options.path = Write(json::array({{{"image_id", 1}, {"category_name", "can"}, {"segmentation", {{"size", {4}}}}}}));
  EXPECT_THAT(DroppedReason(options), HasSubstr("detections.json: detection 0"));
  options.category_map = {{"cup", "teapot"}};
  EXPECT_THROW(options.Check(), std::invalid_argument);
  std::ofstream(options.path) << "[{";
  options.category_map.clear();
  EXPECT_THROW(Detections::Load(options), std::runtime_error);
}

// Found with tests/fuzz/detections_fuzzer (UBSan, on a hand-written input): a 13-character number shifted an int64 by
// 65 bits (undefined behaviour), and runs beyond 2^32 - 1 wrapped when stored.
TEST(DecodeCocoRleString, OverlongNumbersAndRunsThrow) {
  EXPECT_THROW(DecodeCocoRleString("oooooooooooo@"), std::invalid_argument);
  EXPECT_THROW(DecodeCocoRleString(EncodeCocoRle({0, int64_t{1} << 33})), std::invalid_argument);
  EXPECT_EQ(DecodeCocoRleString(EncodeCocoRle({0, 4294967295})), (std::vector<uint32_t>{0, 4294967295u}));
}

// Found with tests/fuzz/detections_fuzzer (UBSan, on a hand-written input): segmentation.size of 1e300 was cast to int
// (undefined behaviour).
TEST_F(DetectionsTest, NonIntegerSizesAndCountsNameTheDetection) {
  DetectionOptions options;
  options.path = Write(json::array(
      {{{"image_id", 1}, {"category_name", "can"}, {"segmentation", {{"size", {1e300, 8}}, {"counts", "0"}}}}}));
  EXPECT_THAT(DroppedReason(options),
              HasSubstr("detections.json: detection 0: segmentation.size[0] = 1e+300 is not an integer"));
  options.path = Write(json::array({{{"image_id", 1},
                                     {"category_name", "can"},
                                     {"segmentation", {{"size", {6, 8}}, {"counts", {1, 5000000000}}}}}}));
  EXPECT_THAT(DroppedReason(options), HasSubstr("detection 0: segmentation.counts[1] = 5000000000 is not an integer "
                                                "in [0, 4294967295]"));
}

// One malformed detection (a polygon of two points, a score outside [0, 1]) is left out with its reason, which its
// frame's problems repeat; the good detections of the frame are kept.
TEST_F(DetectionsTest, ABadDetectionIsDroppedWithItsReasonAndTheOthersStay) {
  const json square = {{0, 0, 3, 0, 3, 5, 0, 5}};
  DetectionOptions options;
  options.path = Write(json::array(
      {{{"image_id", 1}, {"category_name", "can"}, {"score", 0.9}, {"segmentation", {{0, 0, 3, 3}}}},
       {{"image_id", 1}, {"category_name", "can"}, {"score", 1.5}, {"segmentation", square}},
       {{"image_id", 1}, {"category_name", "bowl"}, {"score", 0.8}, {"segmentation", square}, {"scroe", 1}}}));
  const Detections detections = Detections::Load(options);
  EXPECT_EQ(detections.size(), 1u);
  ASSERT_EQ(detections.dropped().size(), 2u);
  EXPECT_THAT(detections.dropped()[0].reason, HasSubstr("detection 0: a polygon needs >= 3 x, y pairs"));
  EXPECT_THAT(detections.dropped()[1].reason, HasSubstr("detection 1: score 1.5 is outside [0, 1]"));
  ASSERT_EQ(detections.warnings().size(), 1u);
  EXPECT_THAT(detections.warnings()[0], HasSubstr("unknown key 'scroe' (did you mean 'score'?)"));
  FrameData data = Frame("0001");
  detections.ApplyTo(data);
  ASSERT_EQ(data.frame.instances.size(), 1u);
  EXPECT_EQ(data.frame.instances[0].category, Category::kBowl);
  ASSERT_EQ(data.problems.size(), 2u);
  EXPECT_THAT(data.problems[0], HasSubstr("detection 0"));
  EXPECT_THAT(data.problems[1], HasSubstr("detection 1"));
}

// A frame whose detections are all of classes that are not NOCS classes says which and how to map them.
TEST_F(DetectionsTest, UnmappedClassesAreNamedWithTheCategoryMapHint) {
  DetectionOptions options;
  options.path =
      Write(json::array({{{"image_id", 1}, {"category_name", "cup"}, {"segmentation", {{0, 0, 3, 0, 3, 5}}}}}));
  const Detections detections = Detections::Load(options);
  FrameData data = Frame("0001");
  detections.ApplyTo(data);
  ASSERT_EQ(data.problems.size(), 1u);
  EXPECT_THAT(data.problems[0], HasSubstr("no detections"));
  EXPECT_THAT(data.problems[0], HasSubstr("'cup' x1"));
  EXPECT_THAT(data.problems[0], HasSubstr("--category-map"));
}

}  // namespace
}  // namespace gcasp
