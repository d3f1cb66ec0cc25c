#include "gcasp/pipeline/reconstruct_report.h"

#include <algorithm>
#include <nlohmann/json.hpp>
#include <optional>
#include <set>
#include <stdexcept>

#include "gcasp/core/category.h"
#include "gcasp/core/file_lock.h"
#include "gcasp/core/file_util.h"
#include "gcasp/core/json_file.h"
#include "gcasp/core/logging.h"
#include "gcasp/core/output_path.h"
#include "gcasp/core/statistics.h"
#include "gcasp/eval/eval_input.h"
#include "gcasp/pipeline/reconstruct.h"

namespace gcasp {
namespace fs = std::filesystem;
using nlohmann::json;

namespace {

// One frame's result.json as read, with where it lies.
struct FrameFile {
  fs::path dir;  // relative to the output folder
  json result;   // {"ok": false, "error": ...} when unreadable
};

// Defined below: what the report reads of a result, to test that it can.
EvalFrame EvalFrameOf(const json& result);
json ObjectPageJson(const json& object, size_t frame_index);

// The result of `path`, or throws naming the file and what is wrong with
// it. Everything the report takes from a result is read once here, so that
// a field of the wrong type fails this file instead of the whole report.
json ReadFrameResult(const fs::path& path) {
  json result = ReadJsonFile(path);
  try {
    if (const std::optional<std::string> problem = ResultJsonProblem(result)) throw std::runtime_error(*problem);
    if (result["ok"].get<bool>()) EvalFrameOf(result);
    for (const json& o : result["objects"]) {
      ObjectPageJson(o, 0);
      const json timings = o.value("timings_ms", json::object());
      for (const auto& [stage, ms] : timings.items()) ms.get<double>();
    }
    for (const json& n : result.value("no_answer", json::array())) {
      (void)n.value("instance_id", -1);
      (void)n.value("category", "");
      (void)n.value("reason", "");
    }
    (void)result.value("render_ms", 0.0);
    (void)result.value("total_ms", 0.0);
    (void)result.value("error", "");
  } catch (const std::exception& e) {
    throw std::runtime_error(path.string() + ": damaged result (" + e.what() + ")");
  }
  return result;
}

std::vector<FrameFile> ReadFrameResults(const fs::path& output_dir) {
  if (!fs::is_directory(output_dir)) throw std::runtime_error(output_dir.string() + ": not a folder");
  std::vector<FrameFile> frames;
  for (auto it = fs::recursive_directory_iterator(output_dir); it != fs::recursive_directory_iterator(); ++it) {
    // The report's scripts, and the fused scenes (fuse.h): not frames.
    if (it->is_directory() && it.depth() == 0 &&
        (it->path().filename() == "report" || it->path().filename() == "fused")) {
      it.disable_recursion_pending();
      continue;
    }
    if (!it->is_regular_file() || it->path().filename() != "result.json") continue;
    FrameFile f;
    f.dir = fs::relative(it->path().parent_path(), output_dir);
    try {
      f.result = ReadFrameResult(it->path());
    } catch (const std::exception& e) {
      LOG(WARNING) << e.what() << "; the frame counts as failed (gcasp reconstruct redoes it)";
      f.result = {{"name", f.dir.generic_string()},
                  {"ok", false},
                  {"objects", json::array()},
                  {"error", "unreadable result: " + std::string(e.what())}};
    }
    frames.push_back(std::move(f));
  }
  std::sort(frames.begin(), frames.end(), [](const FrameFile& a, const FrameFile& b) {
    return a.result.at("name").get<std::string>() < b.result.at("name").get<std::string>();
  });
  return frames;
}

// The frames of the last run's dataset (reconstruct.h, run.json), or
// nullopt when the folder has no readable run.json (an older run: every
// result counts).
std::optional<std::set<std::string>> RunFrames(const fs::path& output_dir, std::string* settings_key) {
  const fs::path path = output_dir / kRunFile;
  if (!fs::exists(path)) return std::nullopt;
  try {
    const json run = ReadJsonFile(path);
    std::set<std::string> names;
    for (const json& name : run.at("frames")) names.insert(name.get<std::string>());
    *settings_key = run.value("settings_key", "");
    return names;
  } catch (const std::exception& e) {
    LOG(WARNING) << path.string() << ": unreadable (" << e.what() << "); every result.json counts";
    return std::nullopt;
  }
}

// Leaves out the results of frames that are gone from the dataset, and
// says so and how many frames were made with other settings than the last
// run's, in `warnings`.
void KeepFramesOfTheRun(const fs::path& output_dir, std::vector<FrameFile>& frames,
                        std::vector<std::string>& warnings) {
  std::string key;
  const std::optional<std::set<std::string>> names = RunFrames(output_dir, &key);
  if (!names) return;
  std::vector<std::string> gone;
  int other_settings = 0;
  std::vector<FrameFile> kept;
  for (FrameFile& f : frames) {
    const std::string name = f.result.at("name").get<std::string>();
    if (!names->count(name)) {
      gone.push_back(name);
      continue;
    }
    const json& k = f.result.value("settings_key", json());
    if (!key.empty() && k.is_string() && k.get<std::string>() != key) ++other_settings;
    kept.push_back(std::move(f));
  }
  frames = std::move(kept);
  if (!gone.empty()) {
    warnings.push_back(std::to_string(gone.size()) + " result(s) of frames that are not in the dataset any more (" +
                       gone.front() + (gone.size() > 1 ? ", ..." : "") + ") are left out");
  }
  if (other_settings > 0) {
    warnings.push_back(std::to_string(other_settings) + " of " + std::to_string(frames.size()) +
                       " frames were made with other settings than the last run's; rerun that gcasp reconstruct "
                       "command (all shards) to redo them");
  }
}

Eigen::Matrix4d MatrixFromJson(const json& rows) {
  Eigen::Matrix4d m;
  for (int r = 0; r < 4; ++r)
    for (int c = 0; c < 4; ++c) m(r, c) = rows.at(r).at(c).get<double>();
  return m;
}

Eigen::Vector3d VectorFromJson(const json& v) {
  return {v.at(0).get<double>(), v.at(1).get<double>(), v.at(2).get<double>()};
}

EvalFrame EvalFrameOf(const json& result) {
  EvalFrame frame;
  frame.name = result.at("name").get<std::string>();
  for (const json& gt : result.value("ground_truth", json::array())) {
    frame.gt_categories.push_back(ParseCategory(gt.at("category").get<std::string>()));
    frame.gt_camera_from_object.push_back(MatrixFromJson(gt.at("camera_from_object")));
    frame.gt_sizes.push_back(VectorFromJson(gt.at("nocs_size")));
    frame.gt_handle_visible.push_back(gt.value("handle_visible", true));
  }
  for (const json& o : result.at("objects")) {
    if (!o.contains("camera_from_object")) continue;
    frame.pred_categories.push_back(ParseCategory(o.at("category").get<std::string>()));
    frame.pred_camera_from_object.push_back(MatrixFromJson(o.at("camera_from_object")));
    frame.pred_sizes.push_back(VectorFromJson(o.at("nocs_size")));
    frame.pred_scores.push_back(o.value("score", 1.0));
  }
  return frame;
}

// The QA order: failed frames first, then the share of pixels within 2 cm
// (none measured counts as 0), then the depth error, largest first.
bool WorseQa(const json& a, const json& b) {
  if (a.value("ok", false) != b.value("ok", false)) return !a.value("ok", false);
  auto within = [](const json& r) {
    const json& f = r.value("frame", json::object());
    return f.contains("within_2cm") && f["within_2cm"].is_number() ? f["within_2cm"].get<double>() : 0.0;
  };
  auto mae = [](const json& r) {
    const json& f = r.value("frame", json::object());
    return f.contains("depth_mae_m") && f["depth_mae_m"].is_number() ? f["depth_mae_m"].get<double>() : 1e9;
  };
  if (within(a) != within(b)) return within(a) < within(b);
  return mae(a) > mae(b);
}

std::string Base64(const std::string& bytes) {
  static const char* kAlphabet = "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/";
  std::string out;
  out.reserve((bytes.size() + 2) / 3 * 4);
  for (size_t i = 0; i < bytes.size(); i += 3) {
    const uint32_t b0 = static_cast<unsigned char>(bytes[i]);
    const uint32_t b1 = i + 1 < bytes.size() ? static_cast<unsigned char>(bytes[i + 1]) : 0;
    const uint32_t b2 = i + 2 < bytes.size() ? static_cast<unsigned char>(bytes[i + 2]) : 0;
    const uint32_t v = (b0 << 16) | (b1 << 8) | b2;
    out += kAlphabet[(v >> 18) & 63];
    out += kAlphabet[(v >> 12) & 63];
    out += i + 1 < bytes.size() ? kAlphabet[(v >> 6) & 63] : '=';
    out += i + 2 < bytes.size() ? kAlphabet[v & 63] : '=';
  }
  return out;
}

// <dir>/scene.glb.js for the page's 3D view, unless it is newer than the glb.
// Only the report writes it, under the report's lock: what a killed report
// left of it goes.
bool WriteSceneScript(const fs::path& dir, const std::string& name) {
  const fs::path glb = dir / "scene.glb", script = dir / "scene.glb.js";
  RemoveStaleTemporaries(dir, "scene.glb.tmp");
  if (!fs::exists(glb)) return false;
  if (fs::exists(script) && fs::last_write_time(script) >= fs::last_write_time(glb)) return true;
  WriteTextAtomically(script,
                      "window.gcaspSceneLoaded(" + json(name).dump() + ", \"" + Base64(ReadTextFile(glb)) + "\");\n");
  return true;
}

// JSON for a <script> element: "</" cannot end it early.
std::string ScriptSafe(const std::string& text) {
  std::string out;
  out.reserve(text.size());
  for (size_t i = 0; i < text.size(); ++i) {
    if (text[i] == '<' && i + 1 < text.size() && text[i + 1] == '/') {
      out += "<\\/";
      ++i;
    } else {
      out += text[i];
    }
  }
  return out;
}

std::string HtmlEscape(const std::string& text) {
  std::string out;
  for (char c : text) {
    switch (c) {
      case '<':
        out += "&lt;";
        break;
      case '>':
        out += "&gt;";
        break;
      case '&':
        out += "&amp;";
        break;
      case '"':
        out += "&quot;";
        break;
      default:
        out += c;
    }
  }
  return out;
}

constexpr const char* kStyle = R"(
body { font: 14px system-ui, sans-serif; margin: 1.5em; color: #222; }
table { border-collapse: collapse; margin: 0.5em 0 1.5em; }
th, td { border-bottom: 1px solid #ddd; padding: 3px 8px; text-align: right; }
th { cursor: pointer; background: #f3f3f3; position: sticky; top: 0; }
th[data-order=asc]::after { content: " \25B2"; } th[data-order=desc]::after { content: " \25BC"; }
td:nth-child(2), td:last-child { text-align: left; }
tr.failed td { background: #fde2e2; } tr.selected td { background: #e2ecfd; }
tbody tr { cursor: pointer; }
img.thumb { height: 72px; display: block; }
#view-canvas { width: 720px; height: 540px; background: #20242a; color: #ddd; }
.note { color: #666; }
)";

// Records uncaught errors and console.error calls in <body data-errors>,
// so that a test reading the page's DOM sees them.
constexpr const char* kErrorRecorder = R"(<script>
(function () {
  const record = (text) => { document.body.dataset.errors = (document.body.dataset.errors || '') + text + '; '; };
  window.addEventListener('error', (e) => record(e.message));
  const original = console.error;
  console.error = (...args) => { record(args.join(' ')); original.apply(console, args); };
})();
</script>
)";

std::string PageHtml(const std::string& title, const json& data) {
  return "<!doctype html>\n<html lang=\"en\"><head><meta "
         "charset=\"utf-8\">\n<title>" +
         HtmlEscape(title) + "</title>\n<style>" + kStyle + "</style></head>\n<body>\n<h1>" + HtmlEscape(title) +
         "</h1>\n" + kErrorRecorder +
         "<p id=\"summary\"></p>\n<h2>3D view: <span "
         "id=\"view-title\"></span></h2>\n"
         "<p class=\"note\">Drag to orbit, scroll to zoom; click a frame or "
         "object row to show its scene.</p>\n"
         "<div id=\"view-canvas\"></div>\n"
         "<h2>Frames (worst depth agreement first)</h2>\n<table "
         "id=\"frames\"><thead><tr><th>QA rank</th><th>frame</th>"
         "<th>overlay</th><th>depth residual</th><th>objects</th><th>no "
         "answer</th><th>depth MAE mm</th>"
         "<th>&le;1 cm %</th><th>&le;2 cm %</th><th>&le;5 cm "
         "%</th><th>silhouette IoU</th><th>ms</th>"
         "<th>problems</th></tr></thead><tbody></tbody></table>\n"
         "<h2>Objects (found ones least sure first)</h2>\n<table "
         "id=\"objects\"><thead><tr><th>frame</th><th>object</th><th>category</"
         "th><th>mask (found: class probability)</th>"
         "<th>score</th><th>size cm</th><th>depth MAE mm</th><th>&le;1 cm "
         "%</th><th>&le;2 cm %</th>"
         "<th>&le;5 cm %</th><th>silhouette IoU</th><th>ms segment / shape / "
         "pose / refine / mesh</th></tr></thead>"
         "<tbody></tbody></table>\n"
         "<div id=\"fused-section\"><h2>Fused scenes (reconstruct --fuse; worst agreement first)</h2>\n"
         "<table id=\"fused\"><thead><tr><th>scene</th><th>frame</th><th>fused overlay</th>"
         "<th>fused depth residual</th><th>fused &le;2 cm %</th><th>frame's own &le;2 cm %</th>"
         "<th>camera error mm / &deg;</th><th>objects</th></tr></thead><tbody></tbody></table></div>\n"
         "<script id=\"report-data\" "
         "type=\"application/json\">" +
         ScriptSafe(data.dump()) +
         "</script>\n<script src=\"report/viewer.js\"></script>\n<script "
         "src=\"report/report.js\"></script>\n"
         "</body></html>\n";
}

}  // namespace

namespace {

// Copies the agreement numbers of `from` (a result's "frame" or object).
void CopyAgreement(const json& from, json& to) {
  for (const char* key : {"depth_mae_m", "within_1cm", "within_2cm", "within_5cm", "silhouette_iou"}) {
    to[key] = from.contains(key) ? from[key] : json(nullptr);
  }
}

// An object's row of the page, in the frame of index `frame_index`.
json ObjectPageJson(const json& o, size_t frame_index) {
  json object = {{"frame_index", frame_index},
                 {"name", o.value("name", "")},
                 {"category", o.value("category", "")},
                 {"score", o.value("score", 0.0)},
                 {"mask_source", o.value("mask_source", "given")},
                 {"mask_score", o.value("mask_score", 1.0)},
                 {"size_m", o.value("size_m", json(nullptr))},
                 {"timings_ms", o.value("timings_ms", json::object())}};
  CopyAgreement(o, object);
  return object;
}

// The fused scenes' frames (OUT/fused/**/scene.json, fuse.h), worst
// agreement with their depth first, each with its frame's own agreement
// (from `frames`) beside it. A scene.json that cannot be read is a warning.
json FusedPageData(const fs::path& output_dir, const std::vector<FrameFile>& frames,
                   std::vector<std::string>& warnings) {
  json rows = json::array();
  const fs::path root = output_dir / "fused";
  if (!fs::is_directory(root)) return rows;
  std::map<std::string, double> own_within_2cm;
  for (const FrameFile& f : frames) {
    const json& agreement = f.result.value("frame", json::object());
    if (agreement.contains("within_2cm") && agreement["within_2cm"].is_number()) {
      own_within_2cm[f.result.at("name").get<std::string>()] = agreement["within_2cm"].get<double>();
    }
  }
  for (const auto& entry : fs::recursive_directory_iterator(root)) {
    if (!entry.is_regular_file() || entry.path().filename() != "scene.json") continue;
    try {
      const json scene = ReadJsonFile(entry.path());
      std::string folder = fs::relative(entry.path().parent_path(), root).generic_string();
      if (folder == ".") folder = "capture";
      std::vector<std::string> categories;
      for (const json& o : scene.at("objects")) categories.push_back(o.at("category").get<std::string>());
      for (const json& f : scene.at("frames")) {
        const std::string name = f.at("name").get<std::string>();
        const json agreement = f.value("agreement", json::object());
        json row = {{"scene", folder},
                    {"frame", name},
                    {"dir", UrlEncodePath(("fused" / FrameOutputPath(name)).generic_string())},
                    {"within_2cm", agreement.value("within_2cm", json(nullptr))},
                    {"own_within_2cm", own_within_2cm.count(name) ? json(own_within_2cm[name]) : json(nullptr)},
                    {"camera_error", f.value("camera_error", json(nullptr))},
                    {"objects", categories}};
        rows.push_back(row);
      }
    } catch (const std::exception& e) {
      warnings.push_back(entry.path().string() + ": unreadable fused scene (" + e.what() + "), left out");
    }
  }
  std::stable_sort(rows.begin(), rows.end(), [](const json& a, const json& b) {
    const auto within = [](const json& r) { return r["within_2cm"].is_number() ? r["within_2cm"].get<double>() : 0.0; };
    return within(a) < within(b);
  });
  return rows;
}

// The page's data: frames worst QA first (with their directory and QA
// rank), every estimated object with its frame's index in that order.
json PageData(const std::vector<FrameFile>& frames, const fs::path& output_dir, bool write_scenes) {
  std::vector<size_t> order(frames.size());
  for (size_t i = 0; i < order.size(); ++i) order[i] = i;
  std::stable_sort(order.begin(), order.end(),
                   [&](size_t a, size_t b) { return WorseQa(frames[a].result, frames[b].result); });
  json page_frames = json::array(), page_objects = json::array();
  for (size_t rank = 0; rank < order.size(); ++rank) {
    const FrameFile& f = frames[order[rank]];
    const json& r = f.result;
    const bool ok = r.value("ok", false);
    json frame = {{"name", r.at("name")},
                  {"dir", UrlEncodePath(f.dir.generic_string())},  // for links: a name may hold # or ?
                  {"ok", ok},
                  {"qa_rank", rank + 1},
                  {"num_objects", r.at("objects").size()},
                  {"num_no_answer", r.value("no_answer", json::array()).size()},
                  {"total_ms", r.value("total_ms", 0.0)},
                  {"error", r.value("error", "")},
                  {"problems", r.value("problems", json::array())}};
    CopyAgreement(r.value("frame", json::object()), frame);
    frame["has_glb"] = ok && write_scenes && WriteSceneScript(output_dir / f.dir, r.at("name").get<std::string>());
    for (const json& o : r.at("objects")) page_objects.push_back(ObjectPageJson(o, rank));
    page_frames.push_back(frame);
  }
  // Objects whose masks were found: the least sure first, for QA.
  std::stable_sort(page_objects.begin(), page_objects.end(), [](const json& a, const json& b) {
    const bool fa = a.at("mask_source") == "found", fb = b.at("mask_source") == "found";
    if (fa != fb) return fa;
    return fa && a.at("mask_score").get<double>() < b.at("mask_score").get<double>();
  });
  return {{"frames", page_frames}, {"objects", page_objects}};
}

void CopyScript(const fs::path& from, const fs::path& to) {
  if (!fs::exists(from)) {
    throw std::runtime_error(from.string() +
                             ": the report's script is missing (set "
                             "GCASP_ASSETS to the assets folder)");
  }
  WriteTextAtomically(to, ReadTextFile(from));
}

}  // namespace

ReconstructionReport WriteReconstructionReport(const fs::path& output_dir, const ReconstructionReportOptions& options) {
  // One report writer at a time, which may then remove what a killed one left.
  const FileLock lock = FileLock::Lock(output_dir / ".report.lock");
  RemoveStaleTemporaries(output_dir);
  std::vector<FrameFile> frames = ReadFrameResults(output_dir);
  ReconstructionReport report;
  KeepFramesOfTheRun(output_dir, frames, report.warnings);
  for (const std::string& w : report.warnings) LOG(WARNING) << output_dir.string() << ": " << w;
  report.num_frames = static_cast<int>(frames.size());
  std::map<std::string, std::vector<double>> stage_ms;
  std::vector<EvalFrame> predictions;
  json summary_frames = json::array();
  for (const FrameFile& f : frames) {
    const json& r = f.result;
    const std::string name = r.at("name").get<std::string>();
    const bool ok = r.value("ok", false);
    json entry = {{"name", name}, {"ok", ok}, {"num_objects", r.at("objects").size()}};
    if (!ok) {
      ++report.num_failed_frames;
      report.failures.push_back(name + ": " + r.value("error", "failed"));
      entry["error"] = r.value("error", "failed");
      summary_frames.push_back(entry);
      continue;
    }
    CopyAgreement(r.value("frame", json::object()), entry);
    summary_frames.push_back(entry);
    try {
      predictions.push_back(EvalFrameOf(r));
    } catch (const std::exception& e) {
      report.failures.push_back(name + ": result.json has a malformed object or ground truth (" + e.what() + ")");
    }
    for (const json& o : r.at("objects")) {
      ++report.num_objects;
      const json timings = o.value("timings_ms", json::object());
      for (const auto& [stage, ms] : timings.items()) stage_ms[stage].push_back(ms.get<double>());
    }
    for (const json& n : r.value("no_answer", json::array())) {
      ++report.num_no_answer;
      report.failures.push_back(name + " instance " + std::to_string(n.value("instance_id", -1)) + " (" +
                                n.value("category", "") + "): " + n.value("reason", ""));
    }
    stage_ms["render"].push_back(r.value("render_ms", 0.0));
    stage_ms["total"].push_back(r.value("total_ms", 0.0));
  }
  for (const auto& [stage, values] : stage_ms) report.median_ms[stage] = Median(values);

  WriteEvalFrames(output_dir / "predictions.json", predictions);
  const json summary = {{"format", "gcasp-reconstruction-summary/1"},
                        {"num_frames", report.num_frames},
                        {"num_failed_frames", report.num_failed_frames},
                        {"num_objects", report.num_objects},
                        {"num_no_answer", report.num_no_answer},
                        {"failures", report.failures},
                        {"warnings", report.warnings},
                        {"median_ms", report.median_ms},
                        {"frames", summary_frames}};
  WriteTextAtomically(output_dir / "summary.json", summary.dump(1) + "\n");
  if (!options.write_html) return report;

  CopyScript(options.assets_dir / "viewer.js", output_dir / "report" / "viewer.js");
  CopyScript(options.assets_dir / "report.js", output_dir / "report" / "report.js");
  json data = PageData(frames, output_dir, true);
  std::vector<std::string> fused_warnings;
  data["fused"] = FusedPageData(output_dir, frames, fused_warnings);
  char line[256];
  std::snprintf(line, sizeof(line),
                "%d frames (%d failed), %d objects estimated, %d without an "
                "answer; median %.0f ms per frame.",
                report.num_frames, report.num_failed_frames, report.num_objects, report.num_no_answer,
                report.median_ms.count("total") ? report.median_ms.at("total") : 0.0);
  data["summary_line"] = line;
  for (const std::string& w : report.warnings)
    data["summary_line"] = data["summary_line"].get<std::string>() + " " + w + ".";
  for (const std::string& w : fused_warnings) {
    LOG(WARNING) << w;
    data["summary_line"] = data["summary_line"].get<std::string>() + " " + w + ".";
  }
  const std::string title =
      options.title.empty() ? "gcasp reconstruct: " + fs::absolute(output_dir).lexically_normal().filename().string()
                            : options.title;
  WriteTextAtomically(output_dir / "index.html", PageHtml(title, data));
  return report;
}

}  // namespace gcasp
