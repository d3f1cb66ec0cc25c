#include "gcasp/detect/classifier_examples.h"

#include <algorithm>
#include <cmath>
#include <map>
#include <nlohmann/json.hpp>
#include <random>
#include <stdexcept>

#include "gcasp/core/logging.h"
#include "gcasp/core/progress.h"
#include "gcasp/core/tensor_file.h"
#include "gcasp/detect/object_classifier.h"
#include "gcasp/segment/segment_input.h"

namespace gcasp {
namespace fs = std::filesystem;

void WriteClassifierExamples(const fs::path& path, const ClassifierExamples& examples) {
  const int64_t m = static_cast<int64_t>(examples.examples.size());
  const int64_t p = m > 0 ? examples.examples.front().points_in_camera.cols() : 0;
  TensorFile file;
  StoredTensor points{"points", {m, p, 3}, {}}, up{"up", {m, 4}, {}}, labels{"labels", {m}, {}};
  points.values.reserve(static_cast<size_t>(m * p * 3));
  nlohmann::json frames = nlohmann::json::array();
  for (const ClassifierExample& e : examples.examples) {
    if (e.points_in_camera.cols() != p) {
      throw std::invalid_argument("WriteClassifierExamples: " + e.frame + " has " +
                                  std::to_string(e.points_in_camera.cols()) + " points, not " + std::to_string(p));
    }
    points.values.insert(points.values.end(), e.points_in_camera.data(), e.points_in_camera.data() + 3 * p);
    up.values.insert(up.values.end(), {e.up.x(), e.up.y(), e.up.z(), e.has_up ? 1.0f : 0.0f});
    labels.values.push_back(static_cast<float>(e.label));
    frames.push_back(e.frame);
  }
  file.tensors = {std::move(points), std::move(up), std::move(labels)};
  file.metadata = {
      {"format", "gcasp-classifier-examples"}, {"data_command", examples.data_command}, {"frames", frames.dump()}};
  WriteTensorFileAtomically(path, file);
}

ClassifierExamples ReadClassifierExamples(const fs::path& path) {
  const TensorFile file = ReadTensorFile(path);
  auto fail = [&](const std::string& what) -> void {
    throw std::runtime_error(path.string() + ": not a classifier examples file (" + what + ")");
  };
  if (file.metadata.count("format") == 0 || file.metadata.at("format") != "gcasp-classifier-examples") {
    fail("its metadata's format is not gcasp-classifier-examples");
  }
  std::map<std::string, const StoredTensor*> by_name;
  for (const StoredTensor& t : file.tensors) by_name[t.name] = &t;
  for (const char* name : {"points", "up", "labels"})
    if (!by_name.count(name)) fail(std::string("no tensor ") + name);
  const StoredTensor &points = *by_name["points"], &up = *by_name["up"], &labels = *by_name["labels"];
  if (points.shape.size() != 3 || points.shape[2] != 3 || up.shape != std::vector<int64_t>{points.shape[0], 4} ||
      labels.shape != std::vector<int64_t>{points.shape[0]}) {
    fail("tensor shapes are not points [M, P, 3], up [M, 4], labels [M]");
  }
  nlohmann::json frames;
  try {
    frames = nlohmann::json::parse(file.metadata.count("frames") ? file.metadata.at("frames") : "[]");
  } catch (const nlohmann::json::exception& e) {
    fail(std::string("frames: ") + e.what());
  }
  const int64_t m = points.shape[0], p = points.shape[1];
  if (!frames.is_array() || static_cast<int64_t>(frames.size()) != m) fail("frames is not a list of M names");
  ClassifierExamples out;
  out.data_command = file.metadata.count("data_command") ? file.metadata.at("data_command") : "";
  out.examples.resize(static_cast<size_t>(m));
  for (int64_t i = 0; i < m; ++i) {
    ClassifierExample& e = out.examples[static_cast<size_t>(i)];
    const float label = labels.values[static_cast<size_t>(i)];
    if (!(label >= 0 && label <= kNoneClass) || label != static_cast<float>(static_cast<int>(label))) {
      fail("label " + std::to_string(label) + " of example " + std::to_string(i) + " is not a class");
    }
    e.label = static_cast<int>(label);
    if (!frames[static_cast<size_t>(i)].is_string()) fail("frames is not a list of names");
    e.frame = frames[static_cast<size_t>(i)].get<std::string>();
    e.points_in_camera = Eigen::Map<const Eigen::Matrix3Xf>(points.values.data() + i * p * 3, 3, p);
    const float* u = up.values.data() + i * 4;
    e.up = Eigen::Vector3f(u[0], u[1], u[2]);
    e.has_up = u[3] > 0.5f;
  }
  return out;
}

std::vector<CandidateMatch> MatchCandidates(const CandidateSegmentation& found, const RgbdFrame& frame,
                                            double min_iou) {
  std::map<int32_t, int> instance_pixels;
  std::map<std::pair<int32_t, int32_t>, int> overlap;  // (candidate, instance)
  std::map<int32_t, int> candidate_pixels;
  for (int v = 0; v < frame.instance_ids.rows; ++v) {
    for (int u = 0; u < frame.instance_ids.cols; ++u) {
      const int32_t instance = frame.instance_ids.at<int32_t>(v, u), candidate = found.ids.at<int32_t>(v, u);
      if (instance != kNoInstance) ++instance_pixels[instance];
      if (candidate == kNoInstance) continue;
      ++candidate_pixels[candidate];
      if (instance != kNoInstance) ++overlap[{candidate, instance}];
    }
  }
  std::vector<CandidateMatch> matches(found.candidates.size());
  for (const auto& [key, shared] : overlap) {
    const auto [candidate, instance] = key;
    const double iou = static_cast<double>(shared) / (candidate_pixels[candidate] + instance_pixels[instance] - shared);
    CandidateMatch& m = matches[static_cast<size_t>(candidate - 1)];
    if (iou >= min_iou && iou > m.iou) m = {instance, iou};
  }
  return matches;
}

void ClassifierExampleOptions::Check() const {
  candidates.Check();
  if (points_per_example < 16) throw std::invalid_argument("ClassifierExampleOptions.points_per_example must be >= 16");
  if (!(min_iou > 0 && min_iou <= 1)) throw std::invalid_argument("ClassifierExampleOptions.min_iou must be in (0, 1]");
  if (max_frames < 0) throw std::invalid_argument("ClassifierExampleOptions.max_frames must be >= 0");
}

namespace {

// The examples of one frame.
std::vector<ClassifierExample> FrameExamples(const FrameData& data, const ClassifierExampleOptions& options) {
  const CandidateSegmentation found = FindCandidates(data.frame, options.candidates);
  const std::vector<CandidateMatch> matches = MatchCandidates(found, data.frame, options.min_iou);
  std::vector<ClassifierExample> out;
  std::mt19937_64 rng(options.seed ^ std::hash<std::string>{}(data.frame.name));
  for (size_t k = 0; k < found.candidates.size(); ++k) {
    ClassifierExample e;
    e.frame = data.frame.name;
    const InstanceAnnotation* instance =
        matches[k].instance_id == kNoInstance ? nullptr : data.frame.FindInstance(matches[k].instance_id);
    e.label = instance ? Id(instance->category) - 1 : kNoneClass;
    const int32_t id = found.candidates[k].id;
    std::vector<Eigen::Vector3f> points;
    for (int v = 0; v < found.ids.rows; ++v) {
      for (int u = 0; u < found.ids.cols; ++u) {
        const float z = data.frame.depth_m.at<float>(v, u);
        if (found.ids.at<int32_t>(v, u) != id || !(z > 0.0f) || !std::isfinite(z)) continue;
        points.push_back(data.frame.intrinsics.Unproject(u, v, z).cast<float>());
      }
    }
    const std::vector<int> draw = SampleCloudIndices(static_cast<int>(points.size()), options.points_per_example, rng);
    e.points_in_camera.resize(3, options.points_per_example);
    for (int i = 0; i < options.points_per_example; ++i)
      e.points_in_camera.col(i) = points[static_cast<size_t>(draw[static_cast<size_t>(i)])];
    if (found.plane) {
      e.up = found.plane->normal_in_camera.cast<float>();
      e.has_up = true;
    }
    out.push_back(std::move(e));
  }
  return out;
}

}  // namespace

ClassifierExamples MakeClassifierExamples(const Dataset& dataset, const ClassifierExampleOptions& options) {
  options.Check();
  size_t n = dataset.NumFrames();
  if (options.max_frames > 0) n = std::min(n, static_cast<size_t>(options.max_frames));
  std::vector<std::vector<ClassifierExample>> per_frame(n);
  Progress progress("classifier examples", n);
#pragma omp parallel for schedule(dynamic, 4)
  for (size_t i = 0; i < n; ++i) {
    try {
      per_frame[i] = FrameExamples(dataset.ReadFrame(i), options);
    } catch (const std::exception& e) {
#pragma omp critical
      LOG(ERROR) << dataset.FrameName(i) << ": " << e.what();
    }
#pragma omp critical
    progress.Advance(1);
  }
  ClassifierExamples out;
  out.data_command = options.data_command;
  for (auto& frame : per_frame) {
    for (auto& e : frame) out.examples.push_back(std::move(e));
  }
  return out;
}

}  // namespace gcasp
