#include "gcasp/eval/pose_error.h"

#include <algorithm>
#include <cmath>

#include <Eigen/LU>

namespace gcasp {
namespace {
constexpr double kCentimetresPerMetre = 100.0;
}  // namespace

PoseError ComputePoseError(const Eigen::Matrix4d& camera_from_object_1, const Eigen::Matrix4d& camera_from_object_2,
                           Category category, bool handle_visible) {
  const Eigen::Matrix3d sr_1 = camera_from_object_1.topLeftCorner<3, 3>();
  const Eigen::Matrix3d sr_2 = camera_from_object_2.topLeftCorner<3, 3>();
  const Eigen::Matrix3d r_1 = sr_1 / std::cbrt(sr_1.determinant());
  const Eigen::Matrix3d r_2 = sr_2 / std::cbrt(sr_2.determinant());
  double cos_theta;
  if (IsSymmetricAboutY(category, handle_visible)) {
    const Eigen::Vector3d y_1 = r_1.col(1);
    const Eigen::Vector3d y_2 = r_2.col(1);
    cos_theta = y_1.dot(y_2) / (y_1.norm() * y_2.norm());
  } else {
    cos_theta = ((r_1 * r_2.transpose()).trace() - 1.0) / 2.0;
  }
  PoseError error;
  // Evaluated as the reference does, (acos * 180) / pi, for bit-equal results.
  error.rotation_deg = std::acos(std::clamp(cos_theta, -1.0, 1.0)) * 180.0 / M_PI;
  error.translation_cm =
      (camera_from_object_1.topRightCorner<3, 1>() - camera_from_object_2.topRightCorner<3, 1>()).norm() *
      kCentimetresPerMetre;
  return error;
}

}  // namespace gcasp
