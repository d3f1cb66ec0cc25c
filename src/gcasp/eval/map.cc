#include "gcasp/eval/map.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numeric>
#include <stdexcept>
#include <string>

#include "gcasp/core/logging.h"
#include "gcasp/eval/pose_error.h"

namespace gcasp {
namespace {

// The indices that sort `values` ascending, ties in index order (stable).
template <typename T>
std::vector<int> ArgsortAscending(const std::vector<T>& values) {
  std::vector<int> order(values.size());
  std::iota(order.begin(), order.end(), 0);
  std::stable_sort(order.begin(), order.end(), [&](int a, int b) { return values[a] < values[b]; });
  return order;
}

// The reference sorts with numpy's argsort, which for the short per-frame
// arrays is an insertion sort (stable); "[::-1]" then reverses. This
// reproduces its order, ties included.
template <typename T>
std::vector<int> ArgsortDescendingLikeNumpy(const std::vector<T>& values) {
  std::vector<int> order = ArgsortAscending(values);
  std::reverse(order.begin(), order.end());
  return order;
}

// One class's instances of one frame.
struct ClassObjects {
  std::vector<Eigen::Matrix4d> rts;
  std::vector<Eigen::Vector3d> sizes;
  std::vector<bool> handle_visible;  // ground truth only
  std::vector<double> scores;        // predictions only
};

// Matched prediction flags (per prediction, in accumulated order) and scores,
// plus the ground-truth count, for one class and one threshold setting.
struct ApAccumulator {
  std::vector<char> matched;
  std::vector<double> scores;
  int num_gt = 0;
};

// compute_ap_and_acc of the reference, recall in float32 as there.
double ComputeAp(const ApAccumulator& acc) {
  const std::vector<int> order = ArgsortDescendingLikeNumpy(acc.scores);
  const size_t n = order.size();
  // Predictions of a class without ground truth: the reference divides by
  // zero and gets NaN (the table says n/a); said here without the division.
  if (acc.num_gt == 0 && n > 0) return std::numeric_limits<double>::quiet_NaN();
  std::vector<double> precisions(n + 2, 0.0), recalls(n + 2, 0.0);
  recalls[n + 1] = 1.0;
  int cumulative = 0;
  for (size_t k = 0; k < n; ++k) {
    cumulative += acc.matched[order[k]] ? 1 : 0;
    precisions[k + 1] = static_cast<double>(cumulative) / static_cast<double>(k + 1);
    const float recall = static_cast<float>(cumulative) / static_cast<float>(acc.num_gt);
    recalls[k + 1] = static_cast<double>(recall);
  }
  for (size_t i = n + 1; i-- > 0;) precisions[i] = std::max(precisions[i], precisions[i + 1]);
  double ap = 0.0;
  for (size_t i = 1; i < n + 2; ++i) {
    if (recalls[i - 1] != recalls[i]) ap += (recalls[i] - recalls[i - 1]) * precisions[i];
  }
  return ap;
}

size_t IndexOf(const std::vector<double>& values, double value, const char* what) {
  const auto it = std::find(values.begin(), values.end(), value);
  if (it == values.end()) {
    throw std::invalid_argument(std::string(what) + " " + std::to_string(value) +
                                " is not among the evaluated thresholds");
  }
  return static_cast<size_t>(it - values.begin());
}

void CheckThresholds(const std::vector<double>& values, const char* field) {
  if (values.empty()) throw std::invalid_argument(std::string("MapOptions.") + field + " is empty");
  for (double v : values) {
    if (!std::isfinite(v) || v < 0.0) {
      throw std::invalid_argument(std::string("MapOptions.") + field + " must hold finite values >= 0, got " +
                                  std::to_string(v));
    }
  }
}

}  // namespace

void EvalFrame::Check() const {
  const size_t num_gt = gt_categories.size();
  if (gt_camera_from_object.size() != num_gt)
    throw std::invalid_argument("gt_RTs has " + std::to_string(gt_camera_from_object.size()) +
                                " entries, gt_class_ids " + std::to_string(num_gt));
  if (gt_sizes.size() != num_gt)
    throw std::invalid_argument("gt_scales has " + std::to_string(gt_sizes.size()) + " entries, gt_class_ids " +
                                std::to_string(num_gt));
  if (gt_handle_visible.size() != num_gt)
    throw std::invalid_argument("gt_handle_visibility has " + std::to_string(gt_handle_visible.size()) +
                                " entries, gt_class_ids " + std::to_string(num_gt));
  const size_t num_pred = pred_categories.size();
  if (pred_camera_from_object.size() != num_pred)
    throw std::invalid_argument("pred_RTs has " + std::to_string(pred_camera_from_object.size()) +
                                " entries, pred_class_ids " + std::to_string(num_pred));
  if (pred_sizes.size() != num_pred)
    throw std::invalid_argument("pred_scales has " + std::to_string(pred_sizes.size()) + " entries, pred_class_ids " +
                                std::to_string(num_pred));
  if (pred_scores.size() != num_pred)
    throw std::invalid_argument("pred_scores has " + std::to_string(pred_scores.size()) + " entries, pred_class_ids " +
                                std::to_string(num_pred));
}

MapOptions::MapOptions() {
  for (int i = 0; i <= 100; ++i) iou_thresholds.push_back(i / 100.0);
  for (int i = 0; i <= 60; ++i) degree_thresholds.push_back(i);
  for (int i = 0; i <= 20; ++i) shift_thresholds_cm.push_back(i / 2.0);
}

void MapOptions::Check() const {
  CheckThresholds(iou_thresholds, "iou_thresholds");
  CheckThresholds(degree_thresholds, "degree_thresholds");
  CheckThresholds(shift_thresholds_cm, "shift_thresholds_cm");
  if (use_matches_for_pose &&
      std::find(iou_thresholds.begin(), iou_thresholds.end(), iou_pose_threshold) == iou_thresholds.end()) {
    throw std::invalid_argument("MapOptions.iou_pose_threshold " + std::to_string(iou_pose_threshold) +
                                " must be one of iou_thresholds");
  }
}

double MapResult::IouAp(std::optional<Category> category, double iou_threshold) const {
  const size_t c = category ? Id(*category) - 1 : kNumCategories;
  return iou_ap[c][IndexOf(iou_thresholds, iou_threshold, "IoU threshold")];
}

double MapResult::PoseAp(std::optional<Category> category, double degrees, double shift_cm) const {
  const size_t c = category ? Id(*category) - 1 : kNumCategories;
  const size_t d = IndexOf(degree_thresholds, degrees, "degree threshold");
  const size_t s = IndexOf(shift_thresholds_cm, shift_cm, "shift threshold");
  return pose_ap[c][d * shift_thresholds_cm.size() + s];
}

StandardMetrics GetStandardMetrics(const MapResult& result, std::optional<Category> category) {
  StandardMetrics m;
  m.iou25 = result.IouAp(category, 0.25);
  m.iou50 = result.IouAp(category, 0.50);
  m.iou75 = result.IouAp(category, 0.75);
  m.deg5_cm2 = result.PoseAp(category, 5, 2);
  m.deg5_cm5 = result.PoseAp(category, 5, 5);
  m.deg10_cm2 = result.PoseAp(category, 10, 2);
  m.deg10_cm5 = result.PoseAp(category, 10, 5);
  return m;
}

namespace {

// The thresholds ComputeMap matches at: the options', with 360 degrees and
// 100 cm appended as the reference does (and not reported).
struct Thresholds {
  std::vector<double> iou, degree, shift;
  size_t pose_iou_index = 0;  // the pose IoU threshold's index (use_matches_for_pose)
};

Thresholds MatchThresholds(const MapOptions& options) {
  Thresholds t;
  t.iou = options.iou_thresholds;
  t.degree = options.degree_thresholds;
  t.degree.push_back(360.0);
  t.shift = options.shift_thresholds_cm;
  t.shift.push_back(100.0);
  t.pose_iou_index =
      options.use_matches_for_pose ? IndexOf(t.iou, options.iou_pose_threshold, "iou_pose_threshold") : 0;
  return t;
}

// The accumulators of every class: iou[c][t], pose[c][d * num_shift + s].
struct Accumulators {
  std::array<std::vector<ApAccumulator>, kNumCategories> iou, pose;
};

// One frame's ground truth and predictions of `category`, the predictions
// by decreasing score.
void GatherClass(const EvalFrame& frame, Category category, ClassObjects& gt, ClassObjects& pred) {
  for (size_t j = 0; j < frame.gt_categories.size(); ++j) {
    if (frame.gt_categories[j] != category) continue;
    gt.rts.push_back(frame.gt_camera_from_object[j]);
    gt.sizes.push_back(frame.gt_sizes[j]);
    // The reference reads handle visibility for mugs only.
    gt.handle_visible.push_back(category == Category::kMug ? frame.gt_handle_visible[j] : true);
  }
  ClassObjects unsorted;
  for (size_t i = 0; i < frame.pred_categories.size(); ++i) {
    if (frame.pred_categories[i] != category) continue;
    unsorted.rts.push_back(frame.pred_camera_from_object[i]);
    unsorted.sizes.push_back(frame.pred_sizes[i]);
    unsorted.scores.push_back(frame.pred_scores[i]);
  }
  for (int i : ArgsortDescendingLikeNumpy(unsorted.scores)) {
    pred.rts.push_back(unsorted.rts[i]);
    pred.sizes.push_back(unsorted.sizes[i]);
    pred.scores.push_back(unsorted.scores[i]);
  }
}

// Appends one frame's matched flags and scores (predictions in order) and
// its ground-truth count to `acc`.
void Accumulate(const std::vector<int>& pred_match, const std::vector<double>& scores, size_t num_gt,
                ApAccumulator& acc) {
  for (size_t i = 0; i < pred_match.size(); ++i) {
    acc.matched.push_back(pred_match[i] > -1);
    acc.scores.push_back(scores[i]);
  }
  acc.num_gt += static_cast<int>(num_gt);
}

// Greedy IoU matching at every IoU threshold, accumulated into `acc` (one
// per threshold). Returns the ground truth matched to each prediction
// (-1: none), per threshold; `gt_match` gets the reverse.
std::vector<std::vector<int>> MatchByIou(const ClassObjects& gt, const ClassObjects& pred, Category category,
                                         const Thresholds& thresholds, IouMode iou_mode,
                                         std::vector<ApAccumulator>& acc, std::vector<std::vector<int>>& gt_match) {
  const size_t num_gt = gt.rts.size(), num_pred = pred.rts.size(), num_iou = thresholds.iou.size();
  // IoU overlaps, stored in float32 as the reference does.
  std::vector<std::vector<float>> overlaps(num_pred, std::vector<float>(num_gt));
  for (size_t i = 0; i < num_pred; ++i) {
    for (size_t j = 0; j < num_gt; ++j) {
      overlaps[i][j] = static_cast<float>(SymmetricNocsBoxIoU(pred.rts[i], gt.rts[j], pred.sizes[i], gt.sizes[j],
                                                              category, category, gt.handle_visible[j], iou_mode));
    }
  }
  std::vector<std::vector<int>> pred_match(num_iou, std::vector<int>(num_pred, -1));
  gt_match.assign(num_iou, std::vector<int>(num_gt, -1));
  for (size_t t = 0; t < num_iou; ++t) {
    const double threshold = thresholds.iou[t];
    for (size_t i = 0; i < num_pred; ++i) {
      for (int j : ArgsortDescendingLikeNumpy(overlaps[i])) {
        if (overlaps[i][j] < 0.0f) break;  // no overlap defined
        if (gt_match[t][j] > -1) continue;
        const double iou = overlaps[i][j];
        if (iou < threshold) break;
        if (iou > threshold) {
          gt_match[t][j] = static_cast<int>(i);
          pred_match[t][i] = j;
          break;
        }
      }
    }
    Accumulate(pred_match[t], pred.scores, num_gt, acc[t]);
  }
  return pred_match;
}

// Greedy pose matching (candidates by rotation + translation error) at
// every degree and shift threshold, accumulated into `acc`.
void MatchByPose(const ClassObjects& gt, const ClassObjects& pred, Category category, const Thresholds& thresholds,
                 std::vector<ApAccumulator>& acc) {
  const size_t num_pred = pred.rts.size(), num_gt = gt.rts.size(), num_shift = thresholds.shift.size();
  std::vector<std::vector<PoseError>> errors(num_pred, std::vector<PoseError>(num_gt));
  std::vector<std::vector<int>> candidates(num_pred);
  for (size_t i = 0; i < num_pred; ++i) {
    std::vector<double> sum(num_gt);
    for (size_t j = 0; j < num_gt; ++j) {
      errors[i][j] = ComputePoseError(pred.rts[i], gt.rts[j], category, gt.handle_visible[j]);
      sum[j] = errors[i][j].rotation_deg + errors[i][j].translation_cm;
    }
    candidates[i] = ArgsortAscending(sum);
  }
  for (size_t d = 0; d < thresholds.degree.size(); ++d) {
    for (size_t s = 0; s < num_shift; ++s) {
      std::vector<int> gt_match(num_gt, -1);
      std::vector<int> pred_match(num_pred, -1);
      for (size_t i = 0; i < num_pred; ++i) {
        for (int j : candidates[i]) {
          if (gt_match[j] > -1) continue;
          if (errors[i][j].rotation_deg > thresholds.degree[d] || errors[i][j].translation_cm > thresholds.shift[s]) {
            continue;
          }
          gt_match[j] = static_cast<int>(i);
          pred_match[i] = j;
          break;
        }
      }
      Accumulate(pred_match, pred.scores, num_gt, acc[d * num_shift + s]);
    }
  }
}

// One frame's objects of one class: IoU matching, then pose matching among
// the pairs matched at the pose IoU threshold.
void EvaluateClass(const EvalFrame& frame, const CategoryInfo& info, const MapOptions& options,
                   const Thresholds& thresholds, MapResult& result, Accumulators& acc) {
  const Category category = info.category;
  const int c = info.id - 1;
  ClassObjects gt, pred;
  GatherClass(frame, category, gt, pred);
  result.num_gt[c] += static_cast<int>(gt.rts.size());
  result.num_pred[c] += static_cast<int>(pred.rts.size());

  std::vector<std::vector<int>> iou_gt_match;
  const std::vector<std::vector<int>> iou_pred_match =
      MatchByIou(gt, pred, category, thresholds, options.iou_mode, acc.iou[c], iou_gt_match);

  const size_t pose_iou_index = thresholds.pose_iou_index;
  ClassObjects pose_gt, pose_pred;
  for (size_t i = 0; i < pred.rts.size(); ++i) {
    if (options.use_matches_for_pose && iou_pred_match[pose_iou_index][i] < 0) continue;
    pose_pred.rts.push_back(pred.rts[i]);
    pose_pred.scores.push_back(pred.scores[i]);
  }
  for (size_t j = 0; j < gt.rts.size(); ++j) {
    if (options.use_matches_for_pose && iou_gt_match[pose_iou_index][j] < 0) continue;
    pose_gt.rts.push_back(gt.rts[j]);
    pose_gt.handle_visible.push_back(gt.handle_visible[j]);
  }
  MatchByPose(pose_gt, pose_pred, category, thresholds, acc.pose[c]);
}

// APs per class and their mean (sum, then divide, as np.mean); the
// appended 360/100 thresholds are dropped.
void ComputeAps(const Accumulators& acc, const MapOptions& options, const Thresholds& thresholds, MapResult& result) {
  const size_t num_iou = thresholds.iou.size(), num_shift = thresholds.shift.size();
  const size_t reported_degree = options.degree_thresholds.size();
  const size_t reported_shift = options.shift_thresholds_cm.size();
  result.iou_ap[kNumCategories].assign(num_iou, 0.0);
  result.pose_ap[kNumCategories].assign(reported_degree * reported_shift, 0.0);
  for (int c = 0; c < kNumCategories; ++c) {
    for (size_t t = 0; t < num_iou; ++t) {
      result.iou_ap[c].push_back(ComputeAp(acc.iou[c][t]));
      result.iou_ap[kNumCategories][t] += result.iou_ap[c][t];
    }
    for (size_t d = 0; d < reported_degree; ++d) {
      for (size_t s = 0; s < reported_shift; ++s) {
        const double ap = ComputeAp(acc.pose[c][d * num_shift + s]);
        result.pose_ap[c].push_back(ap);
        result.pose_ap[kNumCategories][d * reported_shift + s] += ap;
      }
    }
  }
  for (double& ap : result.iou_ap[kNumCategories]) ap /= kNumCategories;
  for (double& ap : result.pose_ap[kNumCategories]) ap /= kNumCategories;
}

}  // namespace

MapResult ComputeMap(const std::vector<EvalFrame>& frames, const MapOptions& options) {
  options.Check();
  const Thresholds thresholds = MatchThresholds(options);
  MapResult result;
  result.iou_thresholds = options.iou_thresholds;
  result.degree_thresholds = options.degree_thresholds;
  result.shift_thresholds_cm = options.shift_thresholds_cm;
  Accumulators acc;
  for (int c = 0; c < kNumCategories; ++c) {
    acc.iou[c].resize(thresholds.iou.size());
    acc.pose[c].resize(thresholds.degree.size() * thresholds.shift.size());
  }
  for (const EvalFrame& frame : frames) {
    frame.Check();
    for (const CategoryInfo& info : AllCategories()) EvaluateClass(frame, info, options, thresholds, result, acc);
  }
  ComputeAps(acc, options, thresholds, result);
  return result;
}

}  // namespace gcasp
