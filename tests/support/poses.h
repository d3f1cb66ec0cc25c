// A 4x4 [sR | t] built exactly from its parts (no quaternion round trip, so
// test inputs are bit-for-bit what the test states).
#pragma once

#include <Eigen/Core>

namespace gcasp::testing {

inline Eigen::Matrix4d Pose(double scale, const Eigen::Matrix3d& rotation, const Eigen::Vector3d& translation) {
  Eigen::Matrix4d m = Eigen::Matrix4d::Identity();
  m.topLeftCorner<3, 3>() = scale * rotation;
  m.topRightCorner<3, 1>() = translation;
  return m;
}

}  // namespace gcasp::testing
