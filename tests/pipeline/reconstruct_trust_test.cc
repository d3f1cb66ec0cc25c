// What gcasp reconstruct can be trusted with on a user's capture (the
// bundled example, edited): frame names never write outside the output
// folder, changed input is redone and vanished frames leave the report,
// damaged results are named and redone, implausible objects are no answer
// with the reason, the settings key holds what a result depends on, and a
// stop request ends the run between frames.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <csignal>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <opencv2/imgcodecs.hpp>

#include "gcasp/core/file_util.h"
#include "gcasp/core/interrupt.h"
#include "gcasp/core/output_path.h"
#include "gcasp/pipeline/reconstruct.h"
#include "gcasp/pipeline/reconstruct_report.h"
#include "reconstruct_test_support.h"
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
using testing::ReportOptions;

// A copy of the bundled example capture in a folder of its own, its
// capture.json rewritten by `edit`.
fs::path ExampleCopy(const std::string& name, const std::function<void(json&)>& edit = {}) {
  const fs::path dir = testing::MakeTempDir(name) / "capture";
  fs::copy(fs::path(GCASP_SOURCE_DIR) / "assets/examples/tabletop", dir, fs::copy_options::recursive);
  if (edit) {
    json j = ReadJson(dir / "capture.json");
    edit(j);
    std::ofstream(dir / "capture.json") << j.dump(1);
  }
  return dir;
}

// Options for a fast run: few points, no joint refinement, result.json only.
ReconstructOptions FastOptions(const fs::path& out) {
  ReconstructOptions o = testing::BundledModelsOptions(out);
  o.instances = InstanceSource::kGiven;
  o.pipeline.observe.max_points_per_object = 500;
  o.pipeline.refine = RefineMode::kNone;
  o.render.write_glb = o.render.write_ply = o.render.write_images = false;
  return o;
}

// Every file under `dir`, relative to it.
std::set<std::string> FilesUnder(const fs::path& dir) {
  std::set<std::string> files;
  for (const auto& e : fs::recursive_directory_iterator(dir)) files.insert(fs::relative(e.path(), dir).string());
  return files;
}

TEST(ReconstructTrust, FrameNamesNeverWriteOutsideTheOutputFolderNorOnItsFiles) {
  const fs::path data = ExampleCopy("trust_names", [](json& j) {
    j["frames"][0]["name"] = "../escaped";
    j["frames"][1]["name"] = "index.html";
    j["frames"][2]["name"] = "a#b?c";
  });
  const fs::path out = data.parent_path() / "out";
  const std::set<std::string> before = FilesUnder(data.parent_path());
  const auto dataset = OpenDataset(data);
  const ReconstructRunSummary run = Reconstruct(*dataset, FastOptions(out));
  EXPECT_EQ(run.num_done, 3);
  const ReconstructionReport report = WriteReconstructionReport(out, ReportOptions());
  EXPECT_EQ(report.num_frames, 3);
  // Nothing new beside the capture and the output folder.
  for (const std::string& f : FilesUnder(data.parent_path())) {
    if (!before.count(f)) EXPECT_TRUE(f.rfind("out", 0) == 0) << f << " written outside the output folder";
  }
  EXPECT_EQ(ReadJson(out / "%2E./escaped/result.json").at("name"), "../escaped");
  EXPECT_EQ(ReadJson(out / "%69ndex.html/result.json").at("name"), "index.html");
  EXPECT_THAT(ReadTextFile(out / "index.html"), HasSubstr("<!doctype html>")) << "the report is not overwritten";
  // The report links the folder of "a#b?c" encoded: a%23b%3Fc on disk, a%2523b%253Fc in the page.
  EXPECT_TRUE(fs::exists(out / "a%23b%3Fc/result.json"));
  EXPECT_THAT(ReadTextFile(out / "index.html"), HasSubstr("\"dir\":\"a%2523b%253Fc\""));
}

TEST(ReconstructTrust, ChangedInputIsRedoneAndVanishedFramesLeaveTheReport) {
  const fs::path data = ExampleCopy("trust_stale");
  const fs::path out = data.parent_path() / "out";
  ReconstructOptions options = FastOptions(out);
  options.max_frames = 2;
  EXPECT_EQ(Reconstruct(*OpenDataset(data), options).num_done, 2);
  EXPECT_EQ(Reconstruct(*OpenDataset(data), options).num_skipped, 2) << "nothing changed: nothing redone";

  // One depth pixel of frame 0001 changes: that frame alone is redone.
  const fs::path depth_path = data / "depth/0001.png";
  cv::Mat depth = cv::imread(depth_path.string(), cv::IMREAD_UNCHANGED);
  depth.at<uint16_t>(10, 10) += 1;
  cv::imwrite(depth_path.string(), depth);
  ReconstructRunSummary run = Reconstruct(*OpenDataset(data), options);
  EXPECT_EQ(run.num_skipped, 1);
  EXPECT_EQ(run.num_done, 1);

  // Frame 0001 leaves the capture: its result stays on disk but not in the report.
  json j = ReadJson(data / "capture.json");
  j["frames"].erase(1);
  std::ofstream(data / "capture.json") << j.dump(1);
  options.max_frames = 1;
  EXPECT_EQ(Reconstruct(*OpenDataset(data), options).num_skipped, 1);
  ReconstructionReport report = WriteReconstructionReport(out, ReportOptions());
  EXPECT_EQ(report.num_frames, 1);
  ASSERT_EQ(report.warnings.size(), 1u);
  EXPECT_THAT(report.warnings[0], HasSubstr("not in the dataset any more (0001)"));

  // Another setting on one frame of two: the report says the run is mixed.
  options.max_frames = 1;
  options.pipeline.observe.max_points_per_object = 400;
  j["frames"] = ReadJson(fs::path(GCASP_SOURCE_DIR) / "assets/examples/tabletop/capture.json")["frames"];
  std::ofstream(data / "capture.json") << j.dump(1);
  EXPECT_EQ(Reconstruct(*OpenDataset(data), options).num_done, 1);
  ReconstructOptions first = FastOptions(out);
  first.shard = {1, 3};  // only frame 0001, whose result has the first settings
  EXPECT_EQ(Reconstruct(*OpenDataset(data), first).num_skipped, 1);
  report = WriteReconstructionReport(out, ReportOptions());
  EXPECT_EQ(report.num_frames, 2);
  ASSERT_EQ(report.warnings.size(), 1u);
  EXPECT_THAT(report.warnings[0], HasSubstr("1 of 2 frames were made with other settings"));
}

TEST(ReconstructTrust, ADamagedResultIsNamedAndRedone) {
  const fs::path data = ExampleCopy("trust_damaged");
  const fs::path out = data.parent_path() / "out";
  ReconstructOptions options = FastOptions(out);
  options.max_frames = 1;
  EXPECT_EQ(Reconstruct(*OpenDataset(data), options).num_done, 1);
  // Valid JSON of the wrong shape.
  std::ofstream(out / "0000/result.json") << R"({"name": 7, "ok": true, "objects": [1, 2]})";
  const ReconstructionReport report = WriteReconstructionReport(out, ReportOptions());
  EXPECT_EQ(report.num_failed_frames, 1);
  ASSERT_FALSE(report.failures.empty());
  EXPECT_THAT(report.failures[0], HasSubstr((out / "0000/result.json").string()));
  EXPECT_THAT(report.failures[0], HasSubstr("damaged result"));
  EXPECT_EQ(Reconstruct(*OpenDataset(data), options).num_done, 1) << "a damaged result is not done";
  EXPECT_FALSE(ResultJsonProblem(ReadJson(out / "0000/result.json")));
  EXPECT_THAT(*ResultJsonProblem(json::array()), HasSubstr("not a JSON object"));
  EXPECT_THAT(*ResultJsonProblem(json{{"name", "a"}, {"ok", true}, {"objects", {{{"category", "teapot"}}}}}),
              HasSubstr("objects[0]"));
}

TEST(ReconstructTrust, ImplausibleSizesAreNoAnswerWithTheReason) {
  const fs::path data = ExampleCopy("trust_sizes");
  const fs::path out = data.parent_path() / "out";
  ReconstructOptions options = FastOptions(out);
  options.max_frames = 1;
  // The example's objects are 5 to 25 cm across: a range of 1 to 2 mm fits none of them.
  for (auto& [category, range] : options.pipeline.plausible_size_m) range = {0.001, 0.002};
  const ReconstructRunSummary run = Reconstruct(*OpenDataset(data), options);
  EXPECT_EQ(run.num_done, 1);
  EXPECT_EQ(run.num_estimated, 0);
  const json r = ReadJson(out / "0000/result.json");
  ASSERT_EQ(r.at("no_answer").size(), 4u);
  EXPECT_THAT(r.at("no_answer")[0].at("reason").get<std::string>(), HasSubstr("implausible size"));
  EXPECT_THAT(r.at("problems").dump(), HasSubstr("implausible size"));
  // With the default ranges every object of the example is plausible.
  options.pipeline.plausible_size_m = FramePipelineOptions::DefaultPlausibleSizes();
  EXPECT_EQ(Reconstruct(*OpenDataset(data), options).num_estimated, 4);
}

// The support plane is looked for by a gravity-frame network and the pose
// starts as well as by the refinement's contact: its options change the key
// whatever the contact's weight, and a run that changes them redoes its frames.
TEST(ReconstructTrust, TheSupportPlaneOptionsAreInTheSettingsKeyWithoutTheContact) {
  PipelineModels models(DefaultShapeModelsRoot(), DefaultSegmentationModelDir());
  for (RefineMode mode : {RefineMode::kNone, RefineMode::kJoint}) {
    ReconstructOptions options = FastOptions("unused");
    options.pipeline.refine = mode;
    options.pipeline.shape_refine.support_weight = 0.0;
    const std::string key = ReconstructSettingsKey(options, models);
    options.pipeline.support_plane.inlier_distance_m *= 2.0;
    EXPECT_NE(ReconstructSettingsKey(options, models), key) << Name(mode);
    options.pipeline.support_plane.inlier_distance_m /= 2.0;
    EXPECT_EQ(ReconstructSettingsKey(options, models), key) << Name(mode);
  }
}

TEST(ReconstructTrust, AStopRequestEndsTheRunBetweenFrames) {
  const fs::path data = ExampleCopy("trust_stop");
  const fs::path out = data.parent_path() / "out";
  RequestStop(SIGINT);
  const ReconstructRunSummary run = Reconstruct(*OpenDataset(data), FastOptions(out));
  ClearStopRequest();
  EXPECT_EQ(run.stop_signal, SIGINT);
  EXPECT_EQ(run.num_handled(), 0);
  EXPECT_EQ(run.num_frames, 3);
  EXPECT_EQ(Reconstruct(*OpenDataset(data), FastOptions(out)).num_done, 3) << "the same run again resumes";
}

}  // namespace
}  // namespace gcasp
