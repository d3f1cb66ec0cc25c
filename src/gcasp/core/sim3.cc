#include "gcasp/core/sim3.h"

#include <cmath>
#include <stdexcept>
#include <string>

#include <glog/logging.h>

namespace gcasp {

Sim3d::Sim3d(double scale, const Eigen::Quaterniond& rotation, const Eigen::Vector3d& translation)
    : scale(scale), rotation(rotation.normalized()), translation(translation) {}

Sim3d::Sim3d(double scale, const Eigen::Matrix3d& rotation, const Eigen::Vector3d& translation)
    : scale(scale), rotation(Eigen::Quaterniond(rotation).normalized()), translation(translation) {}

Eigen::Matrix4d Sim3d::ToMatrix() const {
  Eigen::Matrix4d m = Eigen::Matrix4d::Identity();
  m.topLeftCorner<3, 3>() = scale * rotation.toRotationMatrix();
  m.topRightCorner<3, 1>() = translation;
  return m;
}

Sim3d Sim3d::FromMatrix(const Eigen::Matrix4d& matrix, double tolerance) {
  if (!matrix.allFinite()) {
    throw std::invalid_argument("similarity matrix has non-finite entries");
  }
  if (matrix.row(3) != Eigen::RowVector4d(0, 0, 0, 1)) {
    throw std::invalid_argument("similarity matrix bottom row is not [0 0 0 1]");
  }
  const Eigen::Matrix3d sr = matrix.topLeftCorner<3, 3>();
  const double det = sr.determinant();
  if (!(det > 0.0)) {
    throw std::invalid_argument("similarity matrix has det(sR) = " + std::to_string(det) + " (must be > 0)");
  }
  const double scale = std::cbrt(det);
  const Eigen::Matrix3d r = sr / scale;
  const double deviation = (r.transpose() * r - Eigen::Matrix3d::Identity()).norm();
  if (deviation > tolerance) {
    throw std::invalid_argument(
        "similarity matrix is not a scaled rotation (|R^T R - I| = " + std::to_string(deviation) + ")");
  }
  // Project onto SO(3) so that the quaternion is exact.
  Eigen::JacobiSVD<Eigen::Matrix3d> svd(r, Eigen::ComputeFullU | Eigen::ComputeFullV);
  const Eigen::Matrix3d rotation = svd.matrixU() * svd.matrixV().transpose();
  return Sim3d(scale, rotation, matrix.topRightCorner<3, 1>());
}

Sim3d Sim3d::Inverse() const {
  CHECK_GT(scale, 0.0);
  const Eigen::Quaterniond inverse_rotation = rotation.conjugate();
  return Sim3d(1.0 / scale, inverse_rotation, -(inverse_rotation * translation) / scale);
}

Sim3d Sim3d::operator*(const Sim3d& other) const {
  return Sim3d(scale * other.scale, rotation * other.rotation, scale * (rotation * other.translation) + translation);
}

}  // namespace gcasp
