#include "gcasp/qa/render_qa.h"

#include <cmath>
#include <fstream>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>
#include <opencv2/core.hpp>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include "gcasp/core/backproject.h"
#include "gcasp/core/file_util.h"
#include "gcasp/geometry/similarity.h"
#include "gcasp/io/nocs_dataset.h"
#include "render/tabletop_meshes.h"
#include "support/test_data.h"

namespace gcasp {
namespace {

namespace fs = std::filesystem;
using testing::MakeTempDir;

// --- depth agreement ------------------------------------------------------

TEST(DepthAgreementTest, CountsOverTheMask) {
  // 1 x 6 pixels: mask on 0..4; pixel 4 has no observed depth; the render
  // shows the object on 1..5 (pixel 0 missed, 5 outside the mask).
  cv::Mat rendered = (cv::Mat_<float>(1, 6) << 0.0f, 1.0f, 1.0f, 1.0f, 1.0f, 1.0f);
  cv::Mat ids = (cv::Mat_<int32_t>(1, 6) << -1, 3, 3, 3, 3, 3);
  cv::Mat observed = (cv::Mat_<float>(1, 6) << 1.0f, 1.005f, 1.015f, 1.04f, 0.0f, 1.0f);
  cv::Mat mask = (cv::Mat_<uint8_t>(1, 6) << 255, 255, 255, 255, 255, 0);
  const DepthAgreement a = CountDepthAgreement(rendered, ids, 3, observed, mask).Finish(7, Category::kMug);
  EXPECT_EQ(a.instance_id, 7);
  EXPECT_EQ(a.num_mask_pixels, 5);
  EXPECT_EQ(a.num_valid_mask_pixels, 4);
  EXPECT_EQ(a.num_rendered_pixels, 5);
  EXPECT_EQ(a.num_compared_pixels, 3);
  EXPECT_NEAR(*a.depth_mae_m, (0.005 + 0.015 + 0.04) / 3, 1e-6);
  EXPECT_NEAR(*a.within_1cm, 1.0 / 4, 1e-12);
  EXPECT_NEAR(*a.within_2cm, 2.0 / 4, 1e-12);
  EXPECT_NEAR(*a.within_5cm, 3.0 / 4, 1e-12);
  EXPECT_NEAR(*a.silhouette_iou, 4.0 / 6, 1e-12);
  // Another id sees nothing.
  const DepthAgreement none = CountDepthAgreement(rendered, ids, 1, observed, mask).Finish(1, Category::kMug);
  EXPECT_FALSE(none.depth_mae_m);
  EXPECT_EQ(*none.within_1cm, 0.0);
  EXPECT_EQ(*none.silhouette_iou, 0.0);
  EXPECT_THROW(CountDepthAgreement(rendered, ids, 3, observed, cv::Mat(2, 6, CV_8UC1)), std::invalid_argument);
}

TEST(DepthResidualImageTest, ColoursEachClassAndAddsALegend) {
  cv::Mat rendered = (cv::Mat_<float>(1, 5) << 1.0f, 1.0f, 1.05f, 1.0f, 0.0f);
  cv::Mat observed = (cv::Mat_<float>(1, 5) << 1.0f, 1.05f, 1.0f, 0.0f, 1.0f);
  ResidualMapOptions options;
  options.legend_height = 0;
  const cv::Mat image = DepthResidualImage(rendered, observed, options);
  ASSERT_EQ(image.type(), CV_8UC3);
  EXPECT_EQ(image.at<cv::Vec3b>(0, 0), cv::Vec3b(247, 247, 247));  // 0: white
  EXPECT_EQ(image.at<cv::Vec3b>(0, 1), cv::Vec3b(33, 102, 172));   // -5 cm: blue (render in front)
  EXPECT_EQ(image.at<cv::Vec3b>(0, 2), cv::Vec3b(178, 24, 43));    // +5 cm: red
  EXPECT_EQ(image.at<cv::Vec3b>(0, 3), cv::Vec3b(230, 0, 230));    // no observed depth: magenta
  const cv::Vec3b grey = image.at<cv::Vec3b>(0, 4);                // not rendered: grey
  EXPECT_EQ(grey[0], grey[1]);
  EXPECT_GT(grey[0], 0);
  ResidualMapOptions with_legend;
  cv::Mat big_r(120, 160, CV_32FC1, cv::Scalar(1.0f)), big_o(120, 160, CV_32FC1, cv::Scalar(1.01f));
  EXPECT_EQ(DepthResidualImage(big_r, big_o, with_legend).rows, 120 + with_legend.legend_height);
  with_legend.range_m = 0.0;
  EXPECT_THROW(DepthResidualImage(big_r, big_o, with_legend), std::invalid_argument);
}

TEST(OverlayTest, SegmentsAreClippedAtTheNearPlane) {
  const Intrinsics in = testing::SmallIntrinsics();
  Eigen::Vector2d a, b;
  EXPECT_FALSE(ProjectSegment(in, {0, 0, -1}, {0.1, 0, -0.5}, 0.01, &a, &b));
  ASSERT_TRUE(ProjectSegment(in, {0, 0, 1}, {0, 0.2, -1}, 0.5, &a, &b));
  EXPECT_TRUE(a.isApprox(Eigen::Vector2d(79.5, 59.5)));
  EXPECT_NEAR(b.y(), 59.5 + 150.0 * 0.05 / 0.5, 1e-9);  // clipped at z = 0.5, y = 0.05
}

// --- a frame with a known answer: the SDF tabletop -------------------------

struct TabletopFrame {
  FrameData data;
  Scene scene;
};

TabletopFrame MakeTabletopFrame() {
  const Intrinsics in = testing::SmallIntrinsics();
  const Sim3d view = testing::TabletopView();
  TabletopFrame t;
  t.scene = testing::TabletopScene(in, view, 0.002);
  const testing::RenderedFrame observed = testing::ExampleTabletopMeshes(0.002).sdf.Render(in, view);
  RgbdFrame& f = t.data.frame;
  f.name = "tabletop/0000";
  f.intrinsics = in;
  f.color = observed.color;
  f.depth_m = observed.depth_m;
  f.instance_ids = observed.instance_ids;
  for (const SceneObject& o : t.scene.objects) {
    f.instances.push_back({o.pose.instance_id, o.pose.category, o.pose.model});
    t.data.ground_truth.push_back(o.pose);
  }
  f.Check();
  return t;
}

nlohmann::json ReadJson(const fs::path& path) { return nlohmann::json::parse(ReadTextFile(path)); }

TEST(RenderFrameTest, GroundTruthMeshesExplainTheObservation) {
  const TabletopFrame t = MakeTabletopFrame();
  RenderQaOptions options;
  options.output_dir = MakeTempDir("render_frame");
  Renderer renderer;
  const FrameRenderResult result = RenderFrame(t.data, t.scene, renderer, options);
  ASSERT_TRUE(result.ok);
  ASSERT_EQ(result.objects.size(), 4u);
  for (const ObjectRenderResult& o : result.objects) {
    SCOPED_TRACE(o.name);
    // Meshed at 2 mm: depth within about a millimetre of the exact surface.
    EXPECT_LT(*o.agreement.depth_mae_m, 1.5e-3);
    EXPECT_GT(*o.agreement.within_1cm, 0.95);
    EXPECT_GT(*o.agreement.silhouette_iou, 0.85);
  }
  EXPECT_GT(*result.frame.within_2cm, 0.97);
  EXPECT_GT(*result.frame.silhouette_iou, 0.9);
  const fs::path dir = options.output_dir / "tabletop/0000";
  for (const char* file : {"scene.glb", "scene.ply", "objects/1_can.ply", "objects/4_mug.ply", "overlay.png",
                           "depth_residual.png", "result.json"}) {
    EXPECT_TRUE(fs::exists(dir / file)) << file;
  }
  const cv::Mat overlay = cv::imread((dir / "overlay.png").string());
  EXPECT_EQ(overlay.cols, 160);
  EXPECT_EQ(overlay.rows, 120);
  EXPECT_EQ(cv::imread((dir / "depth_residual.png").string()).rows, 120 + options.residual.legend_height);
  // result.json with the keys, per object and under "frame".
  const nlohmann::json j = ReadJson(dir / "result.json");
  ASSERT_EQ(j["objects"].size(), 4u);
  for (const nlohmann::json& o : j["objects"]) {
    for (const char* key :
         {"instance_id", "category", "depth_mae_m", "within_1cm", "within_2cm", "within_5cm", "silhouette_iou"}) {
      EXPECT_TRUE(o.contains(key)) << key;
    }
  }
  EXPECT_EQ(j["objects"][3]["category"], "mug");
  EXPECT_EQ(j["objects"][3]["instance_id"], 4);
  for (const char* key : {"depth_mae_m", "within_1cm", "within_2cm", "within_5cm", "silhouette_iou"}) {
    EXPECT_TRUE(j["frame"][key].is_number()) << key;
  }
}

TEST(RenderFrameTest, AWrongPoseShowsInTheNumbers) {
  TabletopFrame t = MakeTabletopFrame();
  // Push the can 3 cm away from the camera.
  t.scene.objects[0].pose.camera_from_object.translation +=
      0.03 * t.scene.objects[0].pose.camera_from_object.translation.normalized();
  RenderQaOptions options;
  options.output_dir = MakeTempDir("render_frame_wrong");
  options.write_glb = options.write_ply = options.write_images = false;
  Renderer renderer;
  const FrameRenderResult result = RenderFrame(t.data, t.scene, renderer, options);
  const DepthAgreement& can = result.objects[0].agreement;
  EXPECT_GT(*can.depth_mae_m, 0.02);
  EXPECT_LT(*can.within_2cm, 0.2);
  EXPECT_GT(*can.within_5cm, 0.5);
  EXPECT_LT(*can.silhouette_iou, 0.9);
  EXPECT_LT(*result.objects[1].agreement.depth_mae_m, 1.5e-3);  // the others unchanged
  EXPECT_FALSE(fs::exists(options.output_dir / "tabletop/0000/overlay.png"));
  EXPECT_TRUE(fs::exists(options.output_dir / "tabletop/0000/result.json"));
}

TEST(PredictedSceneTest, BoxesFindTheirInstancesByCategoryAndPosition) {
  const TabletopFrame t = MakeTabletopFrame();
  // The ground truth as predictions, in reverse order, and one extra can
  // that has no instance left.
  EvalFrame predictions;
  for (auto it = t.scene.objects.rbegin(); it != t.scene.objects.rend(); ++it) {
    predictions.pred_categories.push_back(it->pose.category);
    predictions.pred_camera_from_object.push_back(it->pose.camera_from_object.ToMatrix());
    predictions.pred_sizes.push_back(it->pose.nocs_size);
    predictions.pred_scores.push_back(0.5);
  }
  predictions.pred_categories.push_back(Category::kCan);
  predictions.pred_camera_from_object.push_back(t.scene.objects[0].pose.camera_from_object.ToMatrix());
  predictions.pred_sizes.push_back(t.scene.objects[0].pose.nocs_size);
  predictions.pred_scores.push_back(0.1);
  std::vector<std::string> problems;
  const Scene scene = PredictedScene(t.data, predictions, &problems);
  ASSERT_EQ(scene.objects.size(), 5u);
  for (size_t k = 0; k < 4; ++k) {
    EXPECT_EQ(scene.objects[k].pose.instance_id, t.scene.objects[3 - k].pose.instance_id) << k;
    EXPECT_EQ(scene.objects[k].mesh_source, "box");
  }
  EXPECT_EQ(scene.objects[4].pose.instance_id, kNoInstance);
  ASSERT_EQ(problems.size(), 1u);
  EXPECT_NE(problems[0].find("prediction 4 (can)"), std::string::npos) << problems[0];
}

TEST(RenderQaOptionsTest, CheckNamesTheField) {
  RenderQaOptions options;
  EXPECT_NO_THROW(options.Check());
  options.objects = "";
  try {
    options.Check();
    FAIL();
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("objects"), std::string::npos);
  }
  options = RenderQaOptions();
  options.max_frames = -1;
  EXPECT_THROW(options.Check(), std::invalid_argument);
  options = RenderQaOptions();
  options.render.near_m = -1;
  EXPECT_THROW(options.Check(), std::invalid_argument);
}

// --- real NOCS data ---------------------------------------------------------

TEST(RenderDatasetTest, NocsCameraFrameWithShapeNetMeshes) {
  GCASP_REQUIRE_SHARED(root, "data/nocs");
  RenderQaOptions options;
  options.output_dir = MakeTempDir("render_nocs");
  const RenderQaSummary summary = RenderDataset(*OpenDataset(root), root, options);
  EXPECT_EQ(summary.num_failed_frames, 0);
  const FrameRenderResult* frame = nullptr;
  for (const FrameRenderResult& f : summary.frames) {
    if (f.name == "CAMERA/val/00000/0000") frame = &f;
  }
  ASSERT_NE(frame, nullptr);
  ASSERT_EQ(frame->objects.size(), 2u);
  for (const ObjectRenderResult& o : frame->objects) {
    SCOPED_TRACE(o.name);
    EXPECT_NE(o.mesh_source.find("obj_models/val/03642806"), std::string::npos);
    EXPECT_LT(*o.agreement.depth_mae_m, 2e-3);
    EXPECT_GT(*o.agreement.within_1cm, 0.98);
    EXPECT_GT(*o.agreement.silhouette_iou, 0.97);
  }
  EXPECT_TRUE(frame->problems.empty()) << frame->problems[0];
  const fs::path dir = options.output_dir / "CAMERA/val/00000/0000";
  for (const char* file : {"scene.glb", "scene.ply", "objects/1_laptop.ply", "objects/2_laptop.ply", "overlay.png",
                           "depth_residual.png", "result.json"}) {
    EXPECT_TRUE(fs::exists(dir / file)) << file;
  }
  const nlohmann::json summary_json = ReadJson(options.output_dir / "summary.json");
  EXPECT_EQ(summary_json["frames"].size(), summary.frames.size());
}

// REAL275 scans are metric: once normalised (box centre, box diagonal) and
// placed by the pose that maps the frame's NOCS coordinates onto its depth,
// they must cover the instance and agree with its depth.
TEST(RenderDatasetTest, RealScansNormaliseIntoTheNocsFrame) {
  GCASP_REQUIRE_SHARED(root, "data/nocs/Real/train/scene_1/0000_meta.txt");
  const fs::path nocs = root.parent_path().parent_path().parent_path().parent_path();
  const NocsDataset dataset(nocs);
  const FrameData data = dataset.ReadFrame("Real/train/scene_1/0000");
  ASSERT_FALSE(data.nocs_coord.empty());
  ObjectModelCache models;
  Renderer renderer;
  std::vector<RenderObject> scene_objects;
  std::vector<ObjectPose> poses;
  int checked = 0;
  for (const InstanceAnnotation& instance : data.frame.instances) {
    SCOPED_TRACE(instance.model);
    const BackprojectedPoints points = BackprojectInstance(data.frame, instance.instance_id);
    Eigen::Matrix3Xd source(3, points.pixels.size()), target(3, points.pixels.size());
    int n = 0;
    for (size_t i = 0; i < points.pixels.size(); ++i) {
      const cv::Vec3f c = data.nocs_coord.at<cv::Vec3f>(points.pixels[i].y(), points.pixels[i].x());
      if (c[0] == 0.0f && c[1] == 0.0f && c[2] == 0.0f) continue;
      source.col(n) = ObjectFromNocsColor(Eigen::Vector3d(c[0], c[1], c[2]));
      target.col(n++) = points.points_in_camera.col(i);
    }
    ASSERT_GT(n, 100);
    RansacSim3Options ransac;
    ransac.inlier_threshold = 0.01;
    const auto fit = EstimateSim3Ransac(source.leftCols(n), target.leftCols(n), ransac);
    ASSERT_TRUE(fit);
    ObjectPose pose;
    pose.instance_id = instance.instance_id;
    pose.category = instance.category;
    pose.model = instance.model;
    pose.camera_from_object = fit->target_from_source;
    const auto path = FindObjectModel(nocs, data.frame.name, pose);
    ASSERT_TRUE(path);
    const ObjectModel& model = models.Load(*path);
    // The scale that maps NOCS coordinates onto the depth is the scan's diagonal.
    EXPECT_NEAR(fit->target_from_source.scale, model.normalization.box_diagonal,
                0.05 * model.normalization.box_diagonal);
    renderer.SetScene({{model.mesh_in_object, pose.camera_from_object, 0, Eigen::Vector3d::Ones()}});
    const RenderedImages r = renderer.Render(data.frame.intrinsics);
    const DepthAgreement a =
        CountDepthAgreement(r.depth_m, r.ids, 0, data.frame.depth_m, data.frame.InstanceMask(instance.instance_id))
            .Finish(instance.instance_id, instance.category);
    std::printf("%s: scale %.4f vs diagonal %.4f, depth MAE %.2f mm, within 1 cm %.3f, IoU %.3f\n",
                instance.model.c_str(), fit->target_from_source.scale, model.normalization.box_diagonal,
                1000 * *a.depth_mae_m, *a.within_1cm, *a.silhouette_iou);
    // Sensor depth: mixed pixels on the mask border make the mean large.
    EXPECT_LT(*a.depth_mae_m, 0.04);
    EXPECT_GT(*a.within_2cm, 0.85);
    EXPECT_GT(*a.silhouette_iou, 0.9);
    scene_objects.push_back({model.mesh_in_object, pose.camera_from_object, static_cast<int>(poses.size()),
                             CategoryColor01(pose.category)});
    pose.nocs_size = model.normalization.nocs_size;
    poses.push_back(pose);
    ++checked;
  }
  EXPECT_EQ(checked, 5);
  // The overlay, for looking at.
  renderer.SetScene(scene_objects);
  const fs::path overlay = MakeTempDir("real_overlay") / "overlay.png";
  cv::Mat bgr;
  cv::cvtColor(RenderOverlay(data.frame.color, renderer.Render(data.frame.intrinsics), poses, data.frame.intrinsics),
               bgr, cv::COLOR_RGB2BGR);
  WriteImageAtomically(overlay, bgr);
  std::printf("overlay of the fitted REAL scans: %s\n", overlay.c_str());
}

}  // namespace
}  // namespace gcasp
