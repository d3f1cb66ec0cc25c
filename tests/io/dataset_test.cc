#include "gcasp/io/dataset.h"

#include <gtest/gtest.h>

#include "support/sdf_scene.h"
#include "support/test_data.h"

namespace gcasp {
namespace {

namespace fs = std::filesystem;

TEST(OpenDataset, DetectsCaptureFolders) {
  const fs::path dir = testing::MakeTempDir("open_capture");
  testing::WriteExampleCapture(dir, testing::ExampleTabletop(),
                               {.width = 160, .height = 120, .fx = 150, .fy = 150, .cx = 80, .cy = 60}, 2);
  const auto dataset = OpenDataset(dir);
  EXPECT_NE(dataset->Describe().find("capture"), std::string::npos);
  EXPECT_EQ(dataset->NumFrames(), 2u);
  EXPECT_EQ(dataset->FrameName(1), "0001");
  fs::remove_all(dir);
}

TEST(OpenDataset, DetectsNocsLayout) {
  GCASP_REQUIRE_SHARED(root, "data/nocs");
  const auto dataset = OpenDataset(root);
  EXPECT_NE(dataset->Describe().find("NOCS"), std::string::npos);
  // CAMERA/train, CAMERA/val and Real/train frames of the shared sample.
  EXPECT_EQ(dataset->NumFrames(), 3u);
  EXPECT_EQ(dataset->FrameName(0), "CAMERA/train/00000/0000");
  EXPECT_EQ(dataset->FrameName(2), "Real/train/scene_1/0000");
}

TEST(OpenDataset, RejectsOtherFolders) {
  const fs::path dir = testing::MakeTempDir("open_other");
  try {
    OpenDataset(dir);
    FAIL();
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("neither a capture folder"), std::string::npos);
  }
  EXPECT_THROW(OpenDataset(dir / "missing"), std::runtime_error);
  fs::remove_all(dir);
}

}  // namespace
}  // namespace gcasp
