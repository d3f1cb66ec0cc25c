// Similarity transforms: x_target = scale * R * x_source + t.
// Name variables by the frames they map between, target_from_source:
//   Sim3d camera_from_object; points_in_camera = camera_from_object * points_in_object;
#pragma once

#include <Eigen/Core>
#include <Eigen/Geometry>

namespace gcasp {

struct Sim3d {
  // Uniform scale; > 0.
  double scale = 1.0;
  // Rotation (unit quaternion).
  Eigen::Quaterniond rotation = Eigen::Quaterniond::Identity();
  // Translation, in the target frame's units.
  Eigen::Vector3d translation = Eigen::Vector3d::Zero();

  Sim3d() = default;
  Sim3d(double scale, const Eigen::Quaterniond& rotation, const Eigen::Vector3d& translation);
  Sim3d(double scale, const Eigen::Matrix3d& rotation, const Eigen::Vector3d& translation);

  // [sR | t; 0 0 0 1].
  Eigen::Matrix4d ToMatrix() const;
  // Decomposes [sR | t] with s = cbrt(det(sR)). Throws std::invalid_argument
  // if the matrix is not a similarity (non-finite, bottom row not 0 0 0 1,
  // det <= 0, or sR/s deviating from a rotation by more than `tolerance`).
  static Sim3d FromMatrix(const Eigen::Matrix4d& matrix, double tolerance = 1e-4);

  Sim3d Inverse() const;
  Eigen::Matrix3d RotationMatrix() const { return rotation.toRotationMatrix(); }

  // Applies the transform to a point or to each column of a 3xN matrix
  // (any Eigen expression).
  template <typename Derived>
  Eigen::Matrix<double, 3, Derived::ColsAtCompileTime> operator*(const Eigen::MatrixBase<Derived>& points) const {
    static_assert(Derived::RowsAtCompileTime == 3, "Sim3d applies to 3-row matrices");
    return ((scale * rotation.toRotationMatrix()) * points.template cast<double>()).colwise() + translation;
  }
  Sim3d operator*(const Sim3d& other) const;
};

}  // namespace gcasp
