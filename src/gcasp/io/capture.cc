#include "gcasp/io/capture.h"

#include <algorithm>
#include <cmath>
#include <set>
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

Intrinsics ParseIntrinsics(const json& j, const std::string& where) {
  if (!j.is_object()) throw std::runtime_error(where + " is not an object");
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
  return intrinsics;
}

}  // namespace

CaptureDataset::CaptureDataset(fs::path root) : root_(std::move(root)) {
  const fs::path index = root_ / kIndexFile;
  json j = ReadJsonFile(index);
  try {
    if (!j.is_object()) throw std::runtime_error("top level is not an object");
    std::optional<Intrinsics> default_intrinsics;
    if (j.contains("intrinsics")) default_intrinsics = ParseIntrinsics(j["intrinsics"], "intrinsics");
    if (j.contains("depth_scale_m")) {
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
      const json& f = j["frames"][i];
      const std::string where = "frames[" + std::to_string(i) + "]";
      FrameEntry entry;
      entry.name = f.value("name", std::to_string(i));
      if (!names.insert(entry.name).second) {
        throw std::runtime_error(where + ": duplicate frame name '" + entry.name + "'");
      }
      if (f.contains("intrinsics")) {
        entry.intrinsics = ParseIntrinsics(f["intrinsics"], where + ".intrinsics");
      } else if (default_intrinsics) {
        entry.intrinsics = *default_intrinsics;
      } else {
        throw std::runtime_error(where + ": no intrinsics (top level or per frame)");
      }
      if (!f.contains("depth") || !f["depth"].is_string()) {
        throw std::runtime_error(where + ".depth is missing or not a path");
      }
      if (f.contains("mask") && !f["mask"].is_string()) throw std::runtime_error(where + ".mask is not a path");
      entry.depth = root_ / f["depth"].get<std::string>();
      if (f.contains("mask")) entry.mask = root_ / f["mask"].get<std::string>();
      if (f.contains("color")) entry.color = root_ / f["color"].get<std::string>();
      if (f.contains("instances")) {
        for (size_t k = 0; k < f["instances"].size(); ++k) {
          const json& inst = f["instances"][k];
          const std::string inst_where = where + ".instances[" + std::to_string(k) + "]";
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
          entry.instances.emplace_back(static_cast<int>(id), inst["category"].get<std::string>());
        }
      }
      frames_.push_back(std::move(entry));
    }
  } catch (const json::exception& e) {
    throw std::runtime_error(index.string() + ": " + e.what());
  } catch (const std::runtime_error& e) {
    throw std::runtime_error(index.string() + ": " + e.what());
  }
}

std::string CaptureDataset::Describe() const {
  return "capture at " + root_.string() + " (" + std::to_string(frames_.size()) + " frames)";
}

FrameData CaptureDataset::ReadFrame(size_t index) const {
  const FrameEntry& entry = frames_.at(index);
  FrameData data;
  RgbdFrame& frame = data.frame;
  frame.name = entry.name;
  frame.intrinsics = entry.intrinsics;
  const int w = entry.intrinsics.width, h = entry.intrinsics.height;

  if (!entry.color.empty()) {
    frame.color = ReadColorRgb(entry.color, cv::Size(w, h));
  }
  const cv::Mat depth = ReadImageUnchanged(entry.depth, cv::Size(w, h), "depth image");
  if (depth.type() != CV_16UC1) {
    throw std::runtime_error(entry.depth.string() + ": depth must be 16-bit single channel, got OpenCV type " +
                             std::to_string(depth.type()));
  }
  depth.convertTo(frame.depth_m, CV_32F, depth_scale_m_);

  if (entry.mask.empty()) {
    // No mask: no instances (a detector's masks may be added, detections.h).
    frame.instance_ids = cv::Mat(h, w, CV_32SC1, cv::Scalar(kNoInstance));
    data.problems.push_back(root_.string() + "/" + kIndexFile + ": frame '" + entry.name +
                            "' has no mask (give it one, or a detector's results: gcasp reconstruct --detections)");
    return data;
  }
  const cv::Mat mask = ReadImageUnchanged(entry.mask, cv::Size(w, h), "mask");
  if (mask.channels() != 1 || (mask.depth() != CV_8U && mask.depth() != CV_16U)) {
    throw std::runtime_error(entry.mask.string() + ": mask must be 8- or 16-bit single channel");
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
      data.problems.push_back(index_path.string() + ": frame '" + entry.name + "' instance " +
                              std::to_string(id) + ": unknown category '" + category_name + "'");
      continue;
    }
    if (!ids_in_mask.count(id)) {
      data.problems.push_back(index_path.string() + ": frame '" + entry.name + "' instance " +
                              std::to_string(id) + " does not occur in " + entry.mask.string());
      continue;
    }
    frame.instances.push_back({id, *category, ""});
  }
  for (int id : ids_in_mask) {
    if (!listed.count(id)) {
      data.problems.push_back(entry.mask.string() + ": mask id " + std::to_string(id) +
                              " has no instance entry in " + index_path.string());
    }
  }
  std::sort(frame.instances.begin(), frame.instances.end(),
            [](const auto& a, const auto& b) { return a.instance_id < b.instance_id; });
  for (const std::string& problem : data.problems) LOG(WARNING) << problem;
  return data;
}

}  // namespace gcasp
