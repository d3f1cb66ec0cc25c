// Oracle primitive labels for synthetic frames with ground truth (the
// estimator's ceiling, before a segmentation network exists): each point of
// the object gets the index of the nearest centre of g_c(z*) placed by the
// ground-truth pose, z* being the latent fitted to that object's shape;
// points that are not the object's get dust.
#pragma once

#include <cstdint>
#include <vector>

#include <Eigen/Core>

#include "gcasp/core/sim3.h"
#include "gcasp/shape/shape_model.h"

namespace gcasp {

struct OracleLabelOptions {
  // Share of the object's labels replaced by another random primitive's;
  // in [0, 1].
  double flip_fraction = 0.0;
  // Share of the object's points whose label becomes dust; in [0, 1).
  double dust_fraction = 0.0;
  uint64_t seed = 0;

  // Throws std::invalid_argument naming the field.
  void Check() const;
};

// points_in_camera: 3xN; on_object[i]: whether point i is the object's (from
// the exact mask); camera_from_object: the ground-truth pose; spheres:
// g_c(z*), NOCS frame. Returns N labels (kDustLabel for dust).
std::vector<int> OracleLabels(const Eigen::Matrix3Xd& points_in_camera, const std::vector<char>& on_object,
                              const Sim3d& camera_from_object, const std::vector<Sphere>& spheres,
                              const OracleLabelOptions& options = {});

}  // namespace gcasp
