// gcasp reconstruct end to end on a small synthetic dataset with the bundled
// networks: the files of every frame, the same estimates as gcasp estimate,
// resuming, shards merged into what one process gives, a bad frame among
// good ones, and the report.
#include "gcasp/pipeline/reconstruct.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <unistd.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <set>

#include "gcasp/core/file_util.h"
#include "gcasp/eval/eval_input.h"
#include "gcasp/pipeline/estimate_dataset.h"
#include "gcasp/pipeline/reconstruct_report.h"
#include "reconstruct_test_support.h"
#include "support/scene_dataset.h"
#include "support/test_data.h"

#ifndef GCASP_SOURCE_DIR
#error "GCASP_SOURCE_DIR must be defined"
#endif

namespace gcasp {
namespace {
namespace fs = std::filesystem;
using nlohmann::json;
using ::testing::HasSubstr;

// Three frames of 4 objects (generated once per test binary).
const fs::path& Dataset3() {
  static const fs::path dir = [] {
    const fs::path d = fs::temp_directory_path() / ("gcasp_reconstruct_test_" + std::to_string(::getpid()));
    testing::WriteSmallSceneDataset(d, {.frames = 3, .seed = 7});
    return d;
  }();
  return dir;
}

ReconstructOptions Options(const fs::path& out) {
  ReconstructOptions o = testing::BundledModelsOptions(out);
  o.pipeline.observe.max_points_per_object = 1500;
  return o;
}

using testing::ReadJson;
using testing::ReportOptions;

std::vector<fs::path> ResultFiles(const fs::path& out) {
  std::vector<fs::path> files;
  for (const auto& e : fs::recursive_directory_iterator(out)) {
    if (e.path().filename() == "result.json") files.push_back(e.path());
  }
  std::sort(files.begin(), files.end());
  return files;
}

TEST(Reconstruct, WritesEveryFrameAndEstimatesAsGcaspEstimate) {
  const fs::path out = testing::MakeTempDir("reconstruct_all");
  const auto dataset = OpenDataset(Dataset3(), {.read_coord = false});
  const ReconstructRunSummary run = Reconstruct(*dataset, Options(out));
  EXPECT_EQ(run.num_frames, 3);
  EXPECT_EQ(run.num_done, 3);
  EXPECT_EQ(run.num_failed, 0);
  EXPECT_GE(run.num_objects,
            8);  // up to 4 per frame, as placed without overlaps
  EXPECT_GE(run.num_estimated, run.num_objects - 1);
  int instances = 0;
  for (size_t i = 0; i < dataset->NumFrames(); ++i) {
    const fs::path dir = out / dataset->FrameName(i);
    for (const char* file : {"scene.glb", "scene.ply", "overlay.png", "depth_residual.png", "result.json"}) {
      EXPECT_TRUE(fs::exists(dir / file)) << dir / file;
    }
    const json r = ReadJson(dir / "result.json");
    EXPECT_TRUE(r.at("ok").get<bool>());
    const size_t n = dataset->ReadFrame(i).frame.instances.size();
    instances += static_cast<int>(n);
    EXPECT_EQ(r.at("objects").size() + r.at("no_answer").size(), n);
    EXPECT_EQ(r.at("ground_truth").size(), n);
    for (const json& o : r.at("objects")) {
      // size_m is the NOCS size times the pose's scale (its column norm).
      double scale = 0;
      for (int k = 0; k < 3; ++k) scale += std::pow(o.at("camera_from_object").at(k).at(0).get<double>(), 2);
      scale = std::sqrt(scale);
      for (int k = 0; k < 3; ++k) {
        EXPECT_NEAR(o.at("size_m").at(k).get<double>(), scale * o.at("nocs_size").at(k).get<double>(), 1e-9);
      }
      EXPECT_EQ(o.at("latent").size(), 128u);  // the bundled models' latent size
      EXPECT_GT(o.at("timings_ms").at("mesh").get<double>(), 0.0);
      EXPECT_TRUE(o.at("depth_mae_m").is_number()) << o.dump();
    }
  }
  EXPECT_EQ(instances, run.num_objects);
  // The report's predictions are gcasp estimate's, to the bit.
  const ReconstructionReport report = WriteReconstructionReport(out, ReportOptions());
  EXPECT_EQ(report.num_frames, 3);
  EXPECT_EQ(report.num_objects, run.num_estimated);
  DatasetEstimateOptions estimate;
  estimate.data_dir = Dataset3();
  estimate.models_root = Options(out).models_root;
  estimate.segmentation_model = Options(out).segmentation_model;
  estimate.labels = LabelSource::kNetwork;
  estimate.observe = Options(out).pipeline.observe;
  estimate.measure_shape = false;
  const DatasetEstimateResult estimated = EstimateDataset(estimate);
  const std::vector<EvalFrame> predictions = ReadEvalFrames(out / "predictions.json");
  ASSERT_EQ(predictions.size(), estimated.frames.size());
  for (size_t f = 0; f < predictions.size(); ++f) {
    ASSERT_EQ(predictions[f].pred_camera_from_object.size(), estimated.frames[f].pred_camera_from_object.size());
    EXPECT_EQ(predictions[f].gt_categories, estimated.frames[f].gt_categories);
    for (size_t p = 0; p < predictions[f].pred_camera_from_object.size(); ++p) {
      EXPECT_EQ(predictions[f].pred_camera_from_object[p], estimated.frames[f].pred_camera_from_object[p]);
      EXPECT_EQ(predictions[f].pred_sizes[p], estimated.frames[f].pred_sizes[p]);
      EXPECT_EQ(predictions[f].pred_scores[p], estimated.frames[f].pred_scores[p]);
    }
  }
  // The page: its data names every frame and object; its scripts are there.
  const std::string html = ReadTextFile(out / "index.html");
  EXPECT_THAT(html, HasSubstr("\"qa_rank\":3"));
  EXPECT_TRUE(fs::exists(out / "report/viewer.js"));
  EXPECT_TRUE(fs::exists(out / dataset->FrameName(0) / "scene.glb.js"));
}

TEST(Reconstruct, SkipsCompleteFramesAndRedoesThemWithOtherSettings) {
  const fs::path out = testing::MakeTempDir("reconstruct_resume");
  const auto dataset = OpenDataset(Dataset3(), {.read_coord = false});
  ReconstructOptions options = Options(out);
  options.max_frames = 2;
  options.render.write_ply = false;
  EXPECT_EQ(Reconstruct(*dataset, options).num_done, 2);
  const fs::path first = out / dataset->FrameName(0) / "result.json";
  const std::string before = ReadTextFile(first);
  const auto written = fs::last_write_time(first);

  // A killed run: the second frame's result is gone, its other files stay.
  fs::remove(out / dataset->FrameName(1) / "result.json");
  const ReconstructRunSummary again = Reconstruct(*dataset, options);
  EXPECT_EQ(again.num_skipped, 1);
  EXPECT_EQ(again.num_done, 1);
  EXPECT_EQ(fs::last_write_time(first), written);

  options.force = true;
  EXPECT_EQ(Reconstruct(*dataset, options).num_done, 2);
  // Same settings, same answers (timings aside).
  json a = json::parse(before), b = ReadJson(first);
  for (json* j : {&a, &b}) {
    j->erase("total_ms");
    j->erase("render_ms");
    for (json& o : j->at("objects")) {
      o.erase("timings_ms");
      if (o.contains("refine")) o["refine"].erase("seconds");
    }
  }
  EXPECT_EQ(a, b);

  options.force = false;
  options.pipeline.observe.max_points_per_object = 1000;
  EXPECT_EQ(Reconstruct(*dataset, options).num_done, 2) << "other settings: the frames are redone";
}

TEST(Reconstruct, ShardsMergedGiveWhatOneProcessGives) {
  const auto dataset = OpenDataset(Dataset3(), {.read_coord = false});
  const fs::path one = testing::MakeTempDir("reconstruct_one"), sharded = testing::MakeTempDir("reconstruct_shards");
  ReconstructOptions options = Options(one);
  options.render.write_images = false;
  Reconstruct(*dataset, options);
  options.output_dir = sharded;
  for (int k = 0; k < 2; ++k) {
    options.shard = {k, 2};
    const ReconstructRunSummary run = Reconstruct(*dataset, options);
    EXPECT_EQ(run.num_frames, k == 0 ? 2 : 1);
  }
  ReconstructionReportOptions report_options = ReportOptions();
  report_options.write_html = false;
  const ReconstructionReport a = WriteReconstructionReport(one, report_options);
  const ReconstructionReport b = WriteReconstructionReport(sharded, report_options);
  EXPECT_EQ(a.num_frames, 3);
  EXPECT_EQ(a.num_objects, b.num_objects);
  EXPECT_EQ(a.failures, b.failures);
  EXPECT_EQ(ReadTextFile(one / "predictions.json"), ReadTextFile(sharded / "predictions.json"));
  json sa = ReadJson(one / "summary.json"), sb = ReadJson(sharded / "summary.json");
  sa.erase("median_ms");
  sb.erase("median_ms");
  EXPECT_EQ(sa, sb);
}

TEST(Reconstruct, ABadFrameIsReportedAndTheOthersGoOn) {
  const fs::path data = testing::MakeTempDir("reconstruct_bad_data");
  fs::copy(Dataset3(), data, fs::copy_options::recursive);
  const std::string names = OpenDataset(data)->FrameName(1);
  const fs::path depth = data / (names + "_depth.png");
  ASSERT_TRUE(fs::exists(depth)) << depth;
  std::ofstream(depth, std::ios::trunc) << "not a png";
  const fs::path out = testing::MakeTempDir("reconstruct_bad");
  const ReconstructRunSummary run = Reconstruct(*OpenDataset(data, {.read_coord = false}), Options(out));
  EXPECT_EQ(run.num_done, 2);
  EXPECT_EQ(run.num_failed, 1);
  const json failed = ReadJson(out / names / "result.json");
  EXPECT_FALSE(failed.at("ok").get<bool>());
  EXPECT_THAT(failed.at("error").get<std::string>(), HasSubstr("_depth.png"));
  const ReconstructionReport report = WriteReconstructionReport(out, ReportOptions());
  EXPECT_EQ(report.num_failed_frames, 1);
  ASSERT_FALSE(report.failures.empty());
  EXPECT_THAT(report.failures.front(), HasSubstr(names + ": "));
  EXPECT_EQ(ReadEvalFrames(out / "predictions.json").size(), 2u);
  // A damaged result file is a failed frame, not a failed report.
  const std::string first = OpenDataset(data)->FrameName(0);
  std::ofstream(out / first / "result.json", std::ios::trunc) << "{\"name\": ";
  const ReconstructionReport damaged = WriteReconstructionReport(out, ReportOptions());
  EXPECT_EQ(damaged.num_failed_frames, 2);
  EXPECT_THAT(damaged.failures.front(),
              HasSubstr("unreadable result: " + (out / first / "result.json").string() + ": invalid JSON"));
}

TEST(Reconstruct, OracleLabelsGiveTheCeilingAndNameWhatIsMissing) {
  // Training shapes (z* is their training latent): the oracle's estimates
  // are near the ground truth.
  const fs::path data = testing::MakeTempDir("reconstruct_oracle_data");
  testing::WriteSmallSceneDataset(data, {.first_shape_seed = 0, .frames = 2, .seed = 9});
  const fs::path out = testing::MakeTempDir("reconstruct_oracle");
  ReconstructOptions options = Options(out);
  options.labels = LabelSource::kOracle;
  options.pipeline.refine = RefineMode::kNone;  // the labels' ceiling (the refinement moves oracle estimates)
  options.data_dir = data;
  options.render.write_images = false;
  const ReconstructRunSummary run = Reconstruct(*OpenDataset(data, {.read_coord = false}), options);
  EXPECT_EQ(run.num_failed, 0);
  EXPECT_EQ(run.num_estimated, run.num_objects);
  WriteReconstructionReport(out, ReportOptions());
  const std::vector<EvalFrame> frames = ReadEvalFrames(out / "predictions.json");
  int near = 0, total = 0;
  for (const EvalFrame& f : frames) {
    for (size_t g = 0; g < f.gt_categories.size(); ++g, ++total) {
      for (size_t p = 0; p < f.pred_categories.size(); ++p) {
        const Eigen::Vector3d dt =
            f.pred_camera_from_object[p].block<3, 1>(0, 3) - f.gt_camera_from_object[g].block<3, 1>(0, 3);
        near += f.pred_categories[p] == f.gt_categories[g] && dt.norm() < 0.01;
      }
    }
  }
  EXPECT_GE(total, 4);
  EXPECT_EQ(near, total) << "every object within 1 cm of its ground truth";

  // A capture has no ground truth: every instance says why it has none.
  const fs::path capture_out = testing::MakeTempDir("reconstruct_oracle_capture");
  options.output_dir = capture_out;
  options.data_dir = fs::path(GCASP_SOURCE_DIR) / "assets/examples/tabletop";
  const auto capture = OpenDataset(options.data_dir);
  const ReconstructRunSummary none = Reconstruct(*capture, options);
  EXPECT_EQ(none.num_estimated, 0);
  const json r = ReadJson(capture_out / capture->FrameName(0) / "result.json");
  ASSERT_FALSE(r.at("no_answer").empty());
  EXPECT_THAT(r.at("no_answer")[0].at("reason").get<std::string>(), HasSubstr("no ground truth"));
}

// The bundled example without its masks (assets/examples/tabletop_raw): by
// default the objects are found in the depth and named by the bundled
// classifier, and they land where the given masks put them; told to use
// given masks, the raw capture fails saying how to find them instead.
TEST(Reconstruct, ARawCaptureHasItsObjectsFoundWhereTheGivenMasksPutThem) {
  const fs::path given_out = testing::MakeTempDir("reconstruct_given"),
                 found_out = testing::MakeTempDir("reconstruct_found");
  ReconstructOptions options = Options(given_out);
  options.render.write_glb = options.render.write_ply = false;
  EXPECT_EQ(Reconstruct(*OpenDataset(fs::path(GCASP_SOURCE_DIR) / "assets/examples/tabletop"), options).num_failed, 0);
  options.output_dir = found_out;
  const auto raw = OpenDataset(fs::path(GCASP_SOURCE_DIR) / "assets/examples/tabletop_raw");
  const ReconstructRunSummary run = Reconstruct(*raw, options);
  EXPECT_EQ(run.num_failed, 0);
  EXPECT_EQ(run.num_objects, 12);
  EXPECT_EQ(run.num_estimated, 12);
  for (size_t i = 0; i < raw->NumFrames(); ++i) {
    const json found = ReadJson(found_out / raw->FrameName(i) / "result.json");
    const json given = ReadJson(given_out / raw->FrameName(i) / "result.json");
    EXPECT_EQ(found.at("mask_source"), "found");
    EXPECT_TRUE(found.at("found").at("plane").is_object());
    std::multiset<std::string> categories;
    for (const json& o : found.at("objects")) {
      categories.insert(o.at("category").get<std::string>());
      EXPECT_GT(o.at("mask_score").get<double>(), 0.5);
      EXPECT_GT(o.at("class_scores").at(o.at("category").get<std::string>()).get<double>(), 0.5);
      // The box centre of the given mask's object of the same category.
      const auto centre = [](const json& object) {
        const json& m = object.at("camera_from_object");
        return Eigen::Vector3d(m[0][3].get<double>(), m[1][3].get<double>(), m[2][3].get<double>());
      };
      double nearest = 1e9;
      for (const json& g : given.at("objects")) {
        if (g.at("category") == o.at("category")) nearest = std::min(nearest, (centre(g) - centre(o)).norm());
      }
      EXPECT_LT(nearest, 0.02) << raw->FrameName(i) << " " << o.at("category");
    }
    EXPECT_EQ(categories, (std::multiset<std::string>{"bottle", "bowl", "can", "mug"})) << raw->FrameName(i);
  }
  options.instances = InstanceSource::kGiven;
  options.output_dir = testing::MakeTempDir("reconstruct_given_raw");
  EXPECT_EQ(Reconstruct(*raw, options).num_failed, 3);
  const json failed = ReadJson(options.output_dir / raw->FrameName(0) / "result.json");
  EXPECT_THAT(failed.at("error").get<std::string>(), HasSubstr("--instances found"));
}

TEST(ShardFromSlurmEnvironment, ReadsTheArrayTaskAndRejectsBadValues) {
  ::unsetenv("SLURM_ARRAY_TASK_ID");
  ::unsetenv("SLURM_ARRAY_TASK_COUNT");
  ::unsetenv("SLURM_ARRAY_TASK_MIN");
  EXPECT_FALSE(ShardFromSlurmEnvironment());
  ::setenv("SLURM_ARRAY_TASK_ID", "3", 1);
  ::setenv("SLURM_ARRAY_TASK_COUNT", "4", 1);
  ASSERT_TRUE(ShardFromSlurmEnvironment());
  EXPECT_EQ(ShardFromSlurmEnvironment()->index, 3);
  EXPECT_EQ(ShardFromSlurmEnvironment()->count, 4);
  ::setenv("SLURM_ARRAY_TASK_MIN", "1", 1);
  EXPECT_EQ(ShardFromSlurmEnvironment()->index, 2);
  ::setenv("SLURM_ARRAY_TASK_ID", "9", 1);
  EXPECT_THROW(ShardFromSlurmEnvironment(), std::invalid_argument);
  ::setenv("SLURM_ARRAY_TASK_ID", "x", 1);
  EXPECT_THROW(
      {
        try {
          ShardFromSlurmEnvironment();
        } catch (const std::invalid_argument& e) {
          EXPECT_THAT(e.what(), HasSubstr("SLURM_ARRAY_TASK_ID"));
          throw;
        }
      },
      std::invalid_argument);
  ::unsetenv("SLURM_ARRAY_TASK_ID");
  ::unsetenv("SLURM_ARRAY_TASK_COUNT");
  ::unsetenv("SLURM_ARRAY_TASK_MIN");
}

TEST(ReconstructOptions, ErrorsNameTheField) {
  ReconstructOptions options = Options("unused");
  options.shard = {2, 2};
  EXPECT_THROW(
      {
        try {
          options.Check();
        } catch (const std::invalid_argument& e) {
          EXPECT_THAT(e.what(), HasSubstr("shard.index"));
          throw;
        }
      },
      std::invalid_argument);
}

}  // namespace
}  // namespace gcasp
