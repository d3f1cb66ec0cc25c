#include "gcasp/io/detections.h"

#include <algorithm>
#include <cmath>
#include <nlohmann/json.hpp>
#include <opencv2/imgproc.hpp>
#include <stdexcept>

#include "gcasp/core/file_util.h"
#include "gcasp/core/json_file.h"
#include "gcasp/core/json_number.h"
#include "gcasp/core/logging.h"

namespace gcasp {
namespace fs = std::filesystem;
using nlohmann::json;

namespace {

// A file name's stem without a trailing "_color" (NOCS: 0000_color.png).
std::string ImageStem(const std::string& file_name) {
  std::string stem = (fs::path(file_name).parent_path() / fs::path(file_name).stem()).generic_string();
  const std::string suffix = "_color";
  if (stem.size() > suffix.size() && stem.compare(stem.size() - suffix.size(), suffix.size(), suffix) == 0) {
    stem.resize(stem.size() - suffix.size());
  }
  return stem;
}

std::string IdText(const json& id) { return id.is_string() ? id.get<std::string>() : id.dump(); }

// Whether `key` names frame `frame_name` (detections.h).
bool KeyMatches(const Detection& d, const std::string& frame_name) {
  if (d.image_key == frame_name) return true;
  if (d.key_is_id) {
    const bool numeric = !frame_name.empty() && std::all_of(frame_name.begin(), frame_name.end(), ::isdigit);
    return numeric && frame_name.size() < 10 && d.image_key == std::to_string(std::stoll(frame_name));
  }
  if (frame_name.find('/') == std::string::npos) return fs::path(d.image_key).filename().string() == frame_name;
  return false;
}

void ReadSegmentation(const json& s, Detection& d) {
  if (s.is_object()) {
    const json& size = s.at("size");
    d.height = JsonInteger<int>(size.at(0), "segmentation.size[0]");
    d.width = JsonInteger<int>(size.at(1), "segmentation.size[1]");
    if (d.width <= 0 || d.height <= 0) throw std::invalid_argument("segmentation.size must be positive");
    const json& counts = s.at("counts");
    if (counts.is_string()) {
      d.rle_counts = DecodeCocoRleString(counts.get<std::string>());
    } else {
      for (size_t i = 0; i < counts.size(); ++i) {
        d.rle_counts.push_back(JsonInteger<uint32_t>(counts.at(i), "segmentation.counts[" + std::to_string(i) + "]"));
      }
    }
  } else if (s.is_array()) {
    for (const json& polygon : s) {
      std::vector<double> xy = polygon.get<std::vector<double>>();
      if (xy.size() < 6 || xy.size() % 2 != 0) throw std::invalid_argument("a polygon needs >= 3 x, y pairs");
      d.polygons.push_back(std::move(xy));
    }
  } else {
    throw std::invalid_argument("segmentation is neither RLE nor polygons");
  }
}

}  // namespace

void DetectionOptions::Check() const {
  if (path.empty()) throw std::invalid_argument("DetectionOptions.path is empty");
  if (!(min_score >= 0.0 && min_score <= 1.0))
    throw std::invalid_argument("DetectionOptions.min_score must be in [0, 1]");
  for (const auto& [from, to] : category_map) {
    if (!CategoryFromName(to)) {
      throw std::invalid_argument("DetectionOptions.category_map: '" + from + "' maps to '" + to +
                                  "', not a NOCS class (bottle, bowl, camera, can, laptop, mug)");
    }
  }
}

std::vector<uint32_t> DecodeCocoRleString(const std::string& counts) {
  // pycocotools' rleFrString: 5 bits per character (offset 48), a
  // continuation bit, sign extension; runs after the second are stored as
  // differences to the run two before.
  std::vector<int64_t> runs;
  size_t p = 0;
  while (p < counts.size()) {
    int64_t x = 0;
    int k = 0;
    bool more = true;
    while (more) {
      if (p >= counts.size()) throw std::invalid_argument("RLE string ends inside a number");
      const int c = static_cast<int>(counts[p]) - 48;
      if (c < 0 || c > 63) throw std::invalid_argument("RLE string has a character outside '0'..'o'");
      x |= static_cast<int64_t>(c & 0x1f) << (5 * k);
      more = (c & 0x20) != 0;
      ++p;
      ++k;
      // 12 characters hold 60 bits, more than any run needs; the sign extension below shifts by 5 k < 64.
      if (k > 12) throw std::invalid_argument("RLE string has a number too long");
      if (!more && (c & 0x10)) x |= -(int64_t{1} << (5 * k));
    }
    if (runs.size() > 2) x += runs[runs.size() - 2];  // |x| < 2^60, runs < 2^32: no overflow
    if (x < 0) throw std::invalid_argument("RLE string decodes to a negative run");
    if (x > int64_t{UINT32_MAX}) throw std::invalid_argument("RLE string decodes to a run of 2^32 or more");
    runs.push_back(x);
  }
  return std::vector<uint32_t>(runs.begin(), runs.end());
}

cv::Mat DetectionMask(const Detection& d, int width, int height) {
  cv::Mat mask = cv::Mat::zeros(height, width, CV_8UC1);
  if (!d.polygons.empty()) {
    std::vector<std::vector<cv::Point>> polygons;
    for (const auto& xy : d.polygons) {
      std::vector<cv::Point> points;
      for (size_t i = 0; i < xy.size(); i += 2) {
        points.emplace_back(static_cast<int>(std::lround(xy[i])), static_cast<int>(std::lround(xy[i + 1])));
      }
      polygons.push_back(std::move(points));
    }
    cv::fillPoly(mask, polygons, cv::Scalar(255));
    return mask;
  }
  if (d.width != width || d.height != height) {
    throw std::invalid_argument("RLE mask of " + std::to_string(d.width) + "x" + std::to_string(d.height) + " for a " +
                                std::to_string(width) + "x" + std::to_string(height) + " frame");
  }
  // Column-major runs, starting with background.
  const int64_t total = static_cast<int64_t>(width) * height;
  int64_t at = 0;
  for (size_t r = 0; r < d.rle_counts.size(); ++r) {
    const int64_t end = at + d.rle_counts[r];
    if (end > total) throw std::invalid_argument("RLE runs exceed the mask's pixels");
    if (r % 2 == 1) {
      for (int64_t i = at; i < end; ++i)
        mask.at<uint8_t>(static_cast<int>(i % height), static_cast<int>(i / height)) = 255;
    }
    at = end;
  }
  if (at != total)
    throw std::invalid_argument("RLE runs cover " + std::to_string(at) + " of " + std::to_string(total) + " pixels");
  return mask;
}

namespace {

const std::vector<std::string> kDetectionKeys = {"image_id",  "category_id", "category_name", "score",   "segmentation",
                                                 "file_name", "bbox",        "area",          "iscrowd", "id"};

// The frame key of detection `r` (detections.h), or throws.
void ReadImageKey(const json& r, const std::map<std::string, std::string>& image_files, Detection& d) {
  if (r.contains("file_name")) {
    d.image_key = ImageStem(r["file_name"].get<std::string>());
  } else if (const auto it = image_files.find(IdText(r.at("image_id"))); it != image_files.end()) {
    d.image_key = ImageStem(it->second);
  } else {
    d.image_key = IdText(r.at("image_id"));
    d.key_is_id = true;
  }
}

// The detection's score: 1 when absent; throws unless a number in [0, 1].
double ReadScore(const json& r) {
  if (!r.contains("score")) return 1.0;
  if (!r["score"].is_number())
    throw std::invalid_argument("score is " + std::string(r["score"].type_name()) + ", not a number");
  const double score = r["score"].get<double>();
  if (!(score >= 0.0 && score <= 1.0)) {
    throw std::invalid_argument("score " + r["score"].dump() + " is outside [0, 1] (a detector's probability)");
  }
  return score;
}

}  // namespace

Detections Detections::Load(const DetectionOptions& options) {
  options.Check();
  Detections out;
  out.path_ = options.path;
  json root = ReadJsonFile(options.path);
  std::map<std::string, std::string> image_files, category_names;
  const json* list = &root;
  try {
    if (root.is_object()) {
      for (const json& image : root.value("images", json::array()))
        image_files[IdText(image.at("id"))] = image.at("file_name").get<std::string>();
      for (const json& category : root.value("categories", json::array()))
        category_names[IdText(category.at("id"))] = category.at("name").get<std::string>();
      if (!root.contains("annotations")) throw std::runtime_error("no 'annotations' list");
      list = &root["annotations"];
    }
    if (!list->is_array()) throw std::runtime_error("the detections are not a list");
  } catch (const std::exception& e) {
    throw std::runtime_error(options.path.string() + ": " + e.what());
  }
  std::map<std::string, int> unknown_keys;
  std::map<std::string, std::string> unknown_key_problem;
  for (size_t i = 0; i < list->size(); ++i) {
    const json& r = (*list)[i];
    Detection d;
    try {
      if (!r.is_object()) throw std::invalid_argument("not an object");
      for (const std::string& problem : UnknownKeyProblems(r, kDetectionKeys, options.path.string())) {
        const std::string key = problem.substr(problem.find('\'') + 1);
        ++unknown_keys[key.substr(0, key.find('\''))];
        unknown_key_problem.emplace(key.substr(0, key.find('\'')), problem);
      }
      ReadImageKey(r, image_files, d);
      d.score = ReadScore(r);
      std::string name =
          r.contains("category_name") ? r["category_name"].get<std::string>() : IdText(r.at("category_id"));
      if (const auto it = category_names.find(name); !r.contains("category_name") && it != category_names.end())
        name = it->second;
      if (const auto it = options.category_map.find(name); it != options.category_map.end()) name = it->second;
      const auto category = CategoryFromName(name);
      if (!category) {
        ++out.skipped_categories_[name];
        continue;
      }
      if (d.score < options.min_score) {
        ++out.below_score_;
        continue;
      }
      d.category = *category;
      ReadSegmentation(r.at("segmentation"), d);
      out.detections_.push_back(std::move(d));
    } catch (const std::exception& e) {
      out.dropped_.push_back(
          {d.image_key, d.key_is_id,
           options.path.string() + ": detection " + std::to_string(i) + ": " + e.what() + "; it is left out"});
      LOG(WARNING) << out.dropped_.back().reason;
    }
  }
  for (const auto& [key, n] : unknown_keys) {
    out.warnings_.push_back(unknown_key_problem[key] + " (in " + std::to_string(n) + " detections)");
    LOG(WARNING) << out.warnings_.back();
  }
  return out;
}

std::string Detections::SkippedCategoriesHint() const {
  if (skipped_categories_.empty()) return "";
  std::string text;
  for (const auto& [name, n] : skipped_categories_) {
    text += (text.empty() ? "" : ", ") + ("'" + name + "' x" + std::to_string(n));
  }
  return text + " (not NOCS classes; map them with --category-map FROM=CLASS, e.g. cup=mug)";
}

std::string Detections::FrameFingerprint(const std::string& frame_name) const {
  json j = json::array();
  for (const Detection* d : ForFrame(frame_name)) {
    j.push_back({std::string(Name(d->category)), d->score, d->width, d->height, d->rle_counts, d->polygons});
  }
  return "detections " + j.dump() + "\n";
}

std::vector<const Detection*> Detections::ForFrame(const std::string& frame_name) const {
  std::vector<const Detection*> found;
  for (const Detection& d : detections_) {
    if (KeyMatches(d, frame_name)) found.push_back(&d);
  }
  return found;
}

void Detections::ApplyTo(FrameData& data) const {
  RgbdFrame& frame = data.frame;
  std::vector<const Detection*> found = ForFrame(frame.name);
  std::stable_sort(found.begin(), found.end(),
                   [](const Detection* a, const Detection* b) { return a->score > b->score; });
  const int w = frame.intrinsics.width, h = frame.intrinsics.height;
  frame.instance_ids = cv::Mat(h, w, CV_32SC1, cv::Scalar(kNoInstance));
  frame.instances.clear();
  data.imperfect_instance_ids.release();
  // Lowest score first, so that higher scores paint over it.
  for (size_t k = found.size(); k-- > 0;) {
    try {
      frame.instance_ids.setTo(static_cast<int>(k) + 1, DetectionMask(*found[k], w, h));
    } catch (const std::invalid_argument& e) {
      data.problems.push_back(path_.string() + ": a detection of frame '" + frame.name + "': " + e.what());
    }
  }
  for (size_t k = 0; k < found.size(); ++k) {
    const int id = static_cast<int>(k) + 1;
    if (cv::countNonZero(frame.instance_ids == id) == 0) continue;
    frame.instances.push_back({id, found[k]->category, "", found[k]->score});
  }
  for (const DroppedDetection& d : dropped_) {
    Detection key;
    key.image_key = d.image_key;
    key.key_is_id = d.key_is_id;
    if (!d.image_key.empty() && KeyMatches(key, frame.name)) data.problems.push_back(d.reason);
  }
  if (found.empty()) {
    const std::string hint = SkippedCategoriesHint();
    data.problems.push_back(frame.name + ": no detections in " + path_.string() +
                            (hint.empty() ? "" : "; left out: " + hint));
  }
}

DetectionDataset::DetectionDataset(std::unique_ptr<Dataset> base, Detections detections)
    : base_(std::move(base)), detections_(std::move(detections)) {}

std::string DetectionDataset::Describe() const {
  const std::string skipped = detections_.SkippedCategoriesHint();
  const size_t dropped = detections_.dropped().size();
  return base_->Describe() + " with " + std::to_string(detections_.size()) + " detections (" +
         std::to_string(detections_.num_below_score()) + " below the score threshold" +
         (dropped ? "; " + std::to_string(dropped) + " malformed, left out" : "") +
         (skipped.empty() ? "" : "; left out: " + skipped) + ")";
}

std::string DetectionDataset::FrameFingerprint(size_t index) const {
  return base_->FrameFingerprint(index) + detections_.FrameFingerprint(base_->FrameName(index));
}

FrameData DetectionDataset::ReadFrame(size_t index) const {
  FrameData data = base_->ReadFrame(index);
  // The dataset's own mask problems do not apply to the detections' masks.
  data.problems.clear();
  data.mask_source = "detections";
  detections_.ApplyTo(data);
  return data;
}

}  // namespace gcasp
