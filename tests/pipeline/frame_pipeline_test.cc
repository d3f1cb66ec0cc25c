// The per-frame stages: observing an instance's points, the models' checks,
// and one object through segment → estimate → mesh.
#include "gcasp/pipeline/frame_pipeline.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <cmath>
#include <filesystem>
#include <nlohmann/json.hpp>
#include <numbers>

#include "gcasp/core/file_util.h"
#include "support/scene_dataset.h"
#include "support/test_data.h"

#ifndef GCASP_SOURCE_DIR
#error "GCASP_SOURCE_DIR must be defined"
#endif

namespace gcasp {
namespace {
namespace fs = std::filesystem;
using ::testing::HasSubstr;

const fs::path kShapeModels = fs::path(GCASP_SOURCE_DIR) / "assets/models/shape";
const fs::path kSegmentation = fs::path(GCASP_SOURCE_DIR) / "assets/models/segment";

// A frame whose instance 1 covers a 20×10 block at 1 m, of which the
// exact mask keeps the left half.
FrameData BlockFrame() {
  FrameData data;
  RgbdFrame& f = data.frame;
  f.name = "block";
  f.intrinsics = {.width = 64, .height = 48, .fx = 60, .fy = 60, .cx = 32, .cy = 24};
  f.depth_m = cv::Mat(48, 64, CV_32FC1, cv::Scalar(1.0f));
  f.instance_ids = cv::Mat(48, 64, CV_32SC1, cv::Scalar(kNoInstance));
  data.imperfect_instance_ids = f.instance_ids.clone();
  data.imperfect_instance_ids(cv::Rect(10, 10, 20, 10)).setTo(1);
  f.instance_ids(cv::Rect(10, 10, 10, 10)).setTo(1);
  f.instances = {{1, Category::kCan, ""}};
  return data;
}

TEST(ObserveInstance, TakesTheImperfectMaskAndFlagsTheExactOne) {
  const FrameData data = BlockFrame();
  const ObservedPoints all = ObserveInstance(data, 1, {.max_points_per_object = 0}, 0);
  ASSERT_EQ(all.points_in_camera.cols(), 200);
  int on = 0;
  for (char c : all.on_object) on += c;
  EXPECT_EQ(on, 100);
  EXPECT_NEAR(all.points_in_camera.row(2).mean(), 1.0, 1e-6);

  const ObservedPoints exact = ObserveInstance(data, 1, {.use_imperfect_masks = false, .max_points_per_object = 0}, 0);
  EXPECT_EQ(exact.points_in_camera.cols(), 100);

  // A draw of 50: deterministic for the seed, another seed another draw.
  const ObservedPoints a = ObserveInstance(data, 1, {.max_points_per_object = 50}, 7);
  const ObservedPoints b = ObserveInstance(data, 1, {.max_points_per_object = 50}, 7);
  const ObservedPoints c = ObserveInstance(data, 1, {.max_points_per_object = 50}, 8);
  ASSERT_EQ(a.points_in_camera.cols(), 50);
  EXPECT_EQ(a.points_in_camera, b.points_in_camera);
  EXPECT_NE(a.points_in_camera, c.points_in_camera);
  EXPECT_NE(ObservationSeed(0, "block", 1), ObservationSeed(0, "block", 2));
}

TEST(EstimateObservedObject, TooFewPointsIsANoAnswerWithTheReason) {
  FrameData data = BlockFrame();
  data.frame.depth_m.setTo(0.0f);
  data.frame.depth_m(cv::Rect(10, 10, 2, 2)).setTo(1.0f);
  PipelineModels models(kShapeModels, kSegmentation);
  const ObservedPoints points = ObserveInstance(data, 1, {}, 0);
  const ObjectReconstruction r = EstimateObservedObject(data.frame.instances[0], points, models, {});
  EXPECT_FALSE(r.estimate);
  EXPECT_EQ(r.num_points, 4);
  EXPECT_THAT(r.reason, HasSubstr("4 observed points"));
}

TEST(ReconstructFrameObjects, EstimatesEveryInstanceOfASyntheticFrame) {
  const fs::path dir = testing::MakeTempDir("frame_pipeline_data");
  testing::WriteSmallSceneDataset(dir, {.frames = 1, .seed = 11});
  const auto dataset = OpenDataset(dir);
  const FrameData data = dataset->ReadFrame(0);
  PipelineModels models(kShapeModels, kSegmentation);
  const FrameReconstruction r = ReconstructFrameObjects(data, models, {});
  ASSERT_EQ(r.objects.size(), data.frame.instances.size());
  ASSERT_FALSE(r.objects.empty());
  for (const ObjectReconstruction& o : r.objects) {
    ASSERT_TRUE(o.estimate) << o.reason;
    EXPECT_GT(o.segment_ms, 0.0);
    EXPECT_FALSE(o.estimate->mesh.Empty());
    // Network labels: the box centre within the object's own size of the
    // ground truth, so the frames compose (a wrong frame or unit is off by
    // far more). How often the network gets an object right is measured on
    // the held-out set (README); two objects cannot say it (this frame's
    // laptop is turned front to back by networks that do well there).
    for (const ObjectPose& gt : data.ground_truth) {
      if (gt.instance_id != o.instance.instance_id) continue;
      const double error = (o.estimate->camera_from_object.translation - gt.camera_from_object.translation).norm();
      EXPECT_LT(error, gt.camera_from_object.scale) << Name(o.instance.category);
      RecordProperty(std::string(Name(o.instance.category)) + "_" + std::to_string(gt.instance_id) + "_cm",
                     std::to_string(100 * error));
      RecordProperty(std::string(Name(o.instance.category)) + "_" + std::to_string(gt.instance_id) + "_size_cm",
                     std::to_string(100 * gt.camera_from_object.scale));
    }
  }
  EXPECT_THAT(models.WeightsKey(), HasSubstr("segment:"));
}

TEST(ReconstructFrameObjects, JointRefinementDecodesTheRefinedShape) {
  const fs::path dir = testing::MakeTempDir("frame_pipeline_joint");
  testing::WriteSmallSceneDataset(dir, {.frames = 1, .seed = 11});
  const FrameData data = OpenDataset(dir)->ReadFrame(0);
  PipelineModels models(kShapeModels, kSegmentation);
  FramePipelineOptions options;
  options.refine = RefineMode::kNone;
  const FrameReconstruction plain = ReconstructFrameObjects(data, models, options);
  options.refine = RefineMode::kJoint;
  const FrameReconstruction joint = ReconstructFrameObjects(data, models, options);
  ASSERT_EQ(joint.objects.size(), plain.objects.size());
  size_t resting = 0;
  for (size_t i = 0; i < joint.objects.size(); ++i) {
    const ObjectReconstruction& o = joint.objects[i];
    ASSERT_TRUE(o.estimate) << o.reason;
    ASSERT_TRUE(o.refine);
    EXPECT_LT(o.refine->final_cost, o.refine->initial_cost);
    EXPECT_GT(o.refine->latent_change, 0.0);
    EXPECT_GT(o.refine_ms, 0.0);
    // Every object stands on the synthetic table: its plane is found (to
    // within the sensor's noise) and the refined shape rests on it, unless
    // the estimate is tilted on it (then there is no contact term).
    ASSERT_TRUE(o.support_plane) << o.support_plane_reason;
    EXPECT_LT(o.support_plane->inlier_rmse_m, 0.003);
    if (!std::isnan(o.refine->final_support_gap_m)) {
      ++resting;
      EXPECT_LT(std::abs(o.refine->final_support_gap_m), 0.005);
    }
    // The same estimate before the refinement (same draw, same labels),
    // and the mesh and box are those of the refined z.
    ASSERT_TRUE(plain.objects[i].estimate) << plain.objects[i].reason;
    const ObjectEstimate& before = *plain.objects[i].estimate;
    EXPECT_NE(o.estimate->z, before.z);
    ASSERT_FALSE(o.estimate->mesh.Empty());
    EXPECT_TRUE(o.estimate->size.isApprox(o.estimate->mesh.Bounds().sizes()));
    EXPECT_TRUE(o.estimate->mesh.vertices.cols() != before.mesh.vertices.cols() ||
                o.estimate->mesh.vertices != before.mesh.vertices);
  }
  EXPECT_GE(resting + 1, joint.objects.size()) << "more than one object without its contact";
  EXPECT_EQ(ParseRefineMode("joint"), RefineMode::kJoint);
  EXPECT_STREQ(Name(ParseRefineMode("joint")), "joint");
  EXPECT_THROW(ParseRefineMode("shape"), std::invalid_argument);
}

TEST(ReconstructFrameObjects, AGravityNetworkTakesEachObjectsSupportPlaneAsUp) {
  const fs::path dir = testing::MakeTempDir("frame_pipeline_gravity");
  testing::WriteSmallSceneDataset(dir / "data", {.frames = 1, .seed = 11});
  const FrameData data = OpenDataset(dir / "data")->ReadFrame(0);
  // The bundled network's weights read as a view and as a gravity
  // network's (the same tensors): the second's input is the cloud turned by
  // the plane's normal.
  for (const std::string axes : {"view", "gravity"}) {
    fs::copy(kSegmentation, dir / axes, fs::copy_options::recursive);
    nlohmann::json manifest = nlohmann::json::parse(ReadTextFile(dir / axes / "manifest.json"));
    manifest["architecture"]["axes"] = axes;
    WriteTextAtomically(dir / axes / "manifest.json", manifest.dump(1));
  }
  FramePipelineOptions options;
  options.refine = RefineMode::kNone;
  PipelineModels view_models(kShapeModels, dir / "view"), gravity_models(kShapeModels, dir / "gravity");
  const FrameReconstruction view = ReconstructFrameObjects(data, view_models, options);
  const FrameReconstruction gravity = ReconstructFrameObjects(data, gravity_models, options);
  ASSERT_EQ(gravity.objects.size(), view.objects.size());
  ASSERT_FALSE(view.objects.empty());
  for (size_t i = 0; i < view.objects.size(); ++i) {
    ASSERT_TRUE(view.objects[i].estimate) << view.objects[i].reason;
    EXPECT_FALSE(view.objects[i].support_plane) << "a view network without refinement looks for no plane";
    ASSERT_TRUE(gravity.objects[i].support_plane) << gravity.objects[i].support_plane_reason;
    EXPECT_LT(gravity.objects[i].support_plane->inlier_rmse_m, 0.003);
    // Other input, other labels: another shape, or (weights trained for
    // the view axes) none.
    EXPECT_TRUE(!gravity.objects[i].estimate || gravity.objects[i].estimate->z != view.objects[i].estimate->z);
  }
}

TEST(PoseStarts, SetTheEstimateUprightAndTurnItAboutItsUp) {
  // An estimate tilted by 20 degrees about the camera's x off a table whose
  // normal is the camera's -y.
  SupportPlane plane;
  plane.normal_in_camera = -Eigen::Vector3d::UnitY();
  plane.offset_m = 0.5;
  const Eigen::Quaterniond upright_rotation(Eigen::AngleAxisd(std::numbers::pi, Eigen::Vector3d::UnitX()));
  const Sim3d estimate(0.2, Eigen::Quaterniond(Eigen::AngleAxisd(0.349, Eigen::Vector3d::UnitX())) * upright_rotation,
                       Eigen::Vector3d(0.1, 0.0, 0.8));
  PoseStartOptions options;
  EXPECT_EQ(PoseStarts(estimate, Category::kMug, &plane, options).size(), 1u) << "none asked for";
  options.upright = options.half_turn = true;
  const auto starts = PoseStarts(estimate, Category::kMug, &plane, options);
  ASSERT_EQ(starts.size(), 4u);
  for (int i = 0; i < 4; ++i) {
    EXPECT_EQ(starts[i].first, i);
    EXPECT_EQ(starts[i].second.scale, estimate.scale);
    EXPECT_EQ(starts[i].second.translation, estimate.translation);
  }
  const Eigen::Vector3d y = Eigen::Vector3d::UnitY(), x = Eigen::Vector3d::UnitX();
  EXPECT_LT((starts[2].second.rotation * y - plane.normal_in_camera).norm(), 1e-9);
  EXPECT_LT((starts[3].second.rotation * y - plane.normal_in_camera).norm(), 1e-9);
  EXPECT_LT((starts[1].second.rotation * y - estimate.rotation * y).norm(), 1e-9);
  EXPECT_LT((starts[1].second.rotation * x + estimate.rotation * x).norm(), 1e-9);
  // A bowl has no front to turn; without a plane or beyond max_tilt_deg
  // there is no upright start.
  EXPECT_EQ(PoseStarts(estimate, Category::kBowl, &plane, options).size(), 2u);
  EXPECT_EQ(PoseStarts(estimate, Category::kBowl, nullptr, options).size(), 1u);
  // Laid on its side: the estimate turned by 90 degrees about its x and z,
  // its y then normal to the estimate's; with the half turns, eight more
  // starts for a mug.
  options.upright = false;
  options.lying = true;
  const auto lying = PoseStarts(estimate, Category::kBowl, &plane, options);
  ASSERT_EQ(lying.size(), 5u);
  for (size_t i = 1; i < lying.size(); ++i) {
    EXPECT_EQ(lying[i].first, static_cast<int>(2 + 2 * i));
    EXPECT_NEAR((lying[i].second.rotation * y).dot(estimate.rotation * y), 0.0, 1e-9);
  }
  EXPECT_EQ(PoseStarts(estimate, Category::kMug, &plane, options).size(), 10u);
  options.lying = false;
  options.upright = true;
  options.max_tilt_deg = 15.0;
  EXPECT_EQ(PoseStarts(estimate, Category::kBowl, &plane, options).size(), 1u);
  options.min_tilt_deg = 20.0;
  EXPECT_THROW(options.Check(), std::invalid_argument);
}

TEST(PipelineModels, RefusesANetworkMadeForOtherShapeModels) {
  const fs::path dir = testing::MakeTempDir("frame_pipeline_network");
  fs::copy(kSegmentation, dir, fs::copy_options::recursive);
  nlohmann::json manifest = nlohmann::json::parse(ReadTextFile(dir / "manifest.json"));
  manifest["shape_models_sha256"]["mug"] = std::string(64, '0');
  WriteTextAtomically(dir / "manifest.json", manifest.dump(1));
  PipelineModels models(kShapeModels, dir);
  models.Shape(Category::kBowl);
  EXPECT_NO_THROW(models.Segmentation());
  EXPECT_THROW(
      {
        try {
          models.Shape(Category::kMug);
        } catch (const std::runtime_error& e) {
          EXPECT_THAT(e.what(), HasSubstr("trained for another mug shape model"));
          throw;
        }
      },
      std::runtime_error);
}

}  // namespace
}  // namespace gcasp
