#include "gcasp/render/renderer.h"

#include <cmath>
#include <cstdlib>
#include <filesystem>

#include <gtest/gtest.h>
#include <opencv2/core.hpp>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include "gcasp/raycast/ray_caster.h"
#include "gcasp/render/projection.h"
#include "gcasp/scene/scene.h"
#include "render/tabletop_meshes.h"

namespace gcasp {
namespace {

using testing::SmallIntrinsics;
using testing::TabletopScene;
using testing::TabletopView;

std::vector<RenderObject> ToRenderObjects(const Scene& scene) {
  std::vector<RenderObject> objects;
  for (const SceneObject& o : scene.objects) {
    objects.push_back(
        {o.mesh_in_object, o.pose.camera_from_object, o.pose.instance_id, CategoryColor01(o.pose.category)});
  }
  return objects;
}

TEST(ProjectionTest, MapsPixelCentresToOpenGlPixelCentres) {
  const Intrinsics in = NocsCameraIntrinsics();
  const Eigen::Matrix4d clip_from_camera = ClipFromCamera(in, 0.1, 10.0);
  for (const Eigen::Vector3d p : {Eigen::Vector3d(0.1, -0.2, 1.3), Eigen::Vector3d(-0.3, 0.25, 0.7)}) {
    const Eigen::Vector4d clip = clip_from_camera * p.homogeneous();
    const Eigen::Vector3d ndc = clip.head<3>() / clip.w();
    const Eigen::Vector2d window((ndc.x() + 1.0) * 0.5 * in.width, (ndc.y() + 1.0) * 0.5 * in.height);
    const Eigen::Vector2d pixel = in.Project(p);
    EXPECT_NEAR(window.x(), pixel.x() + 0.5, 1e-9);
    EXPECT_NEAR(window.y(), pixel.y() + 0.5, 1e-9);
  }
  auto ndc_z = [&](double z) {
    const Eigen::Vector4d clip = clip_from_camera * Eigen::Vector4d(0, 0, z, 1);
    return clip.z() / clip.w();
  };
  EXPECT_NEAR(ndc_z(0.1), -1.0, 1e-12);
  EXPECT_NEAR(ndc_z(10.0), 1.0, 1e-12);
  EXPECT_THROW(ClipFromCamera(in, 0.0, 1.0), std::invalid_argument);
  EXPECT_THROW(ClipFromCamera(in, 1.0, 1.0), std::invalid_argument);
}

TEST(RenderOptionsTest, CheckNamesTheField) {
  RenderOptions o;
  EXPECT_NO_THROW(o.Check());
  o.far_m = o.near_m;
  try {
    o.Check();
    FAIL();
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("far_m"), std::string::npos);
  }
  o = RenderOptions();
  o.ambient = 1.5;
  EXPECT_THROW(o.Check(), std::invalid_argument);
  o = RenderOptions();
  o.light_direction_in_camera.setZero();
  EXPECT_THROW(o.Check(), std::invalid_argument);
}

TEST(RendererTest, CoreProfileContextOnOsMesa) {
  Renderer renderer;
  const std::string description = renderer.Describe();
  // Mesa gives the newest core profile compatible with the 3.3 asked for.
  int major = 0, minor = 0;
  ASSERT_EQ(std::sscanf(description.c_str(), "OpenGL %d.%d", &major, &minor), 2) << description;
  EXPECT_GE(major * 10 + minor, 33) << description;
  EXPECT_NE(description.find("Core Profile"), std::string::npos) << description;
}

TEST(RendererTest, EmptySceneRendersNothing) {
  Renderer renderer;
  const RenderedImages r = renderer.Render(SmallIntrinsics());
  EXPECT_EQ(cv::countNonZero(r.depth_m), 0);
  EXPECT_EQ(cv::countNonZero(r.ids != -1), 0);
  ASSERT_EQ(r.color.type(), CV_8UC3);
  EXPECT_EQ(cv::countNonZero(r.color.reshape(1)), 0);
}

TEST(RendererTest, RejectsBadObjects) {
  Renderer renderer;
  RenderObject empty;
  EXPECT_THROW(renderer.SetScene({empty}), std::invalid_argument);
  RenderObject negative{BoxMesh(Eigen::Vector3d::Constant(0.1)), Sim3d(), -2};
  EXPECT_THROW(renderer.SetScene({negative}), std::invalid_argument);
}

// A box 1 m ahead, facing the camera: exact depth, ids, normals, colour.
TEST(RendererTest, BoxFacingTheCamera) {
  Renderer renderer;
  const Intrinsics in = SmallIntrinsics();
  RenderObject box{BoxMesh(Eigen::Vector3d(0.4, 0.3, 0.2)),
                   Sim3d(1.0, Eigen::Matrix3d::Identity(), Eigen::Vector3d(0, 0, 1.1)), 7,
                   Eigen::Vector3d(1.0, 0.0, 0.0)};
  renderer.SetScene({box});
  RenderOptions options;
  options.light_direction_in_camera = Eigen::Vector3d(0, 0, -1);  // head-on light
  options.ambient = 0.0;
  const RenderedImages r = renderer.Render(in, options);
  // The front face z = 1.0 spans |x| <= 0.2, |y| <= 0.15: u = 79.5 +- 30, v = 59.5 +- 22.5.
  const cv::Vec3f normal = r.normals_in_camera.at<cv::Vec3f>(60, 80);
  EXPECT_NEAR(r.depth_m.at<float>(60, 80), 1.0f, 1e-6);
  EXPECT_EQ(r.ids.at<int>(60, 80), 7);
  EXPECT_NEAR(normal[2], -1.0f, 1e-6);
  EXPECT_EQ(r.color.at<cv::Vec3b>(60, 80), cv::Vec3b(255, 0, 0));
  EXPECT_EQ(r.ids.at<int>(60, 50), 7);   // u = 50 inside (>= 49.5)
  EXPECT_EQ(r.ids.at<int>(60, 49), -1);  // u = 49 outside
  EXPECT_EQ(r.ids.at<int>(37, 80), 7);   // v = 37 inside (>= 37)
  EXPECT_EQ(r.ids.at<int>(36, 80), -1);
  EXPECT_EQ(r.depth_m.at<float>(5, 5), 0.0f);
  EXPECT_EQ(cv::countNonZero(r.ids == 7), cv::countNonZero(r.depth_m));
  // SetPose moves it without uploading again.
  renderer.SetPose(0, Sim3d(1.0, Eigen::Matrix3d::Identity(), Eigen::Vector3d(0, 0, 2.1)));
  EXPECT_NEAR(renderer.Render(in, options).depth_m.at<float>(60, 80), 2.0f, 1e-6);
}

// The requirement: rendered depth agrees with Embree ray casting of the same
// scene within 1 mm wherever both hit.
TEST(RendererTest, DepthAgreesWithEmbreeWithinOneMillimetre) {
  for (const Intrinsics& in : {SmallIntrinsics(), NocsCameraIntrinsics()}) {
    const Scene scene = TabletopScene(in, TabletopView());
    Renderer renderer;
    renderer.SetScene(ToRenderObjects(scene));
    const RenderedImages gl = renderer.Render(in);
    RayCaster caster;
    for (size_t k = 0; k < scene.objects.size(); ++k) {
      caster.AddMesh(scene.objects[k].mesh_in_object.Transformed(scene.objects[k].pose.camera_from_object),
                     scene.objects[k].pose.instance_id);
    }
    caster.Commit();
    const DepthImages rc = caster.Render(in, Sim3d());
    // Depth edges (a jump of > 1 cm within a pixel's 3x3 neighbourhood in
    // the ray-cast depth): there llvmpipe's sub-pixel snapping of vertices
    // (1/256 pixel) may put the pixel centre on the other side of a
    // silhouette than Embree does, and the two see different surfaces.
    cv::Mat rc_for_edges = rc.depth_m.clone();
    rc_for_edges.setTo(100.0f, rc.depth_m == 0);
    cv::Mat local_max, local_min;
    cv::dilate(rc_for_edges, local_max, cv::Mat());
    cv::erode(rc_for_edges, local_min, cv::Mat());
    const cv::Mat depth_edge = (local_max - local_min) > 0.01f;
    int both = 0, only_gl = 0, only_rc = 0, same_id = 0, normals_agree = 0, beyond_1mm = 0, beyond_1mm_off_edges = 0;
    double max_diff = 0.0, max_diff_off_edges = 0.0, sum_diff = 0.0;
    for (int v = 0; v < in.height; ++v) {
      for (int u = 0; u < in.width; ++u) {
        const float a = gl.depth_m.at<float>(v, u), b = rc.depth_m.at<float>(v, u);
        if (a > 0 && b > 0) {
          ++both;
          const double d = std::abs(a - b);
          const bool edge = depth_edge.at<uint8_t>(v, u) != 0;
          max_diff = std::max(max_diff, d);
          if (!edge) max_diff_off_edges = std::max(max_diff_off_edges, d);
          sum_diff += d;
          beyond_1mm += d > 1e-3;
          beyond_1mm_off_edges += d > 1e-3 && !edge;
          if (gl.ids.at<int>(v, u) == rc.ids.at<int>(v, u)) {
            ++same_id;
            const cv::Vec3f n1 = gl.normals_in_camera.at<cv::Vec3f>(v, u);
            const cv::Vec3f n2 = rc.normals_in_camera.at<cv::Vec3f>(v, u);
            normals_agree += n1.dot(n2) > 0.999f;
          }
        } else {
          only_gl += a > 0;
          only_rc += b > 0;
        }
      }
    }
    std::printf(
        "%dx%d: both hit %d, only GL %d, only Embree %d; |GL - Embree| max %.3g mm (%.3g mm off depth "
        "edges), mean %.3g mm; %d pixels beyond 1 mm (%d off depth edges); same id %.5f, normals agree %.4f\n",
        in.width, in.height, both, only_gl, only_rc, 1000 * max_diff, 1000 * max_diff_off_edges, 1000 * sum_diff / both,
        beyond_1mm, beyond_1mm_off_edges, double(same_id) / both, double(normals_agree) / same_id);
    ASSERT_GT(both, in.width * in.height / 20);
    EXPECT_LT(max_diff_off_edges, 1e-3);
    EXPECT_EQ(beyond_1mm_off_edges, 0);
    EXPECT_LE(beyond_1mm, 1e-4 * both);  // a handful of silhouette pixels at most
    // Coverage differs only on silhouette pixels (ties at pixel centres).
    EXPECT_LT(only_gl + only_rc, 0.01 * both);
    EXPECT_GT(same_id, 0.999 * both);
    EXPECT_GT(normals_agree, 0.99 * same_id);
  }
}

// Golden images of the tabletop at 160x120. Regenerate with
// GCASP_UPDATE_GOLDEN=1 (writes into the source tree) after an intended change.
TEST(RendererTest, MatchesGoldenImages) {
  const Intrinsics in = SmallIntrinsics();
  const Scene scene = TabletopScene(in, TabletopView());
  Renderer renderer;
  renderer.SetScene(ToRenderObjects(scene));
  const RenderedImages r = renderer.Render(in);
  cv::Mat color_bgr, depth_0p1mm, ids_u8;
  cv::cvtColor(r.color, color_bgr, cv::COLOR_RGB2BGR);
  r.depth_m.convertTo(depth_0p1mm, CV_16U, 10000.0);
  cv::Mat ids = r.ids + 1;  // background 0
  ids.convertTo(ids_u8, CV_8U);
  const std::filesystem::path golden = GCASP_GOLDEN_DIR;
  if (const char* update = std::getenv("GCASP_UPDATE_GOLDEN"); update != nullptr && *update == '1') {
    cv::imwrite((golden / "tabletop_color.png").string(), color_bgr);
    cv::imwrite((golden / "tabletop_depth_0p1mm.png").string(), depth_0p1mm);
    cv::imwrite((golden / "tabletop_ids.png").string(), ids_u8);
    GTEST_SKIP() << "golden images written to " << golden;
  }
  const cv::Mat want_color = cv::imread((golden / "tabletop_color.png").string(), cv::IMREAD_UNCHANGED);
  const cv::Mat want_depth = cv::imread((golden / "tabletop_depth_0p1mm.png").string(), cv::IMREAD_UNCHANGED);
  const cv::Mat want_ids = cv::imread((golden / "tabletop_ids.png").string(), cv::IMREAD_UNCHANGED);
  ASSERT_FALSE(want_color.empty() || want_depth.empty() || want_ids.empty()) << "golden images missing in " << golden;
  ASSERT_EQ(want_color.size(), color_bgr.size());
  // Ids: at most 0.5 % of pixels may differ (silhouette ties between rasterisers).
  const int id_mismatch = cv::countNonZero(want_ids != ids_u8);
  EXPECT_LE(id_mismatch, 0.005 * in.width * in.height) << id_mismatch << " pixels differ in ids";
  // Colour where both agree on the id: max 24 levels, mean 1 level.
  const cv::Mat same = want_ids == ids_u8;
  cv::Mat color_diff;
  cv::absdiff(want_color, color_bgr, color_diff);
  double color_max = 0.0;
  cv::minMaxLoc(color_diff.reshape(1), nullptr, &color_max, nullptr, nullptr, cv::repeat(same, 1, 3));
  const double color_mean = cv::mean(color_diff, same)[0];
  EXPECT_LE(color_max, 24.0);
  EXPECT_LE(color_mean, 1.0);
  // Depth where both agree: max 0.5 mm, mean 0.05 mm.
  cv::Mat want_f, got_f, depth_diff;
  want_depth.convertTo(want_f, CV_32F, 1e-4);
  depth_0p1mm.convertTo(got_f, CV_32F, 1e-4);
  cv::absdiff(want_f, got_f, depth_diff);
  double depth_max = 0.0;
  cv::minMaxLoc(depth_diff, nullptr, &depth_max, nullptr, nullptr, same);
  EXPECT_LE(depth_max, 5e-4);
  EXPECT_LE(cv::mean(depth_diff, same)[0], 5e-5);
  std::printf("golden: %d id pixels differ, colour max %.0f mean %.3f, depth max %.3g mm\n", id_mismatch, color_max,
              color_mean, 1000 * depth_max);
}

}  // namespace
}  // namespace gcasp
