// The NOCS canonical frame (Wang et al., CVPR 2019): the object's axis-aligned
// bounding box is centred at the origin and has diagonal 1; y points up.
// The axes' meaning per category (front, handle side, ...) is that of the
// NOCS models and is the shape generators' concern; this file only scales
// and centres.
#pragma once

#include <Eigen/Core>

#include "gcasp/core/sim3.h"

namespace gcasp {

struct NocsNormalization {
  // Centre of the model's axis-aligned bounding box, model units.
  Eigen::Vector3d box_center = Eigen::Vector3d::Zero();
  // Diagonal of that box, model units; > 0.
  double box_diagonal = 1.0;
  // Extents of the box in the NOCS frame (diagonal 1).
  Eigen::Vector3d nocs_size = Eigen::Vector3d::Zero();

  // Maps model coordinates into the NOCS frame.
  Sim3d nocs_from_model() const;
};

// Computes the normalisation of a model given as 3xN vertices (N >= 1 with a
// non-degenerate box; throws std::invalid_argument otherwise).
NocsNormalization ComputeNocsNormalization(const Eigen::Matrix3Xd& vertices_in_model);

// NOCS coordinate maps store x + 0.5 in [0, 1]^3; these convert.
inline Eigen::Vector3d ObjectFromNocsColor(const Eigen::Vector3d& nocs_rgb01) {
  return nocs_rgb01 - Eigen::Vector3d::Constant(0.5);
}

}  // namespace gcasp
