// The refinements' shared helpers: which pixel a point reads its observed
// depth from.
#include "gcasp/refine/refine_internal.h"

#include <gtest/gtest.h>

namespace gcasp {
namespace {

// A 4x3 frame whose depth at pixel (u, v) is 1 + u + 10 v metres, with no
// depth at (3, 2).
RgbdFrame NumberedDepthFrame() {
  RgbdFrame frame;
  frame.intrinsics = {4, 3, 100.0, 100.0, 1.5, 1.0};
  frame.depth_m = cv::Mat(3, 4, CV_32FC1);
  for (int v = 0; v < 3; ++v) {
    for (int u = 0; u < 4; ++u) frame.depth_m.at<float>(v, u) = 1.0f + static_cast<float>(u + 10 * v);
  }
  frame.depth_m.at<float>(2, 3) = 0.0f;
  return frame;
}

// The camera-frame point at depth 1 m that projects to pixel coordinates (u, v).
Eigen::Vector3d PointAt(const RgbdFrame& frame, double u, double v) { return frame.intrinsics.Unproject(u, v, 1.0); }

TEST(ObservedDepthAt, ReadsThePixelWhoseCentreIsNearest) {
  const RgbdFrame frame = NumberedDepthFrame();
  EXPECT_EQ(refine_internal::ObservedDepthAt(frame, PointAt(frame, 1.0, 1.0)), 12.0f);
  EXPECT_EQ(refine_internal::ObservedDepthAt(frame, PointAt(frame, 1.49, 0.51)), 12.0f);
  EXPECT_EQ(refine_internal::ObservedDepthAt(frame, PointAt(frame, 1.51, 1.49)), 13.0f);
  EXPECT_EQ(refine_internal::ObservedDepthAt(frame, PointAt(frame, 0.6, 0.4)), 2.0f);
  // Pixel (0, 0) covers [-0.5, 0.5) in both coordinates.
  EXPECT_EQ(refine_internal::ObservedDepthAt(frame, PointAt(frame, -0.49, -0.49)), 1.0f);
}

TEST(ObservedDepthAt, NothingOutsideTheImageBehindTheCameraOrWithoutDepth) {
  const RgbdFrame frame = NumberedDepthFrame();
  EXPECT_FALSE(refine_internal::ObservedDepthAt(frame, PointAt(frame, -0.51, 1.0)));
  EXPECT_FALSE(refine_internal::ObservedDepthAt(frame, PointAt(frame, 3.51, 1.0)));
  EXPECT_FALSE(refine_internal::ObservedDepthAt(frame, PointAt(frame, 1.0, 2.51)));
  EXPECT_FALSE(refine_internal::ObservedDepthAt(frame, PointAt(frame, 3.0, 2.0)));  // no depth
  EXPECT_FALSE(refine_internal::ObservedDepthAt(frame, Eigen::Vector3d(0.0, 0.0, -1.0)));
}

}  // namespace
}  // namespace gcasp
