// 3D IoU of NOCS boxes, as the category-level pose benchmarks compute it.
#pragma once

#include <Eigen/Core>

#include "gcasp/core/category.h"

namespace gcasp {

enum class IouMode {
  // The reference evaluator's formula (NOCS / SPD `compute_3d_IoU`): it takes
  // np.amax/np.amin over axis 0 of the 3x8 corner array, i.e. per corner
  // over x, y, z, and multiplies 8 such ranges. Not a box volume, but the
  // formula behind every published table: use it to compare with them.
  kLegacy,
  // The true IoU of the two oriented boxes (exact intersection volume).
  kExact,
};

// IoU of the box `size_1` placed by the 4x4 [sR | t] `camera_from_object_1`
// and likewise box 2. Matrices are used as given (legacy) or as the nearest
// similarity (exact).
double NocsBoxIoU(const Eigen::Matrix4d& camera_from_object_1, const Eigen::Matrix4d& camera_from_object_2,
                  const Eigen::Vector3d& size_1, const Eigen::Vector3d& size_2, IouMode mode);

// When both are the same y-symmetric category (bottle, bowl, can; mug with
// invisible handle): legacy, as the reference, the maximum over 20
// rotations of box 1 about its y axis (angles 2πi/20); exact, the maximum
// over every angle (the 20, then refined around the best: a symmetric
// object's yaw is arbitrary, and 18° steps can leave 9° between square
// footprints). Else NocsBoxIoU.
double SymmetricNocsBoxIoU(const Eigen::Matrix4d& camera_from_object_1, const Eigen::Matrix4d& camera_from_object_2,
                           const Eigen::Vector3d& size_1, const Eigen::Vector3d& size_2, Category category_1,
                           Category category_2, bool handle_visible, IouMode mode);

}  // namespace gcasp
