// Category-level mean average precision, exactly as the reference evaluator
// (SPD's `compute_mAP`, the one gCasp, SGPA and most later work report
// with): per-class greedy matching by 3D IoU in score order; pose matching
// only among the prediction/ground-truth pairs matched at IoU
// `iou_pose_threshold`; VOC-style AP with the precision envelope.
#pragma once

#include <array>
#include <optional>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "gcasp/core/category.h"
#include "gcasp/eval/box_iou.h"

namespace gcasp {

// Ground truth and predictions of one frame, as the benchmark files hold
// them. Matrices are 4x4 [sR | t] camera_from_object in metres; sizes are
// NOCS box extents.
struct EvalFrame {
  // The frame's name in its dataset (e.g. "CAMERA/val/00000/0000"); empty
  // when unknown. Not used by the metrics; lets `gcasp render --objects`
  // find a prediction's frame.
  std::string name;

  std::vector<Category> gt_categories;
  std::vector<Eigen::Matrix4d> gt_camera_from_object;
  std::vector<Eigen::Vector3d> gt_sizes;
  // Mugs only: whether the handle is visible; ignored for other classes.
  std::vector<bool> gt_handle_visible;

  std::vector<Category> pred_categories;
  std::vector<Eigen::Matrix4d> pred_camera_from_object;
  std::vector<Eigen::Vector3d> pred_sizes;
  std::vector<double> pred_scores;

  // Throws std::invalid_argument naming the field whose length disagrees.
  void Check() const;
};

struct MapOptions {
  // IoU thresholds in [0, 1]; the reference uses i / 100 for i = 0..100.
  std::vector<double> iou_thresholds;
  // Rotation thresholds, degrees; the reference uses 0..60 step 1.
  std::vector<double> degree_thresholds;
  // Translation thresholds, centimetres; the reference uses 0..10 step 0.5.
  std::vector<double> shift_thresholds_cm;
  // Pose APs only consider pairs matched at this IoU; must be one of
  // iou_thresholds when use_matches_for_pose.
  double iou_pose_threshold = 0.1;
  // Whether pose matching is restricted as above (the reference: true).
  bool use_matches_for_pose = true;
  // The IoU formula; kLegacy reproduces published numbers.
  IouMode iou_mode = IouMode::kLegacy;

  // The reference's settings.
  MapOptions();
  // Throws std::invalid_argument naming the offending field.
  void Check() const;
};

struct MapResult {
  std::vector<double> iou_thresholds;
  std::vector<double> degree_thresholds;
  std::vector<double> shift_thresholds_cm;
  // ap[c] for categories c = 0..5 (id - 1), ap[6] is the mean of the six.
  // iou_ap[c][t]: AP at iou_thresholds[t].
  std::array<std::vector<double>, kNumCategories + 1> iou_ap;
  // pose_ap[c][d * num_shift + s]: AP at degree_thresholds[d] and
  // shift_thresholds_cm[s].
  std::array<std::vector<double>, kNumCategories + 1> pose_ap;
  // Ground truth and prediction counts per category.
  std::array<int, kNumCategories> num_gt{};
  std::array<int, kNumCategories> num_pred{};

  // AP at a threshold that is one of the evaluated ones (exact match, else
  // std::invalid_argument). category: nothing = the mean.
  double IouAp(std::optional<Category> category, double iou_threshold) const;
  double PoseAp(std::optional<Category> category, double degrees, double shift_cm) const;
};

// The seven numbers of the benchmark tables.
struct StandardMetrics {
  double iou25 = 0, iou50 = 0, iou75 = 0;
  double deg5_cm2 = 0, deg5_cm5 = 0, deg10_cm2 = 0, deg10_cm5 = 0;
};
StandardMetrics GetStandardMetrics(const MapResult& result, std::optional<Category> category);

// Computes the APs over all frames. Options are checked (throws).
MapResult ComputeMap(const std::vector<EvalFrame>& frames, const MapOptions& options = MapOptions());

}  // namespace gcasp
