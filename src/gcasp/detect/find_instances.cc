#include "gcasp/detect/find_instances.h"

#include <chrono>
#include <cmath>
#include <cstdio>
#include <map>
#include <stdexcept>

#include "gcasp/core/logging.h"
#include "gcasp/core/progress.h"
#include "gcasp/detect/classifier_examples.h"

namespace gcasp {
namespace {

using Clock = std::chrono::steady_clock;
double MsSince(Clock::time_point t) { return std::chrono::duration<double, std::milli>(Clock::now() - t).count(); }

std::string Percent(double p) {
  char text[16];
  std::snprintf(text, sizeof(text), "%.2f", p);
  return text;
}

// The points of every candidate, by candidate index.
std::vector<Eigen::Matrix3Xd> CandidatePoints(const CandidateSegmentation& c, const RgbdFrame& frame) {
  std::vector<std::vector<Eigen::Vector3d>> lists(c.candidates.size());
  for (int v = 0; v < c.ids.rows; ++v) {
    const int32_t* row = c.ids.ptr<int32_t>(v);
    for (int u = 0; u < c.ids.cols; ++u) {
      const float z = frame.depth_m.at<float>(v, u);
      if (row[u] == kNoInstance || !(z > 0.0f) || !std::isfinite(z)) continue;  // filled holes have no depth
      lists[static_cast<size_t>(row[u] - 1)].push_back(frame.intrinsics.Unproject(u, v, z));
    }
  }
  std::vector<Eigen::Matrix3Xd> points;
  for (const auto& list : lists) {
    Eigen::Matrix3Xd m(3, static_cast<Eigen::Index>(list.size()));
    for (size_t i = 0; i < list.size(); ++i) m.col(static_cast<Eigen::Index>(i)) = list[i];
    points.push_back(std::move(m));
  }
  return points;
}

}  // namespace

void FindInstancesOptions::Check() const {
  candidates.Check();
  if (!(min_score >= 0 && min_score <= 1))
    throw std::invalid_argument("FindInstancesOptions.min_score must be in [0, 1]");
}

FoundInstances FindInstances(const RgbdFrame& frame, const ObjectClassifier& classifier,
                             const FindInstancesOptions& options) {
  options.Check();
  FoundInstances out;
  const auto start = Clock::now();
  CandidateSegmentation c = FindCandidates(frame, options.candidates);
  out.candidates_ms = MsSince(start);
  const auto classify_start = Clock::now();
  out.plane = c.plane;
  out.plane_reason = c.plane_reason;
  for (const RejectedCandidate& r : c.rejected) out.rejected.push_back({r, std::nullopt});
  const std::vector<Eigen::Matrix3Xd> points = CandidatePoints(c, frame);
  std::optional<Eigen::Vector3d> up;
  if (c.plane) up = c.plane->normal_in_camera;
  std::vector<int32_t> new_id(c.candidates.size() + 1, kNoInstance);
  for (size_t k = 0; k < c.candidates.size(); ++k) {
    const Candidate& candidate = c.candidates[k];
    if (points[k].cols() < 16) {  // only pixels whose holes were filled: nothing to classify
      out.rejected.push_back({{candidate.num_pixels, candidate.box, candidate.extent_m,
                               std::to_string(points[k].cols()) + " pixels with depth (fewer than 16)"},
                              std::nullopt});
      continue;
    }
    const ClassScores scores = classifier.Classify({points[k], up});
    std::string reason;
    if (scores.best == kNoneClass) {
      reason = "none of the six categories (" + Percent(scores.best_probability) + "; most likely a " +
               std::string(Name(scores.best_category)) + " at " + Percent(scores.best_category_probability) + ")";
    } else if (scores.best_probability < options.min_score) {
      reason = std::string(Name(scores.best_category)) + " at " + Percent(scores.best_probability) + ", below " +
               Percent(options.min_score);
    }
    if (!reason.empty()) {
      out.rejected.push_back({{candidate.num_pixels, candidate.box, candidate.extent_m, reason}, scores});
      continue;
    }
    FoundInstance found{
        .candidate = candidate, .category = scores.best_category, .score = scores.best_probability, .scores = scores};
    found.candidate.id = static_cast<int32_t>(out.instances.size()) + 1;
    new_id[static_cast<size_t>(candidate.id)] = found.candidate.id;
    out.instances.push_back(found);
  }
  out.ids = cv::Mat(c.ids.size(), CV_32SC1, cv::Scalar(kNoInstance));
  for (int v = 0; v < c.ids.rows; ++v) {
    for (int u = 0; u < c.ids.cols; ++u) {
      const int32_t id = c.ids.at<int32_t>(v, u);
      if (id != kNoInstance) out.ids.at<int32_t>(v, u) = new_id[static_cast<size_t>(id)];
    }
  }
  out.classify_ms = MsSince(classify_start);
  return out;
}

void UseFoundInstances(const FoundInstances& found, FrameData& data) {
  data.frame.instance_ids = found.ids.clone();
  data.frame.instances.clear();
  for (const FoundInstance& f : found.instances) {
    InstanceAnnotation a;
    a.instance_id = f.candidate.id;
    a.category = f.category;
    a.score = f.score;
    data.frame.instances.push_back(a);
  }
  data.imperfect_instance_ids = cv::Mat();
}

void InstanceFindingOptions::Check() const {
  find.Check();
  if (min_visible_pixels < 1) throw std::invalid_argument("InstanceFindingOptions.min_visible_pixels must be >= 1");
  if (!(min_iou > 0 && min_iou <= 1)) throw std::invalid_argument("InstanceFindingOptions.min_iou must be in (0, 1]");
  if (max_frames < 0) throw std::invalid_argument("InstanceFindingOptions.max_frames must be >= 0");
}

FoundInstances NameCandidatesByTruth(const RgbdFrame& frame, const CandidateOptions& options, double min_iou) {
  FoundInstances out;
  const auto start = Clock::now();
  const CandidateSegmentation c = FindCandidates(frame, options);
  out.candidates_ms = MsSince(start);
  out.plane = c.plane;
  out.plane_reason = c.plane_reason;
  out.ids = c.ids;
  const std::vector<CandidateMatch> matches = MatchCandidates(c, frame, min_iou);
  for (size_t k = 0; k < c.candidates.size(); ++k) {
    const InstanceAnnotation* truth = frame.FindInstance(matches[k].instance_id);
    out.instances.push_back({.candidate = c.candidates[k],
                             .category = truth ? truth->category : Category::kBottle,
                             .score = 1.0,
                             .scores = {}});
  }
  return out;
}

InstanceFindingSummary EvaluateInstanceFinding(const Dataset& dataset, const ObjectClassifier* classifier,
                                               const InstanceFindingOptions& options) {
  options.Check();
  InstanceFindingSummary s;
  size_t n = dataset.NumFrames();
  if (options.max_frames > 0) n = std::min(n, static_cast<size_t>(options.max_frames));
  Progress progress("instances", n);
  for (size_t i = 0; i < n; ++i) {
    FrameData data;
    try {
      data = dataset.ReadFrame(i);
    } catch (const std::exception& e) {
      LOG(ERROR) << dataset.FrameName(i) << ": " << e.what();
      continue;
    }
    const FoundInstances found = classifier
                                     ? FindInstances(data.frame, *classifier, options.find)
                                     : NameCandidatesByTruth(data.frame, options.find.candidates, options.min_iou);
    ++s.num_frames;
    s.num_without_plane += !found.plane;
    s.candidates_ms += found.candidates_ms;
    s.classify_ms += found.classify_ms;
    // The found instances as candidates, to match them as the examples are.
    CandidateSegmentation as_candidates;
    as_candidates.ids = found.ids;
    for (const FoundInstance& f : found.instances) as_candidates.candidates.push_back(f.candidate);
    const std::vector<CandidateMatch> matches = MatchCandidates(as_candidates, data.frame, options.min_iou);
    std::map<int32_t, int> visible;
    for (int v = 0; v < data.frame.instance_ids.rows; ++v)
      for (int u = 0; u < data.frame.instance_ids.cols; ++u) ++visible[data.frame.instance_ids.at<int32_t>(v, u)];
    std::map<int32_t, bool> recalled;
    for (size_t k = 0; k < found.instances.size(); ++k) {
      ++s.num_found;
      const InstanceAnnotation* truth =
          matches[k].instance_id == kNoInstance ? nullptr : data.frame.FindInstance(matches[k].instance_id);
      if (!truth) {
        ++s.num_false;
        continue;
      }
      ++s.num_matched;
      s.num_right_category += truth->category == found.instances[k].category;
      recalled[truth->instance_id] = true;
    }
    for (const InstanceAnnotation& a : data.frame.instances) {
      if (visible[a.instance_id] < options.min_visible_pixels) continue;
      ++s.num_objects;
      s.num_recalled += recalled.count(a.instance_id) > 0;
    }
    progress.Advance(1);
  }
  if (s.num_frames > 0) {
    s.candidates_ms /= s.num_frames;
    s.classify_ms /= s.num_frames;
  }
  return s;
}

}  // namespace gcasp
