#include "gcasp/core/backproject.h"

#include <cmath>
#include <limits>
#include <set>
#include <stdexcept>
#include <utility>

#include <gtest/gtest.h>

namespace gcasp {
namespace {

constexpr int kWidth = 8;
constexpr int kHeight = 6;
constexpr float kDepth = 0.8f;

Intrinsics SmallCamera() {
  return {.width = kWidth, .height = kHeight, .fx = 500.0, .fy = 400.0, .cx = 3.5, .cy = 2.25};
}

// A fronto-parallel plane at z = 0.8 m with invalid pixels (u, v):
// (1, 0) = 0, (4, 3) = NaN, (7, 5) = -1, (2, 4) = +inf.
cv::Mat PlaneDepth() {
  cv::Mat depth(kHeight, kWidth, CV_32FC1, cv::Scalar(kDepth));
  depth.at<float>(0, 1) = 0.0f;
  depth.at<float>(3, 4) = std::numeric_limits<float>::quiet_NaN();
  depth.at<float>(5, 7) = -1.0f;
  depth.at<float>(4, 2) = std::numeric_limits<float>::infinity();
  return depth;
}

const std::set<std::pair<int, int>> kInvalid = {{1, 0}, {4, 3}, {7, 5}, {2, 4}};

void ExpectOnThePlane(const BackprojectedPoints& result, const Intrinsics& k) {
  ASSERT_EQ(result.points_in_camera.cols(), static_cast<Eigen::Index>(result.pixels.size()));
  const double z = static_cast<double>(kDepth);
  for (size_t i = 0; i < result.pixels.size(); ++i) {
    const int u = result.pixels[i].x();
    const int v = result.pixels[i].y();
    const Eigen::Vector3d p = result.points_in_camera.col(static_cast<Eigen::Index>(i));
    EXPECT_EQ(p.z(), z) << u << "," << v;
    EXPECT_NEAR(p.x(), (u - k.cx) * z / k.fx, 1e-15) << u << "," << v;
    EXPECT_NEAR(p.y(), (v - k.cy) * z / k.fy, 1e-15) << u << "," << v;
    const Eigen::Vector2d pixel = k.Project(p);
    EXPECT_NEAR(pixel.x(), u, 1e-12);
    EXPECT_NEAR(pixel.y(), v, 1e-12);
  }
}

TEST(BackprojectTest, PlaneWithInvalidPixels) {
  const Intrinsics k = SmallCamera();
  const BackprojectedPoints result = BackprojectDepth(PlaneDepth(), k);
  EXPECT_EQ(result.num_invalid, 4);
  ASSERT_EQ(result.points_in_camera.cols(), kWidth * kHeight - 4);
  ExpectOnThePlane(result, k);
  // Every valid pixel once, in row-major order, none of the invalid ones.
  size_t i = 0;
  for (int v = 0; v < kHeight; ++v) {
    for (int u = 0; u < kWidth; ++u) {
      if (kInvalid.count({u, v})) continue;
      ASSERT_LT(i, result.pixels.size());
      EXPECT_EQ(result.pixels[i], Eigen::Vector2i(u, v));
      ++i;
    }
  }
  EXPECT_EQ(i, result.pixels.size());
}

TEST(BackprojectTest, MaskSelectsPixelsAndCountsOnlySelectedInvalidOnes) {
  const Intrinsics k = SmallCamera();
  cv::Mat mask(kHeight, kWidth, CV_8UC1, cv::Scalar(0));
  // Columns 3..5 of rows 2..3: six pixels, (4, 3) among them is NaN.
  mask(cv::Rect(3, 2, 3, 2)).setTo(1);
  // A non-zero value other than 255 selects too.
  mask.at<uint8_t>(0, 0) = 255;
  const BackprojectedPoints result = BackprojectDepth(PlaneDepth(), k, mask);
  EXPECT_EQ(result.num_invalid, 1);
  ASSERT_EQ(result.pixels.size(), 6u);
  const std::vector<Eigen::Vector2i> expected = {{0, 0}, {3, 2}, {4, 2}, {5, 2}, {3, 3}, {5, 3}};
  for (size_t i = 0; i < expected.size(); ++i) EXPECT_EQ(result.pixels[i], expected[i]) << i;
  ExpectOnThePlane(result, k);

  // An all-zero mask selects nothing.
  const BackprojectedPoints none = BackprojectDepth(PlaneDepth(), k, cv::Mat(kHeight, kWidth, CV_8UC1, cv::Scalar(0)));
  EXPECT_EQ(none.points_in_camera.cols(), 0);
  EXPECT_TRUE(none.pixels.empty());
  EXPECT_EQ(none.num_invalid, 0);
}

TEST(BackprojectTest, VaryingDepthScalesTheRays) {
  const Intrinsics k = SmallCamera();
  cv::Mat depth(kHeight, kWidth, CV_32FC1);
  for (int v = 0; v < kHeight; ++v) {
    for (int u = 0; u < kWidth; ++u) depth.at<float>(v, u) = 0.5f + 0.25f * static_cast<float>(u + v);
  }
  const BackprojectedPoints result = BackprojectDepth(depth, k);
  EXPECT_EQ(result.num_invalid, 0);
  ASSERT_EQ(result.pixels.size(), static_cast<size_t>(kWidth * kHeight));
  for (size_t i = 0; i < result.pixels.size(); ++i) {
    const int u = result.pixels[i].x(), v = result.pixels[i].y();
    const double z = 0.5 + 0.25 * (u + v);  // exact in float
    EXPECT_LT((result.points_in_camera.col(static_cast<Eigen::Index>(i)) - k.Unproject(u, v, z)).norm(), 1e-15);
  }
}

TEST(BackprojectTest, ThrowsOnSizeOrTypeMismatch) {
  const Intrinsics k = SmallCamera();
  Intrinsics wider = k;
  wider.width = kWidth + 1;
  EXPECT_THROW(BackprojectDepth(PlaneDepth(), wider), std::invalid_argument);
  Intrinsics taller = k;
  taller.height = kHeight + 1;
  EXPECT_THROW(BackprojectDepth(PlaneDepth(), taller), std::invalid_argument);
  cv::Mat depth64;
  PlaneDepth().convertTo(depth64, CV_64FC1);
  EXPECT_THROW(BackprojectDepth(depth64, k), std::invalid_argument);
  cv::Mat depth16(kHeight, kWidth, CV_16UC1, cv::Scalar(800));
  EXPECT_THROW(BackprojectDepth(depth16, k), std::invalid_argument);
  EXPECT_THROW(BackprojectDepth(PlaneDepth(), k, cv::Mat(kHeight, kWidth + 1, CV_8UC1, cv::Scalar(1))),
               std::invalid_argument);
  EXPECT_THROW(BackprojectDepth(PlaneDepth(), k, cv::Mat(kHeight, kWidth, CV_32SC1, cv::Scalar(1))),
               std::invalid_argument);
}

TEST(BackprojectTest, InstancePoints) {
  RgbdFrame frame;
  frame.intrinsics = SmallCamera();
  frame.depth_m = PlaneDepth();
  frame.instance_ids = cv::Mat(kHeight, kWidth, CV_32SC1, cv::Scalar(kNoInstance));
  // Instance 3: the left 2 columns (12 pixels, (1, 0) invalid); instance 5: pixel (6, 1).
  frame.instance_ids(cv::Rect(0, 0, 2, kHeight)).setTo(3);
  frame.instance_ids.at<int32_t>(1, 6) = 5;
  ASSERT_NO_THROW(frame.Check());

  const BackprojectedPoints three = BackprojectInstance(frame, 3);
  EXPECT_EQ(three.num_invalid, 1);
  ASSERT_EQ(three.pixels.size(), 11u);
  for (const Eigen::Vector2i& pixel : three.pixels) EXPECT_LT(pixel.x(), 2);
  ExpectOnThePlane(three, frame.intrinsics);

  const BackprojectedPoints five = BackprojectInstance(frame, 5);
  EXPECT_EQ(five.num_invalid, 0);
  ASSERT_EQ(five.pixels.size(), 1u);
  EXPECT_EQ(five.pixels[0], Eigen::Vector2i(6, 1));

  const BackprojectedPoints absent = BackprojectInstance(frame, 42);
  EXPECT_EQ(absent.pixels.size(), 0u);
  EXPECT_EQ(absent.num_invalid, 0);
}

}  // namespace
}  // namespace gcasp
