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

// Why an object no found instance covers was missed (InstanceFindingSummary).
MissReason WhyMissed(int32_t instance_id, const CandidateSegmentation& c, const std::vector<CandidateMatch>& matches,
                     const cv::Mat& truth_ids) {
  for (const CandidateMatch& m : matches)
    if (m.instance_id == instance_id) return MissReason::kByClassifier;
  std::map<int32_t, int> in_candidate;
  int pixels = 0;
  for (int v = 0; v < truth_ids.rows; ++v) {
    for (int u = 0; u < truth_ids.cols; ++u) {
      if (truth_ids.at<int32_t>(v, u) != instance_id) continue;
      ++pixels;
      if (const int32_t k = c.ids.at<int32_t>(v, u); k != kNoInstance) ++in_candidate[k];
    }
  }
  int most = 0, all = 0;
  for (const auto& [k, n] : in_candidate) {
    most = std::max(most, n);
    all += n;
  }
  if (2 * most >= pixels) return MissReason::kMerged;
  return 2 * all >= pixels ? MissReason::kSplit : MissReason::kUncovered;
}

}  // namespace

const char* Name(MissReason reason) {
  switch (reason) {
    case MissReason::kUncovered:
      return "uncovered";
    case MissReason::kMerged:
      return "merged";
    case MissReason::kSplit:
      return "split";
    case MissReason::kByClassifier:
      return "by_classifier";
  }
  return "?";
}

void FindInstancesOptions::Check() const {
  candidates.Check();
  if (!(min_score >= 0 && min_score <= 1))
    throw std::invalid_argument("FindInstancesOptions.min_score must be in [0, 1]");
  if (min_join_border_px < 1) throw std::invalid_argument("FindInstancesOptions.min_join_border_px must be >= 1");
  if (!(max_join_gap_m > 0)) throw std::invalid_argument("FindInstancesOptions.max_join_gap_m must be > 0");
  if (!(colour_split_edge >= 0)) throw std::invalid_argument("FindInstancesOptions.colour_split_edge must be >= 0");
}

namespace {

// One candidate, or several joined, with what the classifier says of it.
struct Piece {
  std::vector<size_t> parts;  // indices into CandidateSegmentation::candidates
  Eigen::Matrix3Xd points_in_camera;
  // The parts' outlines summed (a joined piece's counts the pixels where
  // its parts meet too: its border share is a little low).
  OutlineCount outline;
  ClassScores scores;
  // Its probability of being the category it would be taken as (0 when it is not taken).
  double taken_probability = 0.0;
};

Piece ClassifiedPiece(std::vector<size_t> parts, Eigen::Matrix3Xd points, const OutlineCount& outline,
                      const std::optional<Eigen::Vector3d>& up, const ObjectClassifier& classifier, double min_score) {
  Piece p;
  p.parts = std::move(parts);
  p.points_in_camera = std::move(points);
  p.outline = outline;
  p.scores = classifier.Classify({p.points_in_camera, up, outline.BorderShare()});
  if (p.scores.best != kNoneClass && p.scores.best_probability >= min_score)
    p.taken_probability = p.scores.best_probability;
  return p;
}

// Joins neighbouring pieces whose union the classifier takes with more
// probability than either part, where at most one part is taken or both
// are taken as the union's category: an object the candidates parted (a
// laptop's lid and base at the hinge, a mug's handle, a bowl's inside and
// outside). Two objects side by side stay apart: the classifier learnt
// such unions as "none" or as the larger one's category. Best union
// first, until none gains.
void JoinPiecesByClass(const CandidateSegmentation& c, const cv::Mat& depth_m, const std::optional<Eigen::Vector3d>& up,
                       const ObjectClassifier& classifier, const FindInstancesOptions& options,
                       std::vector<Piece>& pieces) {
  std::vector<int> piece_of(c.candidates.size(), -1);
  const auto index_parts = [&] {
    std::fill(piece_of.begin(), piece_of.end(), -1);
    for (size_t p = 0; p < pieces.size(); ++p)
      for (const size_t k : pieces[p].parts) piece_of[k] = static_cast<int>(p);
  };
  index_parts();
  const std::map<std::pair<size_t, size_t>, int> borders =
      NeighbouringCandidates(c.ids, depth_m, options.max_join_gap_m);
  for (;;) {
    std::map<std::pair<int, int>, int> shared;
    for (const auto& [key, n] : borders) {
      const int a = piece_of[key.first], b = piece_of[key.second];
      if (a >= 0 && b >= 0 && a != b) shared[{std::min(a, b), std::max(a, b)}] += n;
    }
    std::optional<Piece> best;
    std::pair<int, int> best_pair;
    for (const auto& [pair, n] : shared) {
      const Piece &a = pieces[static_cast<size_t>(pair.first)], &b = pieces[static_cast<size_t>(pair.second)];
      if (n < options.min_join_border_px) continue;
      const bool both_taken = a.taken_probability > 0 && b.taken_probability > 0;
      if (both_taken && a.scores.best != b.scores.best) continue;
      std::vector<size_t> parts = a.parts;
      parts.insert(parts.end(), b.parts.begin(), b.parts.end());
      Eigen::Matrix3Xd points(3, a.points_in_camera.cols() + b.points_in_camera.cols());
      points << a.points_in_camera, b.points_in_camera;
      const OutlineCount outline{a.outline.outline_pixels + b.outline.outline_pixels,
                                 a.outline.border_pixels + b.outline.border_pixels};
      Piece joined = ClassifiedPiece(std::move(parts), std::move(points), outline, up, classifier, options.min_score);
      if (joined.taken_probability <= std::max(a.taken_probability, b.taken_probability)) continue;
      if (both_taken && joined.scores.best != a.scores.best) continue;
      if (!best || joined.taken_probability > best->taken_probability) {
        best = std::move(joined);
        best_pair = pair;
      }
    }
    if (!best) return;
    pieces[static_cast<size_t>(best_pair.first)] = std::move(*best);
    pieces.erase(pieces.begin() + best_pair.second);
    index_parts();
  }
}

// The piece as one candidate: its parts' pixels, box and outline, the
// extent of all its points.
Candidate PieceCandidate(const Piece& piece, const CandidateSegmentation& c) {
  Candidate out = c.candidates[piece.parts.front()];
  for (size_t i = 1; i < piece.parts.size(); ++i) {
    const Candidate& part = c.candidates[piece.parts[i]];
    out.num_pixels += part.num_pixels;
    out.box |= part.box;
  }
  out.outline_pixels = piece.outline.outline_pixels;
  out.border_pixels = piece.outline.border_pixels;
  out.border_share = piece.outline.BorderShare();
  if (piece.parts.size() > 1) out.extent_m = CandidateExtent(piece.points_in_camera, c.plane);
  return out;
}

std::string RejectionByClass(const ClassScores& scores, double min_score) {
  if (scores.best == kNoneClass) {
    return "none of the six categories (" + Percent(scores.best_probability) + "; most likely a " +
           std::string(Name(scores.best_category)) + " at " + Percent(scores.best_category_probability) + ")";
  }
  return std::string(Name(scores.best_category)) + " at " + Percent(scores.best_probability) + ", below " +
         Percent(min_score);
}

}  // namespace

FoundInstances ClassifyCandidates(const RgbdFrame& frame, const CandidateSegmentation& c,
                                  const ObjectClassifier& classifier, const FindInstancesOptions& options) {
  options.Check();
  FoundInstances out;
  const auto classify_start = Clock::now();
  out.plane = c.plane;
  out.plane_reason = c.plane_reason;
  for (const RejectedCandidate& r : c.rejected) out.rejected.push_back({r, std::nullopt});
  std::vector<Eigen::Matrix3Xd> points = CandidatePoints(c, frame);
  std::optional<Eigen::Vector3d> up;
  if (c.plane) up = c.plane->normal_in_camera;
  std::vector<Piece> pieces;
  for (size_t k = 0; k < c.candidates.size(); ++k) {
    const Candidate& candidate = c.candidates[k];
    if (points[k].cols() < 16) {  // only pixels whose holes were filled: nothing to classify
      out.rejected.push_back({{candidate.num_pixels, candidate.box, candidate.extent_m,
                               std::to_string(points[k].cols()) + " pixels with depth (fewer than 16)"},
                              std::nullopt});
      continue;
    }
    const OutlineCount outline{candidate.outline_pixels, candidate.border_pixels};
    pieces.push_back(ClassifiedPiece({k}, std::move(points[k]), outline, up, classifier, options.min_score));
  }
  if (options.join_by_class) JoinPiecesByClass(c, frame.depth_m, up, classifier, options, pieces);
  std::vector<int32_t> new_id(c.candidates.size() + 1, kNoInstance);
  for (const Piece& piece : pieces) {
    const Candidate candidate = PieceCandidate(piece, c);
    if (piece.taken_probability == 0) {
      out.rejected.push_back(
          {{candidate.num_pixels, candidate.box, candidate.extent_m, RejectionByClass(piece.scores, options.min_score)},
           piece.scores});
      continue;
    }
    FoundInstance found{.candidate = candidate,
                        .category = piece.scores.best_category,
                        .score = piece.scores.best_probability,
                        .scores = piece.scores};
    found.candidate.id = static_cast<int32_t>(out.instances.size()) + 1;
    for (const size_t k : piece.parts) new_id[static_cast<size_t>(c.candidates[k].id)] = found.candidate.id;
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

namespace {

// For each instance of `found`, how many of its pixels lie in each
// candidate of `c` (by candidate id).
std::vector<std::map<int32_t, int>> InstancePixelsByCandidate(const FoundInstances& found,
                                                              const CandidateSegmentation& c) {
  std::vector<std::map<int32_t, int>> count(found.instances.size());
  for (int v = 0; v < found.ids.rows; ++v) {
    for (int u = 0; u < found.ids.cols; ++u) {
      const int32_t id = found.ids.at<int32_t>(v, u), k = c.ids.at<int32_t>(v, u);
      if (id != kNoInstance && k != kNoInstance) ++count[static_cast<size_t>(id - 1)][k];
    }
  }
  return count;
}

// The candidate id holding most of each instance's pixels (kNoInstance for none).
std::vector<int> MostPixels(const std::vector<std::map<int32_t, int>>& count) {
  std::vector<int> region;
  for (const auto& histogram : count) {
    int best = kNoInstance, most = 0;
    for (const auto& [k, n] : histogram) {
      if (n > most) {
        most = n;
        best = k;
      }
    }
    region.push_back(best);
  }
  return region;
}

// The instances of `plain` (candidates without colour edges, `c`), except
// where, in one of c's candidates, `colour` (the same frame's candidates
// split at colour edges too) finds more instances: there colour's (a plain
// instance is dropped where colour's answer is kept in the candidate that
// holds most of it). Colour edges part objects that touch (a mug against a
// box), but also an object's parts of other colours (a camera's lens),
// which the classifier then takes as one object or none. The rejected
// candidates are the plain ones, and colour's inside the regions where
// colour's answer is kept.
FoundInstances PreferColourSplits(const FoundInstances& plain, const FoundInstances& colour,
                                  const CandidateSegmentation& c) {
  const std::vector<std::map<int32_t, int>> plain_pixels = InstancePixelsByCandidate(plain, c);
  const std::vector<int> plain_region = MostPixels(plain_pixels);
  const std::vector<int> colour_region = MostPixels(InstancePixelsByCandidate(colour, c));
  // A plain instance counts in every candidate it holds pixels of (one
  // joined from a laptop's lid and base counts in both), a colour one in
  // the candidate that holds most of it.
  std::map<int, int> plain_count, colour_count;
  for (const auto& histogram : plain_pixels)
    for (const auto& [k, n] : histogram) ++plain_count[k];
  for (const int r : colour_region) ++colour_count[r];
  const auto use_colour = [&](int r) { return r != kNoInstance && colour_count[r] > plain_count[r]; };
  FoundInstances out;
  out.plane = plain.plane;
  out.plane_reason = plain.plane_reason;
  // Rejected: the plain ones, except in a region colour's answer took: its
  // pieces rejected there instead.
  std::vector<cv::Rect> taken_regions;
  for (const int r : colour_region)
    if (use_colour(r)) taken_regions.push_back(c.candidates[static_cast<size_t>(r - 1)].box);
  const auto in_taken_region = [&](const cv::Rect& box) {
    for (const cv::Rect& region : taken_regions)
      if ((box & region) == box) return true;
    return false;
  };
  for (const ClassifiedCandidate& r : plain.rejected)
    if (!in_taken_region(r.candidate.box)) out.rejected.push_back(r);
  for (const ClassifiedCandidate& r : colour.rejected)
    if (in_taken_region(r.candidate.box)) out.rejected.push_back(r);
  out.classify_ms = plain.classify_ms + colour.classify_ms;
  // The kept instances renumbered, then their pixels in one pass (colour's
  // over plain's where both hold a pixel).
  std::vector<int32_t> plain_id(plain.instances.size() + 1, kNoInstance),
      colour_id(colour.instances.size() + 1, kNoInstance);
  const auto take = [&](const FoundInstance& f, std::vector<int32_t>& new_id) {
    out.instances.push_back(f);
    out.instances.back().candidate.id = new_id[static_cast<size_t>(f.candidate.id)] =
        static_cast<int32_t>(out.instances.size());
  };
  for (size_t k = 0; k < plain.instances.size(); ++k)
    if (!use_colour(plain_region[k])) take(plain.instances[k], plain_id);
  for (size_t k = 0; k < colour.instances.size(); ++k)
    if (use_colour(colour_region[k])) take(colour.instances[k], colour_id);
  out.ids = cv::Mat(plain.ids.size(), CV_32SC1, cv::Scalar(kNoInstance));
  for (int v = 0; v < out.ids.rows; ++v) {
    for (int u = 0; u < out.ids.cols; ++u) {
      const int32_t p = plain.ids.at<int32_t>(v, u), q = colour.ids.at<int32_t>(v, u);
      const int32_t from_colour = q == kNoInstance ? kNoInstance : colour_id[static_cast<size_t>(q)];
      const int32_t from_plain = p == kNoInstance ? kNoInstance : plain_id[static_cast<size_t>(p)];
      out.ids.at<int32_t>(v, u) = from_colour != kNoInstance ? from_colour : from_plain;
    }
  }
  return out;
}

}  // namespace

FoundInstances ClassifyCandidatePair(const RgbdFrame& frame, const CandidatePair& pair,
                                     const ObjectClassifier& classifier, const FindInstancesOptions& options) {
  FoundInstances out = ClassifyCandidates(frame, pair.plain, classifier, options);
  if (!pair.colour_split) return out;
  const CandidateSegmentation changed = CandidatesChangedBy(*pair.colour_split, pair.plain);
  if (changed.candidates.empty()) return out;
  return PreferColourSplits(out, ClassifyCandidates(frame, changed, classifier, options), pair.plain);
}

FoundInstances FindInstances(const RgbdFrame& frame, const ObjectClassifier& classifier,
                             const FindInstancesOptions& options) {
  options.Check();
  const auto start = Clock::now();
  const CandidatePair pair = FindCandidatesAndColourSplit(frame, options.candidates, options.colour_split_edge);
  const double candidates_ms = MsSince(start);
  FoundInstances out = ClassifyCandidatePair(frame, pair, classifier, options);
  out.candidates_ms = candidates_ms;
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
  data.mask_source = "found";
}

std::vector<CandidateMatch> MatchFoundInstances(const FoundInstances& found, const RgbdFrame& frame, double min_iou) {
  CandidateSegmentation as_candidates;
  as_candidates.ids = found.ids;
  for (const FoundInstance& f : found.instances) as_candidates.candidates.push_back(f.candidate);
  return MatchCandidates(as_candidates, frame, min_iou);
}

void InstanceFindingOptions::Check() const {
  find.Check();
  if (min_visible_pixels < 1) throw std::invalid_argument("InstanceFindingOptions.min_visible_pixels must be >= 1");
  if (!(min_iou > 0 && min_iou <= 1)) throw std::invalid_argument("InstanceFindingOptions.min_iou must be in (0, 1]");
  if (max_frames < 0) throw std::invalid_argument("InstanceFindingOptions.max_frames must be >= 0");
}

namespace {

// The candidates as instances, each named by the object it covers.
FoundInstances NamedByTruth(const CandidateSegmentation& c, const RgbdFrame& frame, double min_iou) {
  FoundInstances out;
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

}  // namespace

FoundInstances NameCandidatesByTruth(const RgbdFrame& frame, const CandidateOptions& options, double min_iou) {
  const auto start = Clock::now();
  const CandidateSegmentation c = FindCandidates(frame, options);
  const double candidates_ms = MsSince(start);
  FoundInstances out = NamedByTruth(c, frame, min_iou);
  out.candidates_ms = candidates_ms;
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
    // One segmentation for the instances and for saying why an object was missed.
    const auto start = Clock::now();
    const CandidatePair pair = FindCandidatesAndColourSplit(data.frame, options.find.candidates,
                                                            classifier ? options.find.colour_split_edge : 0.0);
    const CandidateSegmentation& candidates = pair.plain;
    const double candidates_ms = MsSince(start);
    FoundInstances found = classifier ? ClassifyCandidatePair(data.frame, pair, *classifier, options.find)
                                      : NamedByTruth(candidates, data.frame, options.min_iou);
    found.candidates_ms = candidates_ms;
    ++s.num_frames;
    s.num_without_plane += !found.plane;
    s.candidates_ms += found.candidates_ms;
    s.classify_ms += found.classify_ms;
    const std::vector<CandidateMatch> matches = MatchFoundInstances(found, data.frame, options.min_iou);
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
    const std::vector<CandidateMatch> candidate_matches = MatchCandidates(candidates, data.frame, options.min_iou);
    for (const InstanceAnnotation& a : data.frame.instances) {
      if (visible[a.instance_id] < options.min_visible_pixels) continue;
      const size_t category = static_cast<size_t>(Id(a.category) - 1);
      ++s.num_objects;
      ++s.objects_by_category[category];
      if (recalled.count(a.instance_id)) {
        ++s.num_recalled;
        ++s.recalled_by_category[category];
      } else {
        const MissReason why = WhyMissed(a.instance_id, candidates, candidate_matches, data.frame.instance_ids);
        s.missed.push_back({data.frame.name, a.instance_id, a.category, visible[a.instance_id], why});
        ++s.missed_by_reason[static_cast<size_t>(why)];
      }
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
