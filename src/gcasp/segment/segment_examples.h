// Training and evaluation examples of the segmentation network: observed
// objects with their ground-truth primitive labels, made from synthetic
// frames by pipeline/segment_examples.h and stored in one binary file.
//
// Labels come in `yaw_steps` sets per object: set k labels the points as if
// the object were turned by 2 pi k / yaw_steps about its y axis
// (NearestPrimitiveLabels' yaw). An object symmetric about y (bottles,
// bowls, cans, mugs whose handle is hidden) is equally well labelled by any
// set, so the loss takes the best; other objects use set 0 only.
#pragma once

#include <Eigen/Core>
#include <cstdint>
#include <filesystem>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include "gcasp/core/category.h"

namespace gcasp {

struct SegmentExample {
  std::string frame;
  int instance_id = 0;
  Category category = Category::kBottle;
  bool symmetric = false;
  // The object's points as observed (its mask's, background included), 3xN.
  Eigen::Matrix3Xf points_in_camera;
  // yaw_steps x N labels (row k = set k), primitive index or kDustLabel.
  Eigen::Matrix<int16_t, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor> labels;
  // The normal of the support plane found around the object (camera frame,
  // unit), as the pipeline finds it at inference; empty where none was.
  std::optional<Eigen::Vector3f> up_in_camera;
};

struct SegmentExamples {
  int yaw_steps = 6;
  int num_primitives = 256;
  // The shape models the labels were made with (sha256 of their weights).
  std::map<Category, std::string> shape_models_sha256;
  // The command that made the frames and the examples (for manifests).
  std::string data_command;
  std::vector<SegmentExample> examples;
};

// Writes the examples (format "GCSEG002": GCSEG001 with each example's up
// direction) atomically. Throws
// std::runtime_error naming the file.
void WriteSegmentExamples(const std::filesystem::path& path, const SegmentExamples& examples);
// Reads them back. Throws std::runtime_error naming the file and the
// problem (not such a file, an older version, truncated, labels out of
// range, an up direction that is not a unit vector).
SegmentExamples ReadSegmentExamples(const std::filesystem::path& path);

}  // namespace gcasp
