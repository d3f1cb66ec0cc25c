#include "gcasp/core/nocs.h"

#include <stdexcept>

namespace gcasp {

Sim3d NocsNormalization::nocs_from_model() const {
  return Sim3d(1.0 / box_diagonal, Eigen::Quaterniond::Identity(), -box_center / box_diagonal);
}

NocsNormalization ComputeNocsNormalization(const Eigen::Matrix3Xd& vertices_in_model) {
  if (vertices_in_model.cols() == 0) {
    throw std::invalid_argument("NOCS normalisation of an empty vertex set");
  }
  if (!vertices_in_model.allFinite()) {
    throw std::invalid_argument("NOCS normalisation: vertices are not finite");
  }
  const Eigen::Vector3d lo = vertices_in_model.rowwise().minCoeff();
  const Eigen::Vector3d hi = vertices_in_model.rowwise().maxCoeff();
  NocsNormalization n;
  n.box_center = 0.5 * (lo + hi);
  n.box_diagonal = (hi - lo).norm();
  if (!(n.box_diagonal > 0.0)) {
    throw std::invalid_argument("NOCS normalisation: the bounding box is a point");
  }
  n.nocs_size = (hi - lo) / n.box_diagonal;
  return n;
}

}  // namespace gcasp
