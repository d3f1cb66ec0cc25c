// What the reconstruct tests share: options that use the bundled models,
// the report's options and reading a result file.
#pragma once

#include <filesystem>

#include <nlohmann/json.hpp>

#include "gcasp/core/file_util.h"
#include "gcasp/pipeline/reconstruct.h"
#include "gcasp/pipeline/reconstruct_report.h"

#ifndef GCASP_SOURCE_DIR
#error "GCASP_SOURCE_DIR must be defined"
#endif

namespace gcasp::testing {

// Reconstruct's options writing to `out`, with the bundled shape models,
// segmentation network and object classifier.
inline ReconstructOptions BundledModelsOptions(const std::filesystem::path& out) {
  const std::filesystem::path models = std::filesystem::path(GCASP_SOURCE_DIR) / "assets/models";
  ReconstructOptions o;
  o.output_dir = out;
  o.models_root = models / "shape";
  o.segmentation_model = models / "segment";
  o.classifier_model = models / "classify";
  return o;
}

// The report's options with the bundled report scripts.
inline ReconstructionReportOptions ReportOptions() {
  ReconstructionReportOptions o;
  o.assets_dir = std::filesystem::path(GCASP_SOURCE_DIR) / "assets/report";
  return o;
}

inline nlohmann::json ReadJson(const std::filesystem::path& path) { return nlohmann::json::parse(ReadTextFile(path)); }

}  // namespace gcasp::testing
