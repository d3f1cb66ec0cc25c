// The data model of one RGB-D observation and the objects annotated in it.
#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include <Eigen/Core>
#include <opencv2/core/mat.hpp>

#include "gcasp/core/camera.h"
#include "gcasp/core/category.h"
#include "gcasp/core/sim3.h"

namespace gcasp {

// Value of RgbdFrame::instance_ids where no instance is.
inline constexpr int32_t kNoInstance = -1;

// An object instance present in a frame's instance mask.
struct InstanceAnnotation {
  // The id of the instance's pixels in RgbdFrame::instance_ids; >= 0.
  int32_t instance_id = kNoInstance;
  Category category = Category::kBottle;
  // Dataset-specific model name (NOCS: "synset/model_id" or the REAL model),
  // empty if unknown.
  std::string model;
  // The detector's score of the mask (1 for annotated masks), in [0, 1].
  double score = 1.0;
};

// A known (ground truth) or estimated object in the camera frame.
struct ObjectPose {
  int32_t instance_id = kNoInstance;
  Category category = Category::kBottle;
  // Maps the object's NOCS frame (box centred at the origin, diagonal 1,
  // y up) to the camera frame: scale is the object's metric box diagonal.
  Sim3d camera_from_object;
  // Box extents in the NOCS frame (diagonal ~1). Metric extents are
  // camera_from_object.scale * nocs_size.
  Eigen::Vector3d nocs_size = Eigen::Vector3d::Zero();
  // Mugs: whether the handle is visible (decides the symmetry).
  bool handle_visible = true;
  // Same meaning as InstanceAnnotation::model.
  std::string model;
  // Detection or estimation score in [0, 1].
  double score = 1.0;

  Eigen::Vector3d MetricSize() const { return camera_from_object.scale * nocs_size; }
};

struct RgbdFrame {
  // A name unique within its dataset, e.g. "CAMERA/val/00000/0000".
  std::string name;
  Intrinsics intrinsics;
  // CV_8UC3 in RGB order, or empty if the frame has no colour.
  cv::Mat color;
  // CV_32FC1, metres along the optical axis; 0 where invalid.
  cv::Mat depth_m;
  // CV_32SC1, the instance id of each pixel or kNoInstance.
  cv::Mat instance_ids;
  // Every instance whose id appears in instance_ids and that was annotated
  // with a category, by increasing id.
  std::vector<InstanceAnnotation> instances;

  // Throws std::invalid_argument when image sizes or types disagree with
  // the intrinsics and this documentation.
  void Check() const;
  const InstanceAnnotation* FindInstance(int32_t instance_id) const;
  // CV_8UC1, 255 where instance_ids == instance_id, else 0.
  cv::Mat InstanceMask(int32_t instance_id) const;
};

}  // namespace gcasp
