#include "gcasp/motion/camera_motion.h"

#include <gtest/gtest.h>

#include <numbers>

#include "gcasp/synth/scene_generator.h"

namespace gcasp {
namespace {

const ShapePool& Pool() {
  static const ShapePool pool = [] {
    ShapeMeshOptions mesh;
    mesh.resolution = 64;
    return ShapePool::Generate(2, 500, mesh);
  }();
  return pool;
}

double AngleDeg(const Sim3d& a, const Sim3d& b) {
  return a.rotation.angularDistance(b.rotation) * 180.0 / std::numbers::pi;
}

// A synthetic sequence with the sensor's noise: every frame placed, within
// 1 cm and 1 degree of where it stood relative to the first frame.
TEST(EstimateCameraPath, FollowsASyntheticSequence) {
  SceneOptions options;
  options.arc.step_deg = 8.0;
  std::vector<SyntheticFrame> frames;
  for (int k = 0; k < 5; ++k) frames.push_back(GenerateSequenceFrame(Pool(), options, 3, 1, k, NocsRealIntrinsics()));
  std::vector<const RgbdFrame*> inputs;
  for (SyntheticFrame& f : frames) {
    f.frame.name = "frame" + std::to_string(inputs.size());
    inputs.push_back(&f.frame);
  }
  const CameraPath path = EstimateCameraPath(inputs);
  ASSERT_EQ(path.world_from_camera.size(), frames.size());
  EXPECT_TRUE(path.problems.empty()) << path.problems.front();
  const Sim3d first_from_world = frames[0].camera_from_world;
  for (size_t k = 0; k < frames.size(); ++k) {
    ASSERT_TRUE(path.world_from_camera[k].has_value()) << k;
    const Sim3d truth = first_from_world * frames[k].camera_from_world.Inverse();
    EXPECT_LT((path.world_from_camera[k]->translation - truth.translation).norm(), 0.01) << k;
    EXPECT_LT(AngleDeg(*path.world_from_camera[k], truth), 1.0) << k;
  }
  // The frames do move: the last is well away from the first.
  EXPECT_GT(AngleDeg(*path.world_from_camera.back(), Sim3d()), 15.0);
}

// A frame without depth cannot be placed: said, and the next frame is
// measured from the last one placed.
TEST(EstimateCameraPath, AFrameWithoutDepthIsLeftUnplaced) {
  SceneOptions options;
  std::vector<SyntheticFrame> frames;
  for (int k = 0; k < 3; ++k) frames.push_back(GenerateSequenceFrame(Pool(), options, 4, 0, k, NocsRealIntrinsics()));
  frames[1].frame.depth_m.setTo(0.0f);
  std::vector<const RgbdFrame*> inputs;
  for (SyntheticFrame& f : frames) {
    f.frame.name = "frame" + std::to_string(inputs.size());
    inputs.push_back(&f.frame);
  }
  const CameraPath path = EstimateCameraPath(inputs);
  EXPECT_FALSE(path.world_from_camera[1].has_value());
  ASSERT_EQ(path.problems.size(), 1u);
  EXPECT_NE(path.problems[0].find("frame1: not placed from frame0"), std::string::npos) << path.problems[0];
  ASSERT_TRUE(path.world_from_camera[2].has_value());
  const Sim3d truth = frames[0].camera_from_world * frames[2].camera_from_world.Inverse();
  EXPECT_LT((path.world_from_camera[2]->translation - truth.translation).norm(), 0.01);
}

TEST(EstimateCameraStep, RefusesFramesWithoutColourAndBadOptions) {
  SyntheticFrame f = GenerateSequenceFrame(Pool(), SceneOptions(), 5, 0, 0, NocsRealIntrinsics());
  RgbdFrame grey = f.frame;
  grey.color = cv::Mat();
  EXPECT_THROW(EstimateCameraStep(f.frame, grey, {}, std::nullopt, nullptr), std::invalid_argument);
  CameraMotionOptions options;
  options.icp_iterations = 0;
  EXPECT_THROW(options.Check(), std::invalid_argument);
}

}  // namespace
}  // namespace gcasp
