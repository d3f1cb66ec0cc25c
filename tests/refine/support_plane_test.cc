// The support plane around an object: a tilted table seen by a camera,
// with an object standing on it, another instance beside it and flying
// pixels; the plane comes back to within the noise, and each expected "no
// plane" comes back with its reason.
#include "gcasp/refine/support_plane.h"

#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <cmath>
#include <random>

namespace gcasp {
namespace {

constexpr double kPi = 3.14159265358979323846;

// The table: camera-frame normal toward the camera and the camera's height.
const Eigen::Vector3d kNormal = Eigen::Vector3d(0.05, -0.8, -0.6).normalized();
constexpr double kOffset = 0.5;

struct Scene {
  RgbdFrame frame;
  // Pixels of instance 1 (the object).
  cv::Rect object;
};

// A 320 x 240 frame of the table; instance 1 stands on it (a box of pixels
// whose depth is `object_offset_m` in front of the table, so > 0 above it),
// instance 2 beside it, and 5 % of the other pixels fly (random depth).
Scene TableScene(double object_offset_m) {
  Scene s;
  RgbdFrame& f = s.frame;
  f.name = "table";
  f.intrinsics = {.width = 320, .height = 240, .fx = 290, .fy = 290, .cx = 160, .cy = 120};
  f.depth_m = cv::Mat(240, 320, CV_32F, cv::Scalar(0.0f));
  f.instance_ids = cv::Mat(240, 320, CV_32S, cv::Scalar(kNoInstance));
  s.object = cv::Rect(140, 110, 40, 50);
  const cv::Rect other(60, 140, 30, 30);
  std::mt19937_64 rng(3);
  std::normal_distribution<double> noise(0.0, 0.001);
  std::uniform_real_distribution<double> uniform(0.0, 1.0);
  for (int v = 0; v < 240; ++v) {
    for (int u = 0; u < 320; ++u) {
      const Eigen::Vector3d ray = f.intrinsics.Unproject(u, v, 1.0);
      const double along = kNormal.dot(ray);
      if (along >= -1e-3) continue;  // the ray never meets the table
      double z = -kOffset / along + noise(rng);
      const bool is_object = s.object.contains(cv::Point(u, v)), is_other = other.contains(cv::Point(u, v));
      if (is_object) z -= object_offset_m / -along;  // the object's face, object_offset_m above the table
      if (is_other) z -= 0.03 / -along;
      if (!is_object && !is_other && uniform(rng) < 0.05) z = 0.3 + uniform(rng);
      f.depth_m.at<float>(v, u) = static_cast<float>(z);
      if (is_object) f.instance_ids.at<int32_t>(v, u) = 1;
      if (is_other) f.instance_ids.at<int32_t>(v, u) = 2;
    }
  }
  f.instances = {{.instance_id = 1}, {.instance_id = 2}};
  return s;
}

TEST(FindSupportPlane, FindsTheTableAroundTheObject) {
  const Scene s = TableScene(0.04);
  const SupportPlaneOrReason found = FindSupportPlane(s.frame, 1);
  ASSERT_TRUE(found.plane) << found.reason;
  EXPECT_EQ(found.reason, "");
  const SupportPlane& p = *found.plane;
  EXPECT_NEAR(p.normal_in_camera.norm(), 1.0, 1e-9);
  EXPECT_LT(std::acos(std::min(1.0, p.normal_in_camera.dot(kNormal))) * 180 / kPi, 0.5);
  EXPECT_NEAR(p.offset_m, kOffset, 0.002);
  // The depth's noise (1 mm along the rays, ~0.7 mm across the plane): no
  // flying pixel among the inliers.
  EXPECT_NEAR(p.inlier_rmse_m, 0.0007, 0.0002);
  // The window (3x the mask's box, every 2nd pixel: 4 500), less the
  // object's mask and its clearance (~700), less 5 % flying pixels.
  EXPECT_GT(p.num_inliers, 3400);
  EXPECT_LT(p.num_inliers, 3800);
  // The object stands above it.
  const Eigen::Vector3d on_object = s.frame.intrinsics.Unproject(160, 130, s.frame.depth_m.at<float>(130, 160));
  EXPECT_NEAR(p.Height(on_object), 0.04, 0.004);
  // The same plane every time (PCL's RANSAC is seeded with a constant).
  const SupportPlane again = *FindSupportPlane(s.frame, 1).plane;
  EXPECT_EQ(again.normal_in_camera, p.normal_in_camera);
  EXPECT_EQ(again.offset_m, p.offset_m);
}

TEST(FindSupportPlane, NoPlaneWhenTheObjectIsBehindIt) {
  // A "table" in front of the object: a window pane, a shelf seen from below.
  const SupportPlaneOrReason found = FindSupportPlane(TableScene(-0.04).frame, 1);
  EXPECT_FALSE(found.plane);
  EXPECT_NE(found.reason.find("lie behind the plane"), std::string::npos) << found.reason;
}

TEST(FindSupportPlane, NoPlaneWithoutDepthAroundTheObject) {
  Scene s = TableScene(0.04);
  cv::Mat keep(s.frame.depth_m.size(), CV_8U, cv::Scalar(0));
  keep(s.object).setTo(255);
  cv::Mat depth(s.frame.depth_m.size(), CV_32F, cv::Scalar(0.0f));
  s.frame.depth_m.copyTo(depth, keep);
  s.frame.depth_m = depth;
  const SupportPlaneOrReason found = FindSupportPlane(s.frame, 1);
  EXPECT_FALSE(found.plane);
  EXPECT_EQ(found.reason, "0 depth points around the object (fewer than 200)");
}

TEST(FindSupportPlane, NoPlaneInClutter) {
  // Every background pixel at a random depth: no plane holds 30 % of them.
  Scene s = TableScene(0.04);
  std::mt19937_64 rng(5);
  std::uniform_real_distribution<float> uniform(0.3f, 1.5f);
  for (int v = 0; v < 240; ++v) {
    for (int u = 0; u < 320; ++u) {
      if (s.frame.instance_ids.at<int32_t>(v, u) == kNoInstance) s.frame.depth_m.at<float>(v, u) = uniform(rng);
    }
  }
  const SupportPlaneOrReason found = FindSupportPlane(s.frame, 1);
  EXPECT_FALSE(found.plane);
  EXPECT_NE(found.reason.find("no dominant plane around the object"), std::string::npos) << found.reason;
}

TEST(FindSupportPlane, AnInstanceWithoutPixelsIsBadInput) {
  const Scene s = TableScene(0.04);
  try {
    FindSupportPlane(s.frame, 7);
    FAIL() << "no exception";
  } catch (const std::invalid_argument& e) {
    EXPECT_STREQ(e.what(), "FindSupportPlane: instance 7 of table has no pixels");
  }
}

TEST(SupportPlaneOptions, CheckNamesTheField) {
  auto message = [](auto change) {
    SupportPlaneOptions o;
    change(o);
    try {
      o.Check();
    } catch (const std::invalid_argument& e) {
      return std::string(e.what());
    }
    return std::string();
  };
  EXPECT_EQ(message([](SupportPlaneOptions&) {}), "");
  EXPECT_EQ(message([](SupportPlaneOptions& o) { o.window_scale = 0.5; }),
            "SupportPlaneOptions.window_scale must be >= 1");
  EXPECT_EQ(message([](SupportPlaneOptions& o) { o.stride_px = 0; }), "SupportPlaneOptions.stride_px must be >= 1");
  EXPECT_EQ(message([](SupportPlaneOptions& o) { o.min_points = 2; }), "SupportPlaneOptions.min_points must be >= 3");
  EXPECT_EQ(message([](SupportPlaneOptions& o) { o.inlier_distance_m = 0; }),
            "SupportPlaneOptions.inlier_distance_m must be > 0");
  EXPECT_EQ(message([](SupportPlaneOptions& o) { o.min_inlier_share = 1.5; }),
            "SupportPlaneOptions.min_inlier_share must be in (0, 1]");
  EXPECT_EQ(message([](SupportPlaneOptions& o) { o.max_share_behind = -0.1; }),
            "SupportPlaneOptions.max_share_behind must be in [0, 1]");
}

}  // namespace
}  // namespace gcasp
