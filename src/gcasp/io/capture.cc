#include "gcasp/io/capture.h"

#include <algorithm>
#include <cmath>
#include <map>
#include <optional>
#include <set>
#include <sstream>
#include <stdexcept>

#include <nlohmann/json.hpp>
#include <opencv2/core.hpp>

#include "gcasp/core/file_util.h"
#include "gcasp/core/json_file.h"
#include "gcasp/core/json_number.h"
#include "gcasp/core/logging.h"
#include "gcasp/io/image_io.h"

namespace gcasp {
namespace fs = std::filesystem;
namespace {

using nlohmann::json;

std::string FormatNumber(double v) {
  std::ostringstream out;
  out << v;
  return out.str();
}

void CheckIntrinsicsFitImage(const Intrinsics& k, const std::string& where);

const std::vector<std::string> kTopKeys = {"intrinsics", "depth_scale_m", "mask_background", "frames"};
const std::vector<std::string> kFrameKeys = {
    "name", "color", "depth", "mask", "instances", "intrinsics", "world_from_camera"};
const std::vector<std::string> kInstanceKeys = {"id", "category"};
const std::vector<std::string> kIntrinsicsKeys = {"width", "height", "fx", "fy", "cx", "cy"};

// A 4x4 rigid transform written as 4 rows of 4 numbers, metres: a rotation
// (to 1e-3), no scale, bottom row 0 0 0 1.
Sim3d ParseRigidPose(const json& j, const std::string& where) {
  if (!j.is_array() || j.size() != 4) throw std::runtime_error(where + " is not 4 rows of 4 numbers");
  Eigen::Matrix4d m;
  for (int r = 0; r < 4; ++r) {
    if (!j[r].is_array() || j[r].size() != 4) throw std::runtime_error(where + " is not 4 rows of 4 numbers");
    for (int c = 0; c < 4; ++c) {
      if (!j[r][c].is_number())
        throw std::runtime_error(where + "[" + std::to_string(r) + "][" + std::to_string(c) + "] is not a number");
      m(r, c) = j[r][c].get<double>();
    }
  }
  Sim3d pose;
  try {
    pose = Sim3d::FromMatrix(m, 1e-3);
  } catch (const std::invalid_argument& e) {
    throw std::runtime_error(where + " is not a rigid transform: " + e.what());
  }
  if (std::abs(pose.scale - 1.0) > 1e-3) {
    throw std::runtime_error(where + " scales by " + FormatNumber(pose.scale) +
                             " (a camera pose is rigid: rotation and translation in metres)");
  }
  pose.scale = 1.0;
  return pose;
}

Intrinsics ParseIntrinsics(const json& j, const std::string& where, std::vector<std::string>& warnings) {
  if (!j.is_object()) throw std::runtime_error(where + " is not an object");
  for (std::string& w : UnknownKeyProblems(j, kIntrinsicsKeys, std::string(CaptureDataset::kIndexFile) + " " + where))
    warnings.push_back(std::move(w));
  Intrinsics intrinsics;
  auto number = [&](const char* key) {
    if (!j.contains(key) || !j[key].is_number()) {
      throw std::runtime_error(where + "." + key + " is missing or not a number");
    }
    return j[key].get<double>();
  };
  auto integer = [&](const char* key) {
    number(key);
    return JsonInteger<int>(j[key], where + "." + key);
  };
  intrinsics.width = integer("width");
  intrinsics.height = integer("height");
  intrinsics.fx = number("fx");
  intrinsics.fy = number("fy");
  intrinsics.cx = number("cx");
  intrinsics.cy = number("cy");
  try {
    intrinsics.Check();
  } catch (const std::invalid_argument& e) {
    throw std::runtime_error(where + ": " + e.what());
  }
  CheckIntrinsicsFitImage(intrinsics, where);
  return intrinsics;
}

// Throws naming the field when the intrinsics cannot be those of the image
// (capture.h): values swapped, in the wrong unit, or of another resolution.
void CheckIntrinsicsFitImage(const Intrinsics& k, const std::string& where) {
  const auto fail = [&](const std::string& what) { throw std::runtime_error(where + "." + what); };
  const std::string size = " (the image is " + std::to_string(k.width) + "x" + std::to_string(k.height) + ")";
  if (k.cx < 0.0 || k.cx > k.width) fail("cx = " + FormatNumber(k.cx) + " is outside the image" + size);
  if (k.cy < 0.0 || k.cy > k.height) fail("cy = " + FormatNumber(k.cy) + " is outside the image" + size);
  for (const auto& [name, f] : {std::pair{"fx", k.fx}, std::pair{"fy", k.fy}}) {
    if (f < 0.1 * k.width || f > 10.0 * k.width) {
      fail(std::string(name) + " = " + FormatNumber(f) + " px is not a focal length of this image" + size +
           ": expected 0.1 to 10 times its width");
    }
  }
  if (k.fx > 2.0 * k.fy || k.fy > 2.0 * k.fx) {
    fail("fx = " + FormatNumber(k.fx) + " and fy = " + FormatNumber(k.fy) + " differ by more than a factor of 2");
  }
}

}  // namespace

CaptureDataset::CaptureDataset(fs::path root) : root_(std::move(root)) {
  const fs::path index = root_ / kIndexFile;
  json j = ReadJsonFile(index);
  try {
    if (!j.is_object()) throw std::runtime_error("top level is not an object");
    warnings_ = UnknownKeyProblems(j, kTopKeys, kIndexFile);
    std::optional<Intrinsics> default_intrinsics;
    if (j.contains("intrinsics")) default_intrinsics = ParseIntrinsics(j["intrinsics"], "intrinsics", warnings_);
    if (j.contains("depth_scale_m")) {
      if (!j["depth_scale_m"].is_number()) throw std::runtime_error("depth_scale_m is not a number");
      depth_scale_m_ = j["depth_scale_m"].get<double>();
      if (!std::isfinite(depth_scale_m_) || depth_scale_m_ <= 0.0) {
        throw std::runtime_error("depth_scale_m must be finite and > 0");
      }
    }
    if (j.contains("mask_background")) mask_background_ = JsonInteger<int>(j["mask_background"], "mask_background");
    if (!j.contains("frames") || !j["frames"].is_array()) {
      throw std::runtime_error("'frames' is missing or not an array");
    }
    std::set<std::string> names;
    for (size_t i = 0; i < j["frames"].size(); ++i) {
      frames_.push_back(ParseFrame(j["frames"][i], i, default_intrinsics));
      if (!names.insert(frames_.back().name).second) {
        throw std::runtime_error("frames[" + std::to_string(i) + "]: duplicate frame name '" + frames_.back().name +
                                 "'");
      }
    }
  } catch (const std::exception& e) {
    // The unknown keys first: a typo'd key is often why a required one is missing.
    for (const std::string& w : warnings_) LOG(WARNING) << root_.string() << "/" << w;
    throw std::runtime_error(index.string() + ": " + e.what());
  }
  for (const std::string& w : warnings_) LOG(WARNING) << root_.string() << "/" << w;
}

CaptureDataset::FrameEntry CaptureDataset::ParseFrame(const json& f, size_t i,
                                                      const std::optional<Intrinsics>& default_intrinsics) {
  const std::string where = "frames[" + std::to_string(i) + "]";
  if (!f.is_object()) throw std::runtime_error(where + " is not an object");
  for (std::string& w : UnknownKeyProblems(f, kFrameKeys, std::string(kIndexFile) + " " + where))
    warnings_.push_back(std::move(w));
  FrameEntry entry;
  entry.json = f.dump();
  if (f.contains("name") && !f["name"].is_string()) throw std::runtime_error(where + ".name is not a text");
  entry.name = f.value("name", std::to_string(i));
  if (entry.name.empty())
    throw std::runtime_error(where + ".name is empty (leave it out to name the frame " + std::to_string(i) + ")");
  if (f.contains("intrinsics")) {
    entry.intrinsics = ParseIntrinsics(f["intrinsics"], where + ".intrinsics", warnings_);
  } else if (default_intrinsics) {
    entry.intrinsics = *default_intrinsics;
  } else {
    throw std::runtime_error(where + ": no intrinsics (top level or per frame)");
  }
  if (!f.contains("depth") || !f["depth"].is_string()) {
    throw std::runtime_error(where + ".depth is missing or not a path");
  }
  for (const char* key : {"mask", "color"}) {
    if (f.contains(key) && !f[key].is_string()) throw std::runtime_error(where + "." + key + " is not a path");
  }
  entry.depth = root_ / f["depth"].get<std::string>();
  if (f.contains("mask")) entry.mask = root_ / f["mask"].get<std::string>();
  if (f.contains("color")) entry.color = root_ / f["color"].get<std::string>();
  if (f.contains("world_from_camera")) {
    entry.world_from_camera = ParseRigidPose(f["world_from_camera"], where + ".world_from_camera");
  }
  if (!f.contains("instances")) return entry;
  if (!f["instances"].is_array()) throw std::runtime_error(where + ".instances is not a list");
  std::map<int, size_t> listed;  // id -> index of its first entry
  for (size_t k = 0; k < f["instances"].size(); ++k) {
    const json& inst = f["instances"][k];
    const std::string inst_where = where + ".instances[" + std::to_string(k) + "]";
    for (std::string& w : UnknownKeyProblems(inst, kInstanceKeys, std::string(kIndexFile) + " " + inst_where))
      warnings_.push_back(std::move(w));
    if (!inst.contains("id") || !inst["id"].is_number_integer()) {
      throw std::runtime_error(inst_where + ".id is missing or not an integer");
    }
    if (!inst.contains("category") || !inst["category"].is_string()) {
      throw std::runtime_error(inst_where + ".category is missing or not a string");
    }
    const int64_t id = inst["id"].get<int64_t>();
    if (id < 0 || id > 65535) {
      throw std::runtime_error(inst_where + ".id = " + inst["id"].dump() + " is outside 0..65535");
    }
    const auto [first, inserted] = listed.emplace(static_cast<int>(id), k);
    if (!inserted && entry.error.empty()) {
      // One mask region cannot be two objects: the frame is refused, the others go on.
      entry.error = (root_ / kIndexFile).string() + ": " + inst_where + ".id " + std::to_string(id) +
                    " is listed twice (also " + where + ".instances[" + std::to_string(first->second) +
                    "]); give each mask id one entry";
    }
    entry.instances.emplace_back(static_cast<int>(id), inst["category"].get<std::string>());
  }
  return entry;
}

void CaptureDataset::CheckDepthUnits(const FrameEntry& entry, const cv::Mat& depth) const {
  std::vector<uint16_t> valid;
  valid.reserve(depth.total());
  for (int v = 0; v < depth.rows; ++v) {
    const uint16_t* row = depth.ptr<uint16_t>(v);
    for (int u = 0; u < depth.cols; ++u)
      if (row[u] > 0) valid.push_back(row[u]);
  }
  if (valid.empty()) throw std::runtime_error(entry.depth.string() + ": every depth pixel is 0 (no valid depth)");
  std::nth_element(valid.begin(), valid.begin() + valid.size() / 2, valid.end());
  const double median_units = valid[valid.size() / 2], median_m = median_units * depth_scale_m_;
  if (median_m >= kPlausibleDepthM[0] && median_m <= kPlausibleDepthM[1]) return;
  // The power of ten that puts the median nearest 1 m: millimetres give 0.001.
  const double suggested = std::pow(10.0, std::round(std::log10(1.0 / median_units)));
  throw std::runtime_error(entry.depth.string() + ": the median depth is " + FormatNumber(median_m) +
                           " m with depth_scale_m = " + FormatNumber(depth_scale_m_) + " (outside " +
                           FormatNumber(kPlausibleDepthM[0]) + " to " + FormatNumber(kPlausibleDepthM[1]) +
                           " m): fix depth_scale_m in " + (root_ / kIndexFile).string() + " (metres per depth unit; " +
                           FormatNumber(suggested) + " would put it at " + FormatNumber(median_units * suggested) +
                           " m)");
}

std::string CaptureDataset::FrameFingerprint(size_t index) const {
  const FrameEntry& entry = frames_.at(index);
  std::vector<fs::path> files = {entry.depth};
  if (!entry.color.empty()) files.push_back(entry.color);
  if (!entry.mask.empty()) files.push_back(entry.mask);
  return FilesFingerprint(files) + "entry " + entry.json + "\ndepth_scale_m " + FormatNumber(depth_scale_m_) +
         " mask_background " + std::to_string(mask_background_) + " intrinsics " +
         json({entry.intrinsics.width, entry.intrinsics.height, entry.intrinsics.fx, entry.intrinsics.fy,
               entry.intrinsics.cx, entry.intrinsics.cy})
             .dump() +
         "\n";
}

std::string CaptureDataset::Describe() const {
  return "capture at " + root_.string() + " (" + std::to_string(frames_.size()) + " frames)";
}

FrameData CaptureDataset::ReadFrame(size_t index) const {
  const FrameEntry& entry = frames_.at(index);
  if (!entry.error.empty()) throw std::runtime_error(entry.error);
  FrameData data;
  RgbdFrame& frame = data.frame;
  frame.name = entry.name;
  frame.intrinsics = entry.intrinsics;
  data.world_from_camera = entry.world_from_camera;
  const int w = entry.intrinsics.width, h = entry.intrinsics.height;

  if (!entry.color.empty()) {
    frame.color = ReadColorRgb(entry.color, cv::Size(w, h));
  }
  const cv::Mat depth = ReadImageUnchanged(entry.depth, cv::Size(w, h), "depth image");
  if (depth.type() != CV_16UC1) {
    throw std::runtime_error(entry.depth.string() + ": depth must be 16-bit 1-channel (a uint16 PNG), got " +
                             ImageTypeName(depth.type()));
  }
  depth.convertTo(frame.depth_m, CV_32F, depth_scale_m_);
  CheckDepthUnits(entry, depth);

  if (entry.mask.empty()) {
    // No mask: no instances (a detector's masks may be added, detections.h).
    frame.instance_ids = cv::Mat(h, w, CV_32SC1, cv::Scalar(kNoInstance));
    data.problems.push_back(root_.string() + "/" + kIndexFile + ": frame '" + entry.name +
                            "' has no mask (give it one, or a detector's results: gcasp reconstruct --detections)");
    return data;
  }
  const cv::Mat mask = ReadImageUnchanged(entry.mask, cv::Size(w, h), "mask");
  if (mask.channels() != 1 || (mask.depth() != CV_8U && mask.depth() != CV_16U)) {
    throw std::runtime_error(entry.mask.string() + ": mask must be 8- or 16-bit 1-channel, got " +
                             ImageTypeName(mask.type()));
  }
  mask.convertTo(frame.instance_ids, CV_32S);
  frame.instance_ids.setTo(kNoInstance, frame.instance_ids == mask_background_);

  std::set<int> ids_in_mask;
  for (int v = 0; v < h; ++v) {
    const int32_t* row = frame.instance_ids.ptr<int32_t>(v);
    for (int u = 0; u < w; ++u) {
      if (row[u] != kNoInstance) ids_in_mask.insert(row[u]);
    }
  }
  const fs::path index_path = root_ / kIndexFile;
  std::set<int> listed;
  for (const auto& [id, category_name] : entry.instances) {
    listed.insert(id);
    const auto category = CategoryFromName(category_name);
    if (!category) {
      data.problems.push_back(index_path.string() + ": frame '" + entry.name + "' instance " + std::to_string(id) +
                              ": unknown category '" + category_name + "'");
      continue;
    }
    if (!ids_in_mask.count(id)) {
      data.problems.push_back(index_path.string() + ": frame '" + entry.name + "' instance " + std::to_string(id) +
                              " does not occur in " + entry.mask.string());
      continue;
    }
    frame.instances.push_back({id, *category, ""});
  }
  for (int id : ids_in_mask) {
    if (!listed.count(id)) {
      data.problems.push_back(entry.mask.string() + ": mask id " + std::to_string(id) + " has no instance entry in " +
                              index_path.string());
    }
  }
  std::sort(frame.instances.begin(), frame.instances.end(),
            [](const auto& a, const auto& b) { return a.instance_id < b.instance_id; });
  for (const std::string& problem : data.problems) LOG(WARNING) << problem;
  return data;
}

}  // namespace gcasp
