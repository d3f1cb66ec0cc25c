#include "gcasp/detect/classifier_examples.h"

#include <algorithm>
#include <cmath>
#include <map>
#include <nlohmann/json.hpp>
#include <optional>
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
  StoredTensor points{"points", {m, p, 3}, {}}, up{"up", {m, 4}, {}}, labels{"labels", {m}, {}},
      border{"border", {m}, {}};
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
    border.values.push_back(e.border_share);
    frames.push_back(e.frame);
  }
  file.tensors = {std::move(points), std::move(up), std::move(labels), std::move(border)};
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
  const StoredTensor* border = by_name.count("border") ? by_name["border"] : nullptr;
  if (points.shape.size() != 3 || points.shape[2] != 3 || up.shape != std::vector<int64_t>{points.shape[0], 4} ||
      labels.shape != std::vector<int64_t>{points.shape[0]} ||
      (border && border->shape != std::vector<int64_t>{points.shape[0]})) {
    fail("tensor shapes are not points [M, P, 3], up [M, 4], labels [M], border [M]");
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
    if (border) {
      e.border_share = border->values[static_cast<size_t>(i)];
      if (!(e.border_share >= 0 && e.border_share <= 1))
        fail("border of example " + std::to_string(i) + " is not in [0, 1]");
    }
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
  if (!(cut_share >= 0 && cut_share <= 1))
    throw std::invalid_argument("ClassifierExampleOptions.cut_share must be in [0, 1]");
  if (!(min_cut_keep > 0 && min_cut_keep <= max_cut_keep && max_cut_keep < 1)) {
    throw std::invalid_argument(
        "ClassifierExampleOptions.min_cut_keep and max_cut_keep must satisfy 0 < min <= max < 1");
  }
  if (!(union_share >= 0 && union_share <= 1))
    throw std::invalid_argument("ClassifierExampleOptions.union_share must be in [0, 1]");
  if (!(union_max_gap_m > 0)) throw std::invalid_argument("ClassifierExampleOptions.union_max_gap_m must be > 0");
  if (union_min_border_px < 1) throw std::invalid_argument("ClassifierExampleOptions.union_min_border_px must be >= 1");
  if (!(colour_split_edge >= 0)) throw std::invalid_argument("ClassifierExampleOptions.colour_split_edge must be >= 0");
}

namespace {

// One example of the pixels `pixels` (x, y) of the frame, those with depth,
// drawn to points_per_example points; nullopt when none has depth.
std::optional<ClassifierExample> PixelsExample(const FrameData& data, const std::vector<cv::Point>& pixels,
                                               const CandidateSegmentation& found, int label, double border_share,
                                               const ClassifierExampleOptions& options, std::mt19937_64& rng) {
  std::vector<Eigen::Vector3f> points;
  for (const cv::Point& p : pixels) {
    const float z = data.frame.depth_m.at<float>(p.y, p.x);
    if (z > 0.0f && std::isfinite(z)) points.push_back(data.frame.intrinsics.Unproject(p.x, p.y, z).cast<float>());
  }
  if (points.empty()) return std::nullopt;
  ClassifierExample e;
  e.frame = data.frame.name;
  e.label = label;
  e.border_share = static_cast<float>(border_share);
  const std::vector<int> draw = SampleCloudIndices(static_cast<int>(points.size()), options.points_per_example, rng);
  e.points_in_camera.resize(3, options.points_per_example);
  for (int i = 0; i < options.points_per_example; ++i)
    e.points_in_camera.col(i) = points[static_cast<size_t>(draw[static_cast<size_t>(i)])];
  if (found.plane) {
    e.up = found.plane->normal_in_camera.cast<float>();
    e.has_up = true;
  }
  return e;
}

// The candidate's pixels on one side of an image row or column (side and
// position drawn), as if the image ended there: the rectangle of the
// image kept, and the pixels in it. Empty when the cut keeps too few.
struct CutPixels {
  cv::Rect kept;
  std::vector<cv::Point> pixels;
};
CutPixels CutCandidate(const std::vector<cv::Point>& pixels, const cv::Size& image,
                       const ClassifierExampleOptions& options, std::mt19937_64& rng) {
  const int side = std::uniform_int_distribution<int>(0, 3)(rng);  // the side cut away: left, right, top, bottom
  const double keep = std::uniform_real_distribution<double>(options.min_cut_keep, options.max_cut_keep)(rng);
  const bool columns = side < 2;
  std::vector<int> coordinate;
  for (const cv::Point& p : pixels) coordinate.push_back(columns ? p.x : p.y);
  std::sort(coordinate.begin(), coordinate.end());
  const bool keep_high = side % 2 == 0;  // left or top cut away: the high coordinates stay
  const size_t n = coordinate.size(), k = std::min(n - 1, static_cast<size_t>(keep * static_cast<double>(n)));
  const int edge = keep_high ? coordinate[n - 1 - k] : coordinate[k];
  CutPixels out;
  const int extent = columns ? image.width : image.height;
  const int first = keep_high ? edge : 0, last = keep_high ? extent - 1 : edge;
  out.kept =
      columns ? cv::Rect(first, 0, last - first + 1, image.height) : cv::Rect(0, first, image.width, last - first + 1);
  for (const cv::Point& p : pixels)
    if (out.kept.contains(p)) out.pixels.push_back(p);
  return out;
}

// The label of pixels within `kept` (the whole image, or the rectangle a
// cut keeps): the instance whose mask within `kept` they overlap most, at
// IoU >= min_iou (as MatchCandidates), or none (a cut that leaves one of
// two merged objects names it; a union of two objects is none).
int PixelsLabel(const CutPixels& cut, const RgbdFrame& frame, double min_iou) {
  std::map<int32_t, int> shared, in_kept;
  for (const cv::Point& p : cut.pixels) {
    const int32_t instance = frame.instance_ids.at<int32_t>(p);
    if (instance != kNoInstance) ++shared[instance];
  }
  for (int v = cut.kept.y; v < cut.kept.y + cut.kept.height; ++v) {
    for (int u = cut.kept.x; u < cut.kept.x + cut.kept.width; ++u) {
      const int32_t instance = frame.instance_ids.at<int32_t>(v, u);
      if (shared.count(instance)) ++in_kept[instance];
    }
  }
  int label = kNoneClass;
  double best = 0.0;
  for (const auto& [instance, n] : shared) {
    const double iou = static_cast<double>(n) / (static_cast<double>(cut.pixels.size()) + in_kept[instance] - n);
    const InstanceAnnotation* annotation = frame.FindInstance(instance);
    if (iou >= min_iou && iou > best && annotation) {
      best = iou;
      label = Id(annotation->category) - 1;
    }
  }
  return label;
}

// Each candidate's pixels (x, y), by candidate index.
std::vector<std::vector<cv::Point>> CandidatePixels(const CandidateSegmentation& found) {
  std::vector<std::vector<cv::Point>> pixels(found.candidates.size());
  for (int v = 0; v < found.ids.rows; ++v) {
    for (int u = 0; u < found.ids.cols; ++u) {
      const int32_t id = found.ids.at<int32_t>(v, u);
      if (id != kNoInstance) pixels[static_cast<size_t>(id - 1)].emplace_back(u, v);
    }
  }
  return pixels;
}

// A copy of the candidate cut at an image row or column (CutCandidate),
// labelled; nullopt where FindCandidates would reject it.
std::optional<ClassifierExample> CutExample(const FrameData& data, const std::vector<cv::Point>& pixels,
                                            const CandidateSegmentation& found, const ClassifierExampleOptions& options,
                                            std::mt19937_64& rng) {
  const CutPixels cut = CutCandidate(pixels, found.ids.size(), options, rng);
  if (static_cast<int>(cut.pixels.size()) < options.candidates.min_pixels) return std::nullopt;
  cv::Mat mask(found.ids.size(), CV_8U, cv::Scalar(0));
  for (const cv::Point& p : cut.pixels) mask.at<uchar>(p) = 1;
  std::vector<cv::Point> in_kept;
  for (const cv::Point& p : cut.pixels) in_kept.push_back(p - cut.kept.tl());
  const double share = CountOutline(mask(cut.kept), in_kept).BorderShare();
  if (share > options.candidates.max_border_share) return std::nullopt;
  return PixelsExample(data, cut.pixels, found, PixelsLabel(cut, data.frame, options.min_iou), share, options, rng);
}

// The examples of a segmentation's candidates, and (with `cuts`) of a
// share of them cut.
void AddCandidateExamples(const FrameData& data, const CandidateSegmentation& found, bool cuts,
                          const ClassifierExampleOptions& options, std::mt19937_64& rng,
                          std::vector<ClassifierExample>& out) {
  const std::vector<CandidateMatch> matches = MatchCandidates(found, data.frame, options.min_iou);
  const std::vector<std::vector<cv::Point>> pixels = CandidatePixels(found);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  for (size_t k = 0; k < found.candidates.size(); ++k) {
    const InstanceAnnotation* instance =
        matches[k].instance_id == kNoInstance ? nullptr : data.frame.FindInstance(matches[k].instance_id);
    const int label = instance ? Id(instance->category) - 1 : kNoneClass;
    if (auto e = PixelsExample(data, pixels[k], found, label, found.candidates[k].border_share, options, rng))
      out.push_back(std::move(*e));
    if (!cuts || !(unit(rng) < options.cut_share)) continue;
    if (auto e = CutExample(data, pixels[k], found, options, rng)) out.push_back(std::move(*e));
  }
}

// The unions of a share of the neighbouring candidate pairs, labelled.
void AddUnionExamples(const FrameData& data, const CandidateSegmentation& found,
                      const ClassifierExampleOptions& options, std::mt19937_64& rng,
                      std::vector<ClassifierExample>& out) {
  if (options.union_share <= 0) return;
  const std::vector<std::vector<cv::Point>> pixels = CandidatePixels(found);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  for (const auto& [pair, border] : NeighbouringCandidates(found.ids, data.frame.depth_m, options.union_max_gap_m)) {
    if (border < options.union_min_border_px || !(unit(rng) < options.union_share)) continue;
    const Candidate &a = found.candidates[pair.first], &b = found.candidates[pair.second];
    CutPixels both{cv::Rect(0, 0, found.ids.cols, found.ids.rows), pixels[pair.first]};
    both.pixels.insert(both.pixels.end(), pixels[pair.second].begin(), pixels[pair.second].end());
    const OutlineCount outline{a.outline_pixels + b.outline_pixels, a.border_pixels + b.border_pixels};
    if (auto e = PixelsExample(data, both.pixels, found, PixelsLabel(both, data.frame, options.min_iou),
                               outline.BorderShare(), options, rng)) {
      out.push_back(std::move(*e));
    }
  }
}

// The examples of one frame.
std::vector<ClassifierExample> FrameExamples(const FrameData& data, const ClassifierExampleOptions& options) {
  const CandidatePair pair = FindCandidatesAndColourSplit(data.frame, options.candidates, options.colour_split_edge);
  std::vector<ClassifierExample> out;
  std::mt19937_64 rng(options.seed ^ std::hash<std::string>{}(data.frame.name));
  AddCandidateExamples(data, pair.plain, /*cuts=*/true, options, rng, out);
  AddUnionExamples(data, pair.plain, options, rng, out);
  if (pair.colour_split) {
    AddCandidateExamples(data, CandidatesChangedBy(*pair.colour_split, pair.plain), /*cuts=*/false, options, rng, out);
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
