// Oriented 3D boxes and the exact volume of their intersection.
#pragma once

#include <Eigen/Core>

#include "gcasp/core/sim3.h"

namespace gcasp {

// The 8 corners (columns) of an axis-aligned box of full extents `size`
// centred at the origin, in the order of the NOCS evaluation code
// (get_3d_bbox): signs (+,+,+), (+,+,-), (-,+,+), (-,+,-), (+,-,+),
// (+,-,-), (-,-,+), (-,-,-) times size / 2.
Eigen::Matrix<double, 3, 8> BoxCorners(const Eigen::Vector3d& size);

struct OrientedBox {
  // Centre of the box.
  Eigen::Vector3d center = Eigen::Vector3d::Zero();
  // Columns are the box axes; a rotation matrix.
  Eigen::Matrix3d rotation = Eigen::Matrix3d::Identity();
  // Full side lengths along the box axes; >= 0.
  Eigen::Vector3d extents = Eigen::Vector3d::Zero();

  // The box `size` (in the object frame, centred at its origin) placed by
  // world_from_object: extents are scaled by its scale.
  static OrientedBox FromPose(const Sim3d& world_from_object, const Eigen::Vector3d& size);

  double Volume() const { return extents.prod(); }
  Eigen::Matrix<double, 3, 8> Corners() const;
};

// Exact volume of the intersection of two oriented boxes (a convex
// polytope, built from the corners inside the other box and the edge/face
// crossings, integrated face by face).
double IntersectionVolume(const OrientedBox& a, const OrientedBox& b);

// Volume(a ∩ b) / Volume(a ∪ b); 0 when both are empty.
double IntersectionOverUnion(const OrientedBox& a, const OrientedBox& b);

}  // namespace gcasp
