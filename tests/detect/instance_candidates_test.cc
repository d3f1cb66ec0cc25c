// Object candidates of frames without masks, on the analytic tabletop of
// tests/support/sdf_scene.h (exact depth, known instance masks): the
// example's four objects come out as four candidates (the mug with its
// handle), two cans standing side by side in contact are split at their
// seam (or, of other colours, at the colour edge), a frame without a
// table has no plane and says why, a table parted by a box lying across it
// keeps both parts, and what is too small or too large is rejected with the
// reason.
#include "gcasp/detect/instance_candidates.h"

#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <opencv2/core.hpp>

#include "gcasp/detect/classifier_examples.h"
#include "gcasp/synth/sdf_primitives.h"
#include "support/sdf_scene.h"

namespace gcasp {
namespace {

using testing::LookAtTable;
using testing::RenderedFrame;
using testing::SdfScene;

RgbdFrame Frame(const SdfScene& scene, double distance, double elevation_deg, double azimuth_deg,
                double table_half_extent = 0.6, double floor_below_m = 0.0) {
  RgbdFrame f;
  f.name = "test";
  f.intrinsics = NocsRealIntrinsics();
  const RenderedFrame r =
      scene.Render(f.intrinsics, LookAtTable(distance, elevation_deg, azimuth_deg), table_half_extent, floor_below_m);
  f.depth_m = r.depth_m;
  f.instance_ids = r.instance_ids;
  f.color = r.color;
  for (const auto& o : scene.objects()) f.instances.push_back({.instance_id = o.instance_id, .category = o.category});
  return f;
}

// The candidates, for failure messages.
std::string Describe(const CandidateSegmentation& found) {
  std::string text;
  for (const Candidate& c : found.candidates) {
    text += "candidate " + std::to_string(c.id) + ": " + std::to_string(c.num_pixels) + " px at (" +
            std::to_string(c.box.x) + ", " + std::to_string(c.box.y) + ") " + std::to_string(c.box.width) + "x" +
            std::to_string(c.box.height) + ", extent " + std::to_string(c.extent_m) + "\n";
  }
  for (const RejectedCandidate& r : found.rejected) text += "rejected: " + r.reason + "\n";
  return text;
}

// The IoU of each candidate with the instance it covers best, by instance id.
std::map<int32_t, double> CoveredInstances(const CandidateSegmentation& found, const RgbdFrame& frame) {
  std::map<int32_t, double> covered;
  for (const CandidateMatch& m : MatchCandidates(found, frame, 0.01)) {
    if (m.instance_id != kNoInstance) covered[m.instance_id] = std::max(covered[m.instance_id], m.iou);
  }
  return covered;
}

TEST(InstanceCandidates, TheExampleTabletopsObjectsAreOneCandidateEach) {
  const SdfScene scene = testing::ExampleTabletop();
  for (const double elevation : {40.0, 56.0}) {
    const RgbdFrame frame = Frame(scene, 0.75, elevation, 20.0);
    const CandidateSegmentation found = FindCandidates(frame);
    ASSERT_TRUE(found.plane) << found.plane_reason;
    // The table is y = 0 of the world: its normal in the camera is the camera's view of world up.
    const Sim3d camera_from_world = LookAtTable(0.75, elevation, 20.0);
    const Eigen::Vector3d up = camera_from_world.rotation * Eigen::Vector3d::UnitY();
    EXPECT_GT(found.plane->normal_in_camera.dot(up), std::cos(1.0 * M_PI / 180));
    EXPECT_NEAR(found.plane->offset_m, 0.75 * std::sin(elevation * M_PI / 180), 0.005);
    ASSERT_EQ(found.candidates.size(), 4u) << "elevation " << elevation << "\n" << Describe(found);
    const std::map<int32_t, double> covered = CoveredInstances(found, frame);
    for (const auto& o : scene.objects()) {
      ASSERT_TRUE(covered.count(o.instance_id)) << Name(o.category);
      // Exact masks include the bottom centimetre that sits at the table's height.
      EXPECT_GT(covered.at(o.instance_id), 0.85) << Name(o.category) << " at elevation " << elevation;
    }
  }
}

TEST(InstanceCandidates, TwoCansStandingInContactAreSplitAtTheSeam) {
  const SdfScene scene = testing::TwoCansInContact();
  // Seen at 20 degrees the groove is half hidden and the pair stays one (of
  // other colours, the colour edge parts it: the next test).
  for (const double azimuth : {0.0}) {
    const RgbdFrame frame = Frame(scene, 0.6, 35.0, azimuth);  // side by side as the camera sees them
    CandidateOptions seams_off;
    seams_off.seam_angle_deg = 0;
    EXPECT_EQ(FindCandidates(frame, seams_off).candidates.size(), 1u)
        << "without seams the pair is one, azimuth " << azimuth;
    const CandidateSegmentation found = FindCandidates(frame);
    ASSERT_EQ(found.candidates.size(), 2u) << Describe(found);
    const std::map<int32_t, double> covered = CoveredInstances(found, frame);
    EXPECT_GT(covered.at(1), 0.85) << "azimuth " << azimuth;
    EXPECT_GT(covered.at(2), 0.85) << "azimuth " << azimuth;
  }
}

// Seen at 20 degrees two cans in contact hide their seam; of other colours
// they come apart at the colour edge where colour edges are on.
TEST(InstanceCandidates, TwoCansOfOtherColoursInContactAreSplitAtTheColourEdge) {
  const SdfScene scene = testing::TwoCansInContact({0.8, 0.2, 0.2}, {0.2, 0.6, 0.3});
  const RgbdFrame frame = Frame(scene, 0.6, 35.0, 20.0);
  ASSERT_EQ(FindCandidates(frame).candidates.size(), 1u) << "the seam is hidden: colour edges are off by default";
  CandidateOptions colour;
  colour.colour_edge = 12;
  const CandidateSegmentation found = FindCandidates(frame, colour);
  ASSERT_EQ(found.candidates.size(), 2u) << Describe(found);
  const std::map<int32_t, double> covered = CoveredInstances(found, frame);
  EXPECT_GT(covered.at(1), 0.9);
  EXPECT_GT(covered.at(2), 0.9);
  // One colour: the colour edge finds nothing to part.
  EXPECT_EQ(FindCandidates(Frame(testing::TwoCansInContact(), 0.6, 35.0, 20.0), colour).candidates.size(), 1u);
}

TEST(InstanceCandidates, AFrameWithoutATableSaysSoAndSplitsByDepthJumps) {
  SdfScene scene;
  scene.Add({.instance_id = 1, .category = Category::kCan, .sdf = testing::CappedCylinderSdf(0.035, 0.12)});
  const RgbdFrame frame = Frame(scene, 0.5, 30.0, 0.0, /*table_half_extent=*/0.0);
  const CandidateSegmentation found = FindCandidates(frame);
  EXPECT_FALSE(found.plane);
  EXPECT_FALSE(found.plane_reason.empty());
  ASSERT_EQ(found.candidates.size(), 1u);
  EXPECT_GT(CoveredInstances(found, frame).at(1), 0.95);
}

// A far camera sees more of the floor than of the small table the can
// stands on: the table is the support all the same, and the can its one
// candidate (on the floor's plane everything would be too high above it).
TEST(InstanceCandidates, TheTableIsTheSupportThoughTheFloorAroundItIsLarger) {
  SdfScene scene;
  scene.Add({.instance_id = 1, .category = Category::kCan, .sdf = testing::CappedCylinderSdf(0.035, 0.12)});
  const double distance = 1.6, elevation = 50.0;
  const RgbdFrame frame = Frame(scene, distance, elevation, 0.0, /*table_half_extent=*/0.35, /*floor_below_m=*/0.76);
  int table_pixels = 0, floor_pixels = 0;
  const Sim3d world_from_camera = LookAtTable(distance, elevation, 0.0).Inverse();
  for (int v = 0; v < frame.depth_m.rows; ++v) {
    for (int u = 0; u < frame.depth_m.cols; ++u) {
      const float z = frame.depth_m.at<float>(v, u);
      if (z <= 0 || frame.instance_ids.at<int32_t>(v, u) != kNoInstance) continue;
      const double y = (world_from_camera * frame.intrinsics.Unproject(u, v, z)).y();
      (y > -0.01 ? table_pixels : floor_pixels)++;
    }
  }
  ASSERT_GT(floor_pixels, table_pixels);
  const CandidateSegmentation found = FindCandidates(frame);
  ASSERT_TRUE(found.plane) << found.plane_reason;
  EXPECT_NEAR(found.plane->offset_m, distance * std::sin(elevation * M_PI / 180), 0.005);
  ASSERT_EQ(found.candidates.size(), 1u) << Describe(found);
  EXPECT_GT(CoveredInstances(found, frame).at(1), 0.85);
}

// Pixels just above the table join an object they touch (its foot, a
// closed laptop lying flat) but not the table's own pixels: with the
// sensor's noise a 1 cm box's candidate covers nearly all of it, where
// without them the noise eats into its top and sides.
TEST(InstanceCandidates, AThinObjectIsWholeWithThePixelsJustAboveTheTable) {
  SdfScene scene;
  scene.Add({.instance_id = 1,
             .category = Category::kLaptop,
             .sdf = RoundedBox({0, 0.005, 0}, {0.12, 0.005, 0.09}, 0.001),
             .world_from_object = Sim3d(1.0, Eigen::Matrix3d::Identity(), {0, 0, 0})});
  RgbdFrame frame = Frame(scene, 0.8, 35.0, 10.0);
  cv::Mat noise(frame.depth_m.size(), CV_32F);
  cv::theRNG().state = 7;
  cv::randn(noise, 0.0, 0.0015);
  frame.depth_m.setTo(0, frame.depth_m <= 0);
  cv::Mat valid = frame.depth_m > 0;
  cv::add(frame.depth_m, noise, frame.depth_m, valid);
  CandidateOptions strong_only;
  strong_only.weak_height_share = 1.0;
  const double iou_strong = CoveredInstances(FindCandidates(frame, strong_only), frame)[1];
  const CandidateSegmentation found = FindCandidates(frame);
  ASSERT_EQ(found.candidates.size(), 1u) << Describe(found);
  const double iou = CoveredInstances(found, frame).at(1);
  EXPECT_GT(iou, 0.97);               // 0.984 when written
  EXPECT_LT(iou_strong, iou - 0.03);  // 0.937
}

// A long box lying across the table parts the table's visible pixels in
// two: the can on the smaller side is on the table too, where only the
// largest region made the table's extent it was "not on the plane".
TEST(InstanceCandidates, ATablePartedByALyingObjectKeepsBothPartsInItsExtent) {
  SdfScene scene;
  for (int k = -6; k <= 6; ++k) {  // the box in pieces: the scene bounds each object by 0.25 m
    scene.Add({.instance_id = 10 + k,
               .category = Category::kLaptop,
               .sdf = RoundedBox({0, 0.04, 0}, {0.2, 0.04, 0.03}, 0.002),
               .world_from_object = Sim3d(1.0, Eigen::Matrix3d::Identity(), {0.4 * k, 0, 0})});
  }
  for (const int side : {-1, 1}) {
    scene.Add({.instance_id = side < 0 ? 2 : 3,
               .category = Category::kCan,
               .sdf = testing::CappedCylinderSdf(0.035, 0.12),
               .world_from_object = Sim3d(1.0, Eigen::Matrix3d::Identity(), {0.1 * side, 0, 0.3 * side})});
  }
  const RgbdFrame frame = Frame(scene, 1.2, 45.0, 0.0, /*table_half_extent=*/1.5);
  const CandidateSegmentation found = FindCandidates(frame);
  ASSERT_TRUE(found.plane) << found.plane_reason;
  const std::map<int32_t, double> covered = CoveredInstances(found, frame);
  EXPECT_GT(covered.count(2) ? covered.at(2) : 0.0, 0.85) << Describe(found);
  EXPECT_GT(covered.count(3) ? covered.at(3) : 0.0, 0.85) << Describe(found);
  CandidateOptions largest_only;
  largest_only.plane_region_share = 1.0;
  const CandidateSegmentation before = FindCandidates(frame, largest_only);
  EXPECT_EQ(before.candidates.size(), 1u) << Describe(before);
  int off_plane = 0;
  for (const RejectedCandidate& r : before.rejected) off_plane += r.reason.rfind("not on the plane", 0) == 0;
  EXPECT_EQ(off_plane, 1) << Describe(before);
}

TEST(InstanceCandidates, TooSmallAndTooLargeAreRejectedWithTheReason) {
  SdfScene scene;
  scene.Add({.instance_id = 1, .category = Category::kCan, .sdf = testing::CappedCylinderSdf(0.035, 0.12)});
  const RgbdFrame frame = Frame(scene, 0.6, 35.0, 0.0);
  CandidateOptions small;
  small.max_extent_m = 0.05;
  const CandidateSegmentation found = FindCandidates(frame, small);
  EXPECT_TRUE(found.candidates.empty());
  ASSERT_EQ(found.rejected.size(), 1u);
  EXPECT_NE(found.rejected[0].reason.find("larger than 0.05"), std::string::npos) << found.rejected[0].reason;
  CandidateOptions many;
  many.min_pixels = 1000000;
  const CandidateSegmentation none = FindCandidates(frame, many);
  ASSERT_EQ(none.rejected.size(), 1u);
  EXPECT_NE(none.rejected[0].reason.find("fewer than 1000000"), std::string::npos) << none.rejected[0].reason;
  EXPECT_EQ(cv::countNonZero(none.ids != kNoInstance), 0);
}

// The outline of a 4x3 block: its 10 rim pixels; in a view that ends at
// the block's left column, that column (3 pixels) is on the border.
TEST(InstanceCandidates, TheOutlineCountsTheBorderOfTheImageOrOfAView) {
  cv::Mat mask(20, 20, CV_8U, cv::Scalar(0));
  std::vector<cv::Point> pixels;
  for (int v = 5; v < 8; ++v) {
    for (int u = 6; u < 10; ++u) {
      mask.at<uchar>(v, u) = 1;
      pixels.emplace_back(u, v);
    }
  }
  const OutlineCount whole = CountOutline(mask, pixels);
  EXPECT_EQ(whole.outline_pixels, 10);
  EXPECT_EQ(whole.border_pixels, 0);
  EXPECT_EQ(whole.BorderShare(), 0.0);
  const cv::Rect view(6, 0, 14, 20);
  std::vector<cv::Point> in_view;
  for (const cv::Point& p : pixels) in_view.push_back(p - view.tl());
  const OutlineCount cut = CountOutline(mask(view), in_view);
  EXPECT_EQ(cut.outline_pixels, 10);
  EXPECT_EQ(cut.border_pixels, 3);
  EXPECT_DOUBLE_EQ(cut.BorderShare(), 0.3);
}

TEST(InstanceCandidates, OptionsNameTheBadField) {
  CandidateOptions o;
  o.max_border_share = 2;
  EXPECT_THROW(
      try { o.Check(); } catch (const std::invalid_argument& e) {
        EXPECT_NE(std::string(e.what()).find("CandidateOptions.max_border_share"), std::string::npos);
        throw;
      },
      std::invalid_argument);
}

}  // namespace
}  // namespace gcasp
