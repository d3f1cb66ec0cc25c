// Reading and writing benchmark files: frames of ground truth and
// predictions in the JSON layout of the reference fixture
// ({"frames": [{gt_class_ids, gt_RTs, gt_scales, gt_handle_visibility,
//   pred_class_ids, pred_RTs, pred_scales, pred_scores}, ...]}), with an
// optional "name" per frame (gcasp writes it; the reference has none).
#pragma once

#include <filesystem>
#include <string>
#include <vector>

#include "gcasp/eval/map.h"

namespace gcasp {

// Throws std::runtime_error naming the file, the frame index and the field
// for unreadable files, missing or malformed fields, non-finite numbers,
// class ids outside 1..6 and matrices whose bottom row is not [0 0 0 1].
std::vector<EvalFrame> ReadEvalFrames(const std::filesystem::path& path);

// Writes frames in the same layout (atomically).
void WriteEvalFrames(const std::filesystem::path& path, const std::vector<EvalFrame>& frames);

// The table file of `gcasp eval --json`: one object per category name and
// "mean", each with IoU25, IoU50, IoU75, 5deg2cm, 5deg5cm, 10deg2cm, 10deg5cm
// (0..1) — the layout of the reference fixture's "expected".
std::string MapResultToJson(const MapResult& result);

// A human-readable table of the standard metrics in percent.
std::string MapResultToTable(const MapResult& result);

}  // namespace gcasp
