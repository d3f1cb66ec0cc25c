#include "gcasp/qa/inspect.h"

#include <fstream>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>
#include <opencv2/imgcodecs.hpp>

#include "gcasp/io/dataset.h"
#include "support/sdf_scene.h"
#include "support/test_data.h"

namespace gcasp {
namespace {

namespace fs = std::filesystem;

// Reads the vertex count and checks the header of a binary PLY we wrote.
int PlyVertexCount(const fs::path& path) {
  std::ifstream in(path, std::ios::binary);
  std::string line;
  int count = -1;
  bool has_colour = false;
  while (std::getline(in, line) && line != "end_header") {
    if (line.rfind("element vertex ", 0) == 0) count = std::stoi(line.substr(15));
    if (line == "property uchar red") has_colour = true;
  }
  EXPECT_TRUE(has_colour) << path;
  const auto header_end = in.tellg();
  in.seekg(0, std::ios::end);
  EXPECT_EQ(static_cast<long>(in.tellg() - header_end), count * 15L) << path;  // 3 floats + 3 bytes
  return count;
}

TEST(Inspect, WritesReportsCloudsAndOverlays) {
  const fs::path data_dir = testing::MakeTempDir("inspect_in");
  const fs::path out_dir = testing::MakeTempDir("inspect_out");
  testing::WriteExampleCapture(data_dir, testing::ExampleTabletop(),
                               {.width = 320, .height = 240, .fx = 300, .fy = 300, .cx = 160, .cy = 120}, 2);
  const auto dataset = OpenDataset(data_dir);
  InspectOptions options;
  options.output_dir = out_dir;
  const InspectSummary summary = InspectDataset(*dataset, options);
  ASSERT_EQ(summary.frames.size(), 2u);
  EXPECT_EQ(summary.num_failed_frames, 0);
  EXPECT_EQ(summary.num_instances, 8);
  for (const FrameReport& frame : summary.frames) {
    ASSERT_TRUE(frame.ok);
    for (const InstanceReport& r : frame.instances) {
      EXPECT_EQ(r.num_valid_points, r.num_mask_pixels);  // noise-free depth has no holes
      EXPECT_GT(r.depth_min_m, 0.4);
      EXPECT_LT(r.depth_max_m, 1.1);
      const fs::path ply = out_dir / frame.name / "objects" /
                           (std::to_string(r.instance_id) + "_" + std::string(Name(r.category)) + ".ply");
      ASSERT_TRUE(fs::exists(ply)) << ply;
      EXPECT_EQ(PlyVertexCount(ply), r.num_valid_points);
    }
    const cv::Mat overlay = cv::imread((out_dir / frame.name / "overlay.png").string());
    EXPECT_EQ(overlay.cols, 320);
    EXPECT_EQ(overlay.rows, 240);
  }
  std::ifstream report_file(out_dir / "report.json");
  const nlohmann::json report = nlohmann::json::parse(report_file);
  EXPECT_EQ(report["num_instances"], 8);
  // No temporary files are left behind.
  for (const auto& entry : fs::recursive_directory_iterator(out_dir)) {
    EXPECT_EQ(entry.path().filename().string().find(".tmp"), std::string::npos) << entry.path();
  }
  fs::remove_all(data_dir);
  fs::remove_all(out_dir);
}

TEST(Inspect, OneBadFrameDoesNotStopTheOthers) {
  const fs::path data_dir = testing::MakeTempDir("inspect_bad_in");
  const fs::path out_dir = testing::MakeTempDir("inspect_bad_out");
  testing::WriteExampleCapture(data_dir, testing::ExampleTabletop(),
                               {.width = 160, .height = 120, .fx = 150, .fy = 150, .cx = 80, .cy = 60}, 3);
  fs::remove(data_dir / "depth/0001.png");
  const auto dataset = OpenDataset(data_dir);
  InspectOptions options;
  options.output_dir = out_dir;
  options.write_point_clouds = false;
  const InspectSummary summary = InspectDataset(*dataset, options);
  ASSERT_EQ(summary.frames.size(), 3u);
  EXPECT_EQ(summary.num_failed_frames, 1);
  EXPECT_TRUE(summary.frames[0].ok);
  EXPECT_FALSE(summary.frames[1].ok);
  EXPECT_NE(summary.frames[1].error.find("depth/0001.png: file not found"), std::string::npos);
  EXPECT_TRUE(summary.frames[2].ok);
  EXPECT_TRUE(fs::exists(out_dir / "0002" / "report.json"));
  fs::remove_all(data_dir);
  fs::remove_all(out_dir);
}

TEST(Inspect, GroundTruthAgreesWithDepthOnRealNocsFrame) {
  GCASP_REQUIRE_SHARED(root, "data/nocs");
  const fs::path out_dir = testing::MakeTempDir("inspect_nocs");
  const auto dataset = OpenDataset(root);
  InspectOptions options;
  options.output_dir = out_dir;
  const InspectSummary summary = InspectDataset(*dataset, options);
  ASSERT_EQ(summary.frames.size(), 3u);
  const FrameReport& val = summary.frames[1];
  ASSERT_EQ(val.name, "CAMERA/val/00000/0000");
  ASSERT_EQ(val.instances.size(), 2u);
  for (const InstanceReport& r : val.instances) {
    ASSERT_TRUE(r.gt_coord_depth_median_m.has_value());
    EXPECT_LT(*r.gt_coord_depth_median_m, 0.002);
  }
  fs::remove_all(out_dir);
}

TEST(InspectOptions, CheckNamesTheField) {
  InspectOptions options;
  options.min_valid_points = -1;
  try {
    options.Check();
    FAIL();
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("InspectOptions.min_valid_points"), std::string::npos);
  }
}

}  // namespace
}  // namespace gcasp
