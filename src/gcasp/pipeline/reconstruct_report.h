// The run-level outputs of `gcasp reconstruct`, made from whatever per-frame
// result.json files exist under an output folder (`gcasp report OUT`), so
// that N shards then one merge give what one process gives:
//   summary.json      frames, objects, failures with reasons, per-stage
//                     time medians
//   predictions.json  `gcasp eval`'s input: per frame the estimates and,
//                     where the data has it, the ground truth
//   index.html        the report: per frame the overlay and residual
//                     thumbnails and QA numbers, worst first; one row per
//                     object; an interactive 3D view of each scene.glb.
//                     Offline: its scripts are copied to report/ (three.js
//                     bundled, assets/report/MANIFEST.md) and each scene is
//                     also written as <frame>/scene.glb.js (a script, as
//                     file:// pages may load scripts but not fetch files).
//                     With fused scenes (OUT/fused/, fuse.h): their frames,
//                     worst agreement first, beside the frames' own.
#pragma once

#include <filesystem>
#include <map>
#include <string>
#include <vector>

#include "gcasp/core/resources.h"

namespace gcasp {

struct ReconstructionReportOptions {
  // Where report.js and viewer.js are read from.
  std::filesystem::path assets_dir = AssetsDir() / "report";
  // Write index.html with its scripts (else only the two JSON files).
  bool write_html = true;
  // The page's title (empty: the output folder's name).
  std::string title;
};

struct ReconstructionReport {
  int num_frames = 0;         // result.json files found
  int num_failed_frames = 0;  // frames that could not be read or rendered
  int num_objects = 0;        // estimated objects
  int num_no_answer = 0;      // instances without an estimate
  // Failed frames and instances without an answer, each "<frame>[ instance
  // <id>]: <reason>".
  std::vector<std::string> failures;
  // What the reader should know of the folder as a whole: results of frames
  // that are gone from the dataset (left out), frames made with other
  // settings than the last run's.
  std::vector<std::string> warnings;
  // Median milliseconds of each stage: per object observe, segment, shape,
  // pose, mesh; per frame render (GL draw and read-back) and total.
  std::map<std::string, double> median_ms;
};

// Reads every <output_dir>/**/result.json and writes summary.json,
// predictions.json and (with write_html) index.html, atomically. A
// result.json that cannot be parsed or does not have the shape of a result
// counts as a failed frame (naming the file). With a run.json
// (reconstruct.h), results of frames not listed there are left out. Throws std::runtime_error when the output folder
// does not exist or the report's scripts are not found.
ReconstructionReport WriteReconstructionReport(const std::filesystem::path& output_dir,
                                               const ReconstructionReportOptions& options = {});

}  // namespace gcasp
