// Inspection of a dataset before anything is estimated: for each frame and
// instance, what the depth and masks give (valid points, depth range,
// extent), whether annotations are consistent, and where ground truth
// exists, how well it agrees with the depth. Writes per-object point clouds,
// an overlay picture per frame and a JSON report, for visual QA of captures.
#pragma once

#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "gcasp/core/frame.h"
#include "gcasp/io/dataset.h"

namespace gcasp {

struct InspectOptions {
  // Results go to <output_dir>/<frame name>/ and <output_dir>/report.json.
  std::filesystem::path output_dir = "outputs/inspect";
  // Write objects/<id>_<category>.ply (binary PLY, coloured points, metres,
  // camera frame) per instance.
  bool write_point_clouds = true;
  // Write overlay.png: instance masks tinted over the colour image.
  bool write_overlay = true;
  // Instances with fewer valid points are flagged; >= 0.
  int min_valid_points = 50;
  // Inspect at most this many frames (0 = all); >= 0.
  int max_frames = 0;

  // Throws std::invalid_argument naming the field.
  void Check() const;
};

struct InstanceReport {
  int32_t instance_id = kNoInstance;
  Category category = Category::kBottle;
  int num_mask_pixels = 0;
  int num_valid_points = 0;
  // Over the valid points, metres.
  double depth_min_m = 0, depth_median_m = 0, depth_max_m = 0;
  Eigen::Vector3d centroid_in_camera = Eigen::Vector3d::Zero();
  Eigen::Vector3d extent_in_camera = Eigen::Vector3d::Zero();
  // Median distance between the back-projected depth and the coord map
  // placed by the ground-truth pose (metres); only with both.
  std::optional<double> gt_coord_depth_median_m;
  bool too_few_points = false;
};

struct FrameReport {
  std::string name;
  // False when the frame could not be read; `error` says why.
  bool ok = false;
  std::string error;
  std::vector<std::string> problems;
  double valid_depth_fraction = 0.0;
  int num_ground_truth = 0;
  std::vector<InstanceReport> instances;
};

struct InspectSummary {
  std::vector<FrameReport> frames;
  int num_failed_frames = 0;
  int num_instances = 0;
};

// For an instance with ground truth and a coord map: the distance of each
// valid pixel's back-projected depth from camera_from_object applied to its
// NOCS coordinate (metres). Empty when there is no coord map or no pixel.
std::vector<double> CoordDepthResiduals(const FrameData& data, const ObjectPose& ground_truth);

// Inspects the frames. A frame that cannot be read is reported and skipped;
// the rest go on. Every file is written atomically.
InspectSummary InspectDataset(const Dataset& dataset, const InspectOptions& options);

}  // namespace gcasp
