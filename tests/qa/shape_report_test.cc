// Pictures of g_c's spheres: each sphere where it is, in its index colour.
#include <gtest/gtest.h>

#include "gcasp/qa/shape_report.h"

namespace gcasp {
namespace {

TEST(RenderSpheresThumbnail, DrawsEachSphereInItsOwnColour) {
  std::vector<Sphere> spheres(2);
  spheres[0].center = Eigen::Vector3f(0.0f, 0.3f, 0.0f);
  spheres[0].radius = 0.08f;
  spheres[1].center = Eigen::Vector3f(0.0f, -0.3f, 0.0f);
  spheres[1].radius = 0.08f;
  const cv::Mat image = RenderSpheresThumbnail(spheres, 128);
  ASSERT_EQ(image.size(), cv::Size(128, 128));
  ASSERT_EQ(image.type(), CV_8UC3);
  // y up: sphere 0 in the upper half, sphere 1 in the lower half, white
  // background elsewhere (corners).
  auto coloured = [&](int row_begin, int row_end, cv::Vec3b* mean) {
    long n = 0;
    cv::Vec3d sum(0, 0, 0);
    for (int v = row_begin; v < row_end; ++v)
      for (int u = 0; u < 128; ++u) {
        const cv::Vec3b c = image.at<cv::Vec3b>(v, u);
        if (c != cv::Vec3b(255, 255, 255)) ++n, sum += cv::Vec3d(c[0], c[1], c[2]);
      }
    if (n) *mean = cv::Vec3b(sum[0] / n, sum[1] / n, sum[2] / n);
    return n;
  };
  cv::Vec3b top, bottom;
  EXPECT_GT(coloured(0, 64, &top), 100);
  EXPECT_GT(coloured(64, 128, &bottom), 100);
  EXPECT_GT(cv::norm(cv::Vec3d(top[0], top[1], top[2]) - cv::Vec3d(bottom[0], bottom[1], bottom[2])), 40.0);
  EXPECT_EQ(image.at<cv::Vec3b>(0, 0), cv::Vec3b(255, 255, 255));
  EXPECT_EQ(image.at<cv::Vec3b>(127, 127), cv::Vec3b(255, 255, 255));
}

}  // namespace
}  // namespace gcasp
