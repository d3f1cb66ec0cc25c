#include "gcasp/core/resources.h"

#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>

namespace gcasp {
namespace {
namespace fs = std::filesystem;

// The test binary lives in <build>/tests, beside <build>/bin: the assets are
// found in the checkout two folders up, wherever the test is started from.
TEST(Resources, TheBundledModelsAreFoundFromTheExecutableNotTheWorkingDirectory) {
  const fs::path before = fs::current_path();
  fs::current_path(fs::temp_directory_path());
  const fs::path assets = AssetsDir();
  fs::current_path(before);
  EXPECT_TRUE(assets.is_absolute()) << assets;
  EXPECT_TRUE(fs::exists(DefaultShapeModelsRoot() / "mug" / "manifest.json"));
  EXPECT_TRUE(fs::exists(DefaultSegmentationModelDir() / "manifest.json"));
  EXPECT_EQ(DefaultShapeModelsRoot(), assets / "models" / "shape");
}

TEST(Resources, TheEnvironmentOverridesTheLookup) {
  ::setenv("GCASP_ASSETS", "/somewhere/else", 1);
  EXPECT_EQ(AssetsDir(), fs::path("/somewhere/else"));
  EXPECT_EQ(DefaultSegmentationModelDir(), fs::path("/somewhere/else/models/segment"));
  ::unsetenv("GCASP_ASSETS");
  EXPECT_NE(AssetsDir(), fs::path("/somewhere/else"));
}

}  // namespace
}  // namespace gcasp
