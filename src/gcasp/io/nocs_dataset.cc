#include "gcasp/io/nocs_dataset.h"

#include <algorithm>
#include <fstream>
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

constexpr int kNocsBackgroundId = 255;
constexpr double kMetresPerMillimetre = 1e-3;
// CAMERA's object-only depth encodes "no surface" as 32001 mm.
constexpr int kCameraNoDepthMillimetres = 32001;

// "CAMERA/val/00000/0000" -> {"CAMERA", "val", "00000", "0000"}.
struct FrameNameParts {
  std::string part, split, scene, frame;
};

FrameNameParts SplitFrameName(const std::string& name) {
  const fs::path p(name);
  std::vector<std::string> parts;
  for (const auto& component : p) parts.push_back(component.string());
  if (parts.size() != 4) {
    throw std::runtime_error("NOCS frame name '" + name + "' is not <CAMERA|Real>/<split>/<scene>/<frame>");
  }
  return {parts[0], parts[1], parts[2], parts[3]};
}

cv::Mat ToMetres(const cv::Mat& millimetres_u16) {
  cv::Mat metres;
  millimetres_u16.convertTo(metres, CV_32F, kMetresPerMillimetre);
  return metres;
}

// Assigns each ground-truth entry of `gt` the instance id it describes.
std::vector<int> GroundTruthInstanceIds(const nlohmann::json& gt, size_t num_entries,
                                        const std::vector<NocsMetaEntry>& meta, const std::set<int>& ids_in_mask,
                                        const fs::path& gt_path) {
  std::vector<int> ids(num_entries, kNoInstance);
  if (gt.contains("instance_ids")) {
    const auto& list = gt["instance_ids"];
    if (!list.is_array() || list.size() != num_entries) {
      throw std::runtime_error(gt_path.string() + ": instance_ids does not match gt_class_ids");
    }
    for (size_t k = 0; k < num_entries; ++k) {
      ids[k] = JsonInteger<int>(list[k], "instance_ids[" + std::to_string(k) + "]");
    }
    return ids;
  }
  if (gt.contains("obj_list") && gt["obj_list"].is_array() && gt["obj_list"].size() == num_entries) {
    for (size_t k = 0; k < num_entries; ++k) {
      const std::string model = gt["obj_list"][k].get<std::string>();
      for (const NocsMetaEntry& entry : meta) {
        if (entry.model == model) ids[k] = entry.instance_id;
      }
    }
    return ids;
  }
  // NOCS order: the annotated instances present in the mask, by id.
  std::vector<int> annotated;
  for (const NocsMetaEntry& entry : meta) {
    if (entry.class_id != 0 && ids_in_mask.count(entry.instance_id)) {
      annotated.push_back(entry.instance_id);
    }
  }
  std::sort(annotated.begin(), annotated.end());
  if (annotated.size() == num_entries) ids.assign(annotated.begin(), annotated.end());
  return ids;
}

}  // namespace

std::vector<NocsMetaEntry> ReadNocsMeta(const fs::path& path, std::vector<std::string>* problems) {
  std::ifstream in(path);
  if (!in) throw std::runtime_error(path.string() + ": cannot open meta file");
  std::vector<NocsMetaEntry> entries;
  std::string line;
  int line_number = 0;
  while (std::getline(in, line)) {
    ++line_number;
    if (line.find_first_not_of(" \t\r") == std::string::npos) continue;
    std::istringstream fields(line);
    NocsMetaEntry entry;
    std::string first, second;
    if (!(fields >> entry.instance_id >> entry.class_id >> first)) {
      problems->push_back(path.string() + ":" + std::to_string(line_number) + ": cannot parse meta line '" + line +
                          "'");
      continue;
    }
    entry.model = (fields >> second) ? first + "/" + second : first;
    if (entry.class_id < 0 || entry.class_id > kNumCategories) {
      problems->push_back(path.string() + ":" + std::to_string(line_number) + ": unknown class id " +
                          std::to_string(entry.class_id) + " for instance " + std::to_string(entry.instance_id));
      continue;
    }
    entries.push_back(entry);
  }
  return entries;
}

cv::Mat ReadNocsDepth(const fs::path& path, int width, int height) {
  const cv::Mat raw = ReadImageUnchanged(path, cv::Size(width, height), "depth image");
  if (raw.type() == CV_16UC1) return ToMetres(raw);
  if (raw.depth() == CV_8U && (raw.channels() == 3 || raw.channels() == 4)) {
    cv::Mat channels[4];
    cv::split(raw, channels);
    cv::Mat g, r;
    channels[1].convertTo(g, CV_16U);
    channels[2].convertTo(r, CV_16U);
    cv::Mat millimetres = g * 256 + r;
    millimetres.setTo(0, millimetres >= kCameraNoDepthMillimetres);
    return ToMetres(millimetres);
  }
  throw std::runtime_error(path.string() + ": depth image is " + ImageTypeName(raw.type()) +
                           " (expected 16-bit single channel or 8-bit 3/4-channel CAMERA encoding)");
}

cv::Mat ReadNocsMask(const fs::path& path, int width, int height) {
  const cv::Mat raw = ReadImageUnchanged(path, cv::Size(width, height), "mask");
  if (raw.depth() != CV_8U) {
    throw std::runtime_error(path.string() + ": mask must have 8-bit channels");
  }
  cv::Mat ids8;
  if (raw.channels() == 1) {
    ids8 = raw;
  } else {
    cv::extractChannel(raw, ids8, 2);
  }
  cv::Mat ids;
  ids8.convertTo(ids, CV_32S);
  ids.setTo(kNoInstance, ids8 == kNocsBackgroundId);
  return ids;
}

cv::Mat ReadNocsCoord(const fs::path& path, int width, int height) {
  const cv::Mat raw = ReadImageUnchanged(path, cv::Size(width, height), "coord map");
  if (raw.depth() != CV_8U || raw.channels() < 3) {
    throw std::runtime_error(path.string() + ": coord map must be 8-bit with 3 or 4 channels");
  }
  cv::Mat channels[4];
  cv::split(raw, channels);
  // BGR -> RGB, /255, z -> 1 - z.
  cv::Mat x, y, z;
  channels[2].convertTo(x, CV_32F, 1.0 / 255.0);
  channels[1].convertTo(y, CV_32F, 1.0 / 255.0);
  channels[0].convertTo(z, CV_32F, -1.0 / 255.0, 1.0);
  const cv::Mat empty = (channels[0] == 0) & (channels[1] == 0) & (channels[2] == 0);
  z.setTo(0.0f, empty);
  cv::Mat coord;
  cv::merge(std::vector<cv::Mat>{x, y, z}, coord);
  return coord;
}

std::vector<ObjectPose> ReadNocsGroundTruth(const fs::path& gt_path, const std::vector<NocsMetaEntry>& meta,
                                            const std::set<int>& ids_in_mask, const RgbdFrame& frame,
                                            std::vector<std::string>* problems) {
  std::vector<ObjectPose> ground_truth;
  nlohmann::json gt = ReadJsonFile(gt_path);
  try {
    const auto& class_ids = gt.at("gt_class_ids");
    const auto& rts = gt.at("gt_RTs");
    const auto& scales = gt.at("gt_scales");
    const size_t n = class_ids.size();
    if (rts.size() != n || scales.size() != n) {
      throw std::runtime_error(gt_path.string() + ": gt_RTs/gt_scales lengths differ from gt_class_ids");
    }
    const nlohmann::json* handles = nullptr;
    for (const char* key : {"handle_visibility", "gt_handle_visibility"}) {
      if (gt.contains(key) && gt[key].size() == n) handles = &gt[key];
    }
    const std::vector<int> ids = GroundTruthInstanceIds(gt, n, meta, ids_in_mask, gt_path);
    for (size_t k = 0; k < n; ++k) {
      const std::string where = gt_path.string() + ": entry " + std::to_string(k);
      const auto category = CategoryFromId(JsonInteger<int>(class_ids[k], "gt_class_ids[" + std::to_string(k) + "]"));
      if (!category) {
        problems->push_back(where + ": unknown class id " + class_ids[k].dump());
        continue;
      }
      Eigen::Matrix4d m;
      for (int r = 0; r < 4; ++r) {
        for (int c = 0; c < 4; ++c) m(r, c) = rts[k].at(r).at(c).get<double>();
      }
      ObjectPose pose;
      pose.instance_id = ids[k];
      pose.category = *category;
      try {
        pose.camera_from_object = Sim3d::FromMatrix(m, 1e-3);
      } catch (const std::invalid_argument& e) {
        problems->push_back(where + ": gt_RTs: " + e.what());
        continue;
      }
      pose.nocs_size =
          Eigen::Vector3d(scales[k].at(0).get<double>(), scales[k].at(1).get<double>(), scales[k].at(2).get<double>());
      if (handles != nullptr) pose.handle_visible = (*handles)[k].get<double>() != 0.0;
      if (const InstanceAnnotation* instance = frame.FindInstance(ids[k])) pose.model = instance->model;
      ground_truth.push_back(pose);
    }
  } catch (const nlohmann::json::exception& e) {
    throw std::runtime_error(gt_path.string() + ": malformed ground truth: " + e.what());
  }
  return ground_truth;
}

std::optional<Sim3d> ReadNocsWorldFromCamera(const fs::path& gt_path) {
  const nlohmann::json gt = ReadJsonFile(gt_path);
  if (!gt.contains("camera_from_world")) return std::nullopt;
  const nlohmann::json& rows = gt["camera_from_world"];
  Eigen::Matrix4d m;
  try {
    for (int r = 0; r < 4; ++r) {
      for (int c = 0; c < 4; ++c) m(r, c) = rows.at(r).at(c).get<double>();
    }
    const Sim3d camera_from_world = Sim3d::FromMatrix(m, 1e-3);
    if (std::abs(camera_from_world.scale - 1.0) > 1e-3) throw std::invalid_argument("it scales");
    return camera_from_world.Inverse();
  } catch (const std::exception& e) {
    throw std::runtime_error(gt_path.string() + ": camera_from_world is not a rigid 4x4 transform: " + e.what());
  }
}

NocsDataset::NocsDataset(fs::path root, NocsReadOptions options) : root_(std::move(root)), options_(options) {
  bool any_part = false;
  for (const char* part : {"CAMERA", "Real"}) {
    const fs::path dir = root_ / part;
    if (!fs::is_directory(dir)) continue;
    any_part = true;
    for (const auto& entry : fs::recursive_directory_iterator(dir)) {
      const std::string filename = entry.path().filename().string();
      const std::string suffix = "_meta.txt";
      if (!entry.is_regular_file() || filename.size() <= suffix.size() ||
          filename.compare(filename.size() - suffix.size(), suffix.size(), suffix) != 0) {
        continue;
      }
      const fs::path relative = fs::relative(entry.path(), root_);
      const std::string name =
          (relative.parent_path() / filename.substr(0, filename.size() - suffix.size())).generic_string();
      frames_.push_back(name);
    }
  }
  if (!any_part) {
    throw std::runtime_error(root_.string() + ": not a NOCS-layout folder (no CAMERA/ or Real/)");
  }
  std::sort(frames_.begin(), frames_.end());
}

std::string NocsDataset::Describe() const {
  return "NOCS dataset at " + root_.string() + " (" + std::to_string(frames_.size()) + " frames)";
}

Intrinsics NocsDataset::IntrinsicsFor(const std::string& frame_name) {
  return SplitFrameName(frame_name).part == "Real" ? NocsRealIntrinsics() : NocsCameraIntrinsics();
}

fs::path NocsDataset::GroundTruthPath(const std::string& frame_name) const {
  return NocsGroundTruthPath(root_, frame_name);
}

std::string NocsAnnotationSplit(const std::string& frame_name) {
  const FrameNameParts p = SplitFrameName(frame_name);
  return p.part == "Real" ? "real_" + p.split : p.split;
}

fs::path NocsGroundTruthPath(const fs::path& root, const std::string& frame_name) {
  const FrameNameParts p = SplitFrameName(frame_name);
  const std::string split = NocsAnnotationSplit(frame_name);
  return root / "gts" / split / ("results_" + split + "_" + p.scene + "_" + p.frame + ".json");
}

cv::Mat EncodeNocsMask(const cv::Mat& instance_ids) {
  CHECK_EQ(instance_ids.type(), CV_32SC1);
  cv::Mat mask(instance_ids.size(), CV_8UC1, cv::Scalar(kNocsBackgroundId));
  for (int v = 0; v < instance_ids.rows; ++v) {
    const int32_t* ids = instance_ids.ptr<int32_t>(v);
    uint8_t* out = mask.ptr<uint8_t>(v);
    for (int u = 0; u < instance_ids.cols; ++u) {
      if (ids[u] == kNoInstance) continue;
      CHECK(ids[u] >= 0 && ids[u] < kNocsBackgroundId) << "instance id " << ids[u] << " does not fit a NOCS mask";
      out[u] = static_cast<uint8_t>(ids[u]);
    }
  }
  return mask;
}

cv::Mat EncodeNocsCoord(const cv::Mat& nocs_coord) {
  CHECK_EQ(nocs_coord.type(), CV_32FC3);
  cv::Mat coord(nocs_coord.size(), CV_8UC3, cv::Scalar::all(0));
  for (int v = 0; v < nocs_coord.rows; ++v) {
    for (int u = 0; u < nocs_coord.cols; ++u) {
      const cv::Vec3f c = nocs_coord.at<cv::Vec3f>(v, u);
      if (c == cv::Vec3f(0, 0, 0)) continue;
      // BGR on disk: B = (1 - z), G = y, R = x, each * 255.
      coord.at<cv::Vec3b>(v, u) =
          cv::Vec3b(cv::saturate_cast<uint8_t>((1.0f - c[2]) * 255.0f + 0.5f),
                    cv::saturate_cast<uint8_t>(c[1] * 255.0f + 0.5f), cv::saturate_cast<uint8_t>(c[0] * 255.0f + 0.5f));
    }
  }
  return coord;
}

FrameData NocsDataset::ReadFrame(size_t index) const { return ReadFrame(FrameName(index)); }

std::string NocsDataset::FrameFingerprint(size_t index) const {
  const std::string& name = FrameName(index);
  const FrameNameParts parts = SplitFrameName(name);
  std::vector<fs::path> files;
  for (const char* suffix : {"_color.png", "_mask.png", "_mask_imperfect.png", "_coord.png", "_meta.txt"}) {
    files.push_back(root_ / (name + suffix));
  }
  files.push_back(options_.use_composed_depth
                      ? root_ / "camera_full_depths" / parts.split / parts.scene / (parts.frame + "_composed.png")
                      : root_ / (name + "_depth.png"));
  files.push_back(GroundTruthPath(name));
  return FilesFingerprint(files) + "options " + std::to_string(options_.read_coord) +
         std::to_string(options_.read_imperfect_mask) + "\n";
}

FrameData NocsDataset::ReadFrame(const std::string& name) const {
  const FrameNameParts parts = SplitFrameName(name);
  const fs::path prefix = root_ / name;
  auto file = [&](const char* suffix) { return fs::path(prefix.string() + suffix); };

  FrameData data;
  RgbdFrame& frame = data.frame;
  frame.name = name;
  frame.intrinsics = IntrinsicsFor(name);
  const int w = frame.intrinsics.width, h = frame.intrinsics.height;

  frame.color = ReadColorRgb(file("_color.png"), cv::Size(w, h));
  const fs::path depth_path = options_.use_composed_depth ? root_ / "camera_full_depths" / parts.split / parts.scene /
                                                                (parts.frame + "_composed.png")
                                                          : file("_depth.png");
  frame.depth_m = ReadNocsDepth(depth_path, w, h);
  frame.instance_ids = ReadNocsMask(file("_mask.png"), w, h);
  if (options_.read_imperfect_mask && fs::exists(file("_mask_imperfect.png"))) {
    data.imperfect_instance_ids = ReadNocsMask(file("_mask_imperfect.png"), w, h);
  }
  if (options_.read_coord && fs::exists(file("_coord.png"))) {
    data.nocs_coord = ReadNocsCoord(file("_coord.png"), w, h);
  }

  const fs::path meta_path = file("_meta.txt");
  const std::vector<NocsMetaEntry> meta = ReadNocsMeta(meta_path, &data.problems);

  // Instances: ids present in the mask that have a meta line with a class.
  std::set<int> ids_in_mask;
  for (int v = 0; v < h; ++v) {
    const int32_t* row = frame.instance_ids.ptr<int32_t>(v);
    for (int u = 0; u < w; ++u) {
      if (row[u] != kNoInstance) ids_in_mask.insert(row[u]);
    }
  }
  for (int id : ids_in_mask) {
    const auto it = std::find_if(meta.begin(), meta.end(), [&](const NocsMetaEntry& e) { return e.instance_id == id; });
    if (it == meta.end()) {
      data.problems.push_back(file("_mask.png").string() + ": mask id " + std::to_string(id) + " has no line in " +
                              meta_path.filename().string());
      continue;
    }
    if (it->class_id == 0) continue;  // distractor
    frame.instances.push_back({id, *CategoryFromId(it->class_id), it->model});
  }

  // Ground truth, when the dataset has it for this frame.
  const fs::path gt_path = GroundTruthPath(name);
  if (fs::exists(gt_path)) {
    data.ground_truth = ReadNocsGroundTruth(gt_path, meta, ids_in_mask, frame, &data.problems);
    data.world_from_camera = ReadNocsWorldFromCamera(gt_path);
  }
  for (const std::string& problem : data.problems) LOG(WARNING) << problem;
  return data;
}

}  // namespace gcasp
