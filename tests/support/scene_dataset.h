// A small synthetic NOCS-layout dataset made by the data engine, for tests
// of the pipelines.
#pragma once

#include <cstdint>
#include <filesystem>
#include <string>

namespace gcasp::testing {

struct SmallSceneDataset {
  // Each category's shapes get seeds first_shape_seed, ... (one per
  // category unless shapes_per_category says otherwise), meshed at 64^3.
  uint64_t first_shape_seed = 500;
  int shapes_per_category = 1;
  int frames = 2;
  uint64_t seed = 5;
  // Category objects per frame, and distractors at most.
  int objects = 4;
  int max_distractors = 0;
  std::string split = "val";
};

// Writes the dataset to `dir` (emptied first).
void WriteSmallSceneDataset(const std::filesystem::path& dir, const SmallSceneDataset& dataset);

}  // namespace gcasp::testing
