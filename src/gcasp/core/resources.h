// Where the bundled assets (trained models) are, wherever gcasp is started
// from: not the working directory, but a place relative to the executable.
#pragma once

#include <filesystem>

namespace gcasp {

// The assets folder: $GCASP_ASSETS when set; else the first folder with a
// models/ subfolder of <exe>/../../assets (the build tree: build/bin/gcasp,
// build/tests/...), <exe>/../share/gcasp/assets (after cmake --install) and
// ./assets; else ./assets (commands then fail naming the missing manifest).
std::filesystem::path AssetsDir();

// <AssetsDir()>/models/shape and <AssetsDir()>/models/segment.
std::filesystem::path DefaultShapeModelsRoot();
std::filesystem::path DefaultSegmentationModelDir();
// The object classifier of raw captures (detect/object_classifier.h).
std::filesystem::path DefaultClassifierModelDir();

}  // namespace gcasp
