// Rotation and translation errors of an estimated pose, with symmetry.
#pragma once

#include <Eigen/Core>

#include "gcasp/core/category.h"

namespace gcasp {

struct PoseError {
  // Rotation error in degrees, [0, 180].
  double rotation_deg = 0.0;
  // Distance between the translations in centimetres.
  double translation_cm = 0.0;
};

// Errors between two 4x4 [sR | t] camera_from_object matrices (metres), as
// the reference evaluator: R = sR / cbrt(det(sR)); for a category symmetric
// about y (bottle, bowl, can; mug with its handle invisible) the angle
// between the two y axes, else the angle of R_1 R_2^T; arccos arguments
// clipped to [-1, 1].
PoseError ComputePoseError(const Eigen::Matrix4d& camera_from_object_1, const Eigen::Matrix4d& camera_from_object_2,
                           Category category, bool handle_visible);

}  // namespace gcasp
