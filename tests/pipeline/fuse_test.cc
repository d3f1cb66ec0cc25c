// Fusion of a capture's frames (pipeline/fuse.h) on the bundled example
// capture: three views of one tabletop with their camera poses.
#include "gcasp/pipeline/fuse.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <map>
#include <nlohmann/json.hpp>

#include "gcasp/eval/eval_input.h"
#include "gcasp/pipeline/reconstruct_report.h"
#include "reconstruct_test_support.h"
#include "support/sdf_scene.h"
#include "support/test_data.h"

#ifndef GCASP_SOURCE_DIR
#error "GCASP_SOURCE_DIR must be defined"
#endif

namespace gcasp {
namespace {
namespace fs = std::filesystem;
using nlohmann::json;
using ::testing::HasSubstr;
using testing::ReadJson;

fs::path Example() { return fs::path(GCASP_SOURCE_DIR) / "assets/examples/tabletop"; }

ReconstructOptions FastOptions(const fs::path& out) {
  ReconstructOptions o = testing::BundledModelsOptions(out);
  o.instances = InstanceSource::kGiven;
  o.pipeline.observe.max_points_per_object = 1000;
  o.render.write_ply = false;
  return o;
}

// The example's objects' horizontal places on the table (the world's
// x, z), by category.
std::map<Category, Eigen::Vector2d> TruePlaces() {
  std::map<Category, Eigen::Vector2d> places;
  const testing::SdfScene scene = testing::ExampleTabletop();
  for (const testing::SceneObject& o : scene.objects()) {
    places[o.category] = Eigen::Vector2d(o.world_from_object.translation.x(), o.world_from_object.translation.z());
  }
  return places;
}

Eigen::Vector2d Horizontal(const Eigen::Matrix4d& world_from_object) {
  return Eigen::Vector2d(world_from_object(0, 3), world_from_object(2, 3));
}

// The three frames' objects become one object each, seen in all three
// frames, where the table has it (within 1 cm on the table: the box centre
// of a mug lies off its body's axis by the handle's share), and the files
// say so: scene.json, scene.glb with the three cameras, every frame
// rendered from the fused scene, the fused predictions per frame.
TEST(FuseCaptures, TheExampleBecomesOneObjectPerInstance) {
  const fs::path out = testing::MakeTempDir("fuse_example");
  const FuseRunSummary run = FuseCaptures(*OpenDataset(Example()), FastOptions(out), FuseOptions());
  EXPECT_EQ(run.num_scenes, 1);
  EXPECT_EQ(run.num_failed, 0);
  EXPECT_EQ(run.num_frames, 3);
  EXPECT_EQ(run.num_objects, 4);
  const json scene = ReadJson(out / "fused/scene.json");
  ASSERT_EQ(scene.at("objects").size(), 4u);
  ASSERT_EQ(scene.at("frames").size(), 3u);
  const std::map<Category, Eigen::Vector2d> truth = TruePlaces();
  for (const json& o : scene["objects"]) {
    const Category category = ParseCategory(o.at("category").get<std::string>());
    EXPECT_EQ(o.at("views").size(), 3u) << o.at("category");
    for (const json& v : o["views"]) EXPECT_TRUE(v.at("used").get<bool>()) << v.dump();
    Eigen::Matrix4d m;
    for (int r = 0; r < 4; ++r)
      for (int c = 0; c < 4; ++c) m(r, c) = o.at("world_from_object")[r][c].get<double>();
    const double off = (Horizontal(m) - truth.at(category)).norm();
    EXPECT_LT(off, category == Category::kMug ? 0.02 : 0.01) << o.at("category");
    EXPECT_FALSE(o.at("latent").empty());
  }
  for (const json& f : scene["frames"]) {
    EXPECT_GT(f.at("agreement").at("within_2cm").get<double>(), 0.8) << f.at("name");
  }
  EXPECT_TRUE(fs::exists(out / "fused/scene.glb"));
  for (const char* frame : {"0000", "0001", "0002"}) {
    EXPECT_TRUE(fs::exists(out / "fused" / frame / "overlay.png")) << frame;
    EXPECT_TRUE(fs::exists(out / "fused" / frame / "result.json")) << frame;
  }
  const std::vector<EvalFrame> predictions = ReadEvalFrames(out / "fused/predictions.json");
  ASSERT_EQ(predictions.size(), 3u);
  for (const EvalFrame& f : predictions) EXPECT_EQ(f.pred_categories.size(), 4u) << f.name;
}

// A frame placed 15 cm off where it stood: its objects are not where the
// other two frames' are, so they are not averaged in; with two views asked
// for they are left out, and every fused object keeps its place.
TEST(FuseCaptures, AFrameThatDisagreesIsNotAveragedIn) {
  const fs::path dir = testing::MakeTempDir("fuse_moved") / "capture";
  fs::copy(Example(), dir, fs::copy_options::recursive);
  json capture = ReadJson(dir / "capture.json");
  capture["frames"][2]["world_from_camera"][0][3] =
      capture["frames"][2]["world_from_camera"][0][3].get<double>() + 0.15;
  std::ofstream(dir / "capture.json") << capture.dump(1);
  FuseOptions fuse;
  fuse.min_views = 2;
  const fs::path out = dir.parent_path() / "out";
  const FuseRunSummary run = FuseCaptures(*OpenDataset(dir), FastOptions(out), fuse);
  EXPECT_EQ(run.num_objects, 4);
  const json scene = ReadJson(out / "fused/scene.json");
  const std::map<Category, Eigen::Vector2d> truth = TruePlaces();
  for (const json& o : scene.at("objects")) {
    for (const json& v : o.at("views")) EXPECT_NE(v.at("frame"), "0002") << o.at("category");
    Eigen::Matrix4d m;
    for (int r = 0; r < 4; ++r)
      for (int c = 0; c < 4; ++c) m(r, c) = o.at("world_from_object")[r][c].get<double>();
    EXPECT_LT((Horizontal(m) - truth.at(ParseCategory(o.at("category").get<std::string>()))).norm(), 0.02);
  }
  EXPECT_THAT(scene.at("problems").dump(), HasSubstr("fewer than 2: left out"));
}

// A capture without camera poses: with the poses asked to be given,
// nothing to fuse, said, and no files; by default the camera path is
// estimated from the frames, and the objects land where the table has them.
TEST(FuseCaptures, WithoutCameraPosesThePathIsEstimated) {
  const fs::path dir = testing::MakeTempDir("fuse_no_poses") / "capture";
  fs::copy(Example(), dir, fs::copy_options::recursive);
  json capture = ReadJson(dir / "capture.json");
  for (json& f : capture["frames"]) f.erase("world_from_camera");
  std::ofstream(dir / "capture.json") << capture.dump(1);
  const fs::path out = dir.parent_path() / "out";
  FuseOptions given;
  given.camera_poses = CameraPoseSource::kGiven;
  const FuseRunSummary none = FuseCaptures(*OpenDataset(dir), FastOptions(out), given);
  EXPECT_EQ(none.num_scenes, 0);
  EXPECT_EQ(none.num_failed, 1);
  EXPECT_FALSE(fs::exists(out / "fused/scene.json"));
  const FuseRunSummary run = FuseCaptures(*OpenDataset(dir), FastOptions(out), FuseOptions());
  EXPECT_EQ(run.num_frames, 3);
  EXPECT_EQ(run.num_objects, 4);
  const json scene = ReadJson(out / "fused/scene.json");
  EXPECT_EQ(scene.at("camera_poses"), "estimated");
  // The world is the first camera: the table's places through its true pose.
  const Sim3d first_from_table = testing::LookAtTable(0.75, 40.0, -25.0);
  const std::map<Category, Eigen::Vector2d> truth = TruePlaces();
  for (const json& o : scene.at("objects")) {
    Eigen::Matrix4d m;
    for (int r = 0; r < 4; ++r)
      for (int c = 0; c < 4; ++c) m(r, c) = o.at("world_from_object")[r][c].get<double>();
    const Eigen::Matrix4d in_table = first_from_table.Inverse().ToMatrix() * m;
    const Category category = ParseCategory(o.at("category").get<std::string>());
    EXPECT_EQ(o.at("views").size(), 3u) << o.at("category");
    EXPECT_LT((Horizontal(in_table) - truth.at(category)).norm(), category == Category::kMug ? 0.02 : 0.01)
        << o.at("category");
  }
}

// With the poses given and the path estimated anyway, scene.json says how
// far the estimate is from them: the example's views (25 degrees apart)
// within 1 cm and 1 degree.
TEST(FuseCaptures, AnEstimatedPathIsComparedWithTheGivenOne) {
  const fs::path out = testing::MakeTempDir("fuse_estimated");
  FuseOptions fuse;
  fuse.camera_poses = CameraPoseSource::kEstimated;
  ReconstructOptions options = FastOptions(out);
  options.render.write_images = options.render.write_glb = false;
  ASSERT_EQ(FuseCaptures(*OpenDataset(Example()), options, fuse).num_frames, 3);
  const json scene = ReadJson(out / "fused/scene.json");
  ASSERT_EQ(scene.at("frames").size(), 3u);
  for (const json& f : scene["frames"]) {
    EXPECT_LT(f.at("camera_error").at("translation_m").get<double>(), 0.01) << f.at("name");
    EXPECT_LT(f.at("camera_error").at("rotation_deg").get<double>(), 1.0) << f.at("name");
  }
}

// The fused scenes' frames (OUT/fused/<frame>/result.json) are not frames
// of the run: the report counts each frame once.
TEST(FuseCaptures, TheReportCountsEachFrameOnce) {
  const fs::path out = testing::MakeTempDir("fuse_report");
  ReconstructOptions options = FastOptions(out);
  options.pipeline.refine = RefineMode::kNone;
  options.render.write_glb = options.render.write_images = false;
  const auto dataset = OpenDataset(Example());
  ASSERT_EQ(Reconstruct(*dataset, options).num_done, 3);
  ASSERT_EQ(FuseCaptures(*dataset, options, FuseOptions()).num_frames, 3);
  ASSERT_TRUE(fs::exists(out / "fused/0000/result.json"));
  const ReconstructionReport report = WriteReconstructionReport(out, testing::ReportOptions());
  EXPECT_EQ(report.num_frames, 3);
  EXPECT_TRUE(report.warnings.empty()) << report.warnings.front();
}

TEST(FuseOptions, CheckNamesTheFieldAndPoseSourcesParse) {
  EXPECT_EQ(ParseCameraPoseSource("estimated"), CameraPoseSource::kEstimated);
  EXPECT_STREQ(Name(ParseCameraPoseSource("given")), "given");
  EXPECT_THROW(ParseCameraPoseSource("odometry"), std::invalid_argument);
  FuseOptions o;
  o.min_views = 0;
  EXPECT_THAT([&] { o.Check(); }, ::testing::ThrowsMessage<std::invalid_argument>(HasSubstr("FuseOptions.min_views")));
}

}  // namespace
}  // namespace gcasp
