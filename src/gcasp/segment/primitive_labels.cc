#include "gcasp/segment/primitive_labels.h"

#include <Eigen/Geometry>
#include <stdexcept>
#include <string>

namespace gcasp {

std::vector<int> NearestPrimitiveLabels(const Eigen::Matrix3Xd& points_in_camera, const std::vector<char>& on_object,
                                        const Sim3d& camera_from_object, const Eigen::Matrix3Xd& centers_in_object,
                                        double yaw_rad) {
  if (on_object.size() != static_cast<size_t>(points_in_camera.cols())) {
    throw std::invalid_argument("NearestPrimitiveLabels: on_object has " + std::to_string(on_object.size()) +
                                " entries for " + std::to_string(points_in_camera.cols()) + " points");
  }
  if (centers_in_object.cols() == 0) throw std::invalid_argument("NearestPrimitiveLabels: no sphere centres");
  const Sim3d object_from_camera = camera_from_object.Inverse();
  const Eigen::Matrix3d turn = Eigen::AngleAxisd(yaw_rad, Eigen::Vector3d::UnitY()).toRotationMatrix();
  // The nearest centre minimises |c|^2 - 2 c.q: one matrix product per
  // point, no temporaries.
  const Eigen::VectorXd squared_norms = centers_in_object.colwise().squaredNorm().transpose();
  const Eigen::Matrix3Xd centers_twice = 2.0 * centers_in_object;
  const Eigen::Matrix3d object_from_camera_rotation = object_from_camera.scale * object_from_camera.RotationMatrix();
  std::vector<int> labels(on_object.size(), kDustLabel);
  Eigen::VectorXd score(centers_in_object.cols());
  for (size_t p = 0; p < labels.size(); ++p) {
    if (!on_object[p]) continue;
    const Eigen::Vector3d q = turn * (object_from_camera_rotation * points_in_camera.col(static_cast<Eigen::Index>(p)) +
                                      object_from_camera.translation);
    score.noalias() = squared_norms - centers_twice.transpose() * q;
    Eigen::Index best = 0;
    score.minCoeff(&best);
    labels[p] = static_cast<int>(best);
  }
  return labels;
}

}  // namespace gcasp
