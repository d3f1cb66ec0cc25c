// Pinhole camera intrinsics. Pixel (u, v) has its centre at integer
// coordinates; x right, y down, z forward (OpenCV convention), metres.
#pragma once

#include <Eigen/Core>

#include "gcasp/core/sim3.h"

namespace gcasp {

struct Intrinsics {
  // Image width in pixels; > 0.
  int width = 0;
  // Image height in pixels; > 0.
  int height = 0;
  // Focal length along x in pixels; finite, > 0.
  double fx = 0.0;
  // Focal length along y in pixels; finite, > 0.
  double fy = 0.0;
  // Principal point x in pixels; finite.
  double cx = 0.0;
  // Principal point y in pixels; finite.
  double cy = 0.0;

  // Throws std::invalid_argument naming the offending field.
  void Check() const;

  Eigen::Matrix3d K() const;

  // The point at depth z (metres, along the optical axis) seen at pixel (u, v).
  Eigen::Vector3d Unproject(double u, double v, double z) const { return {(u - cx) * z / fx, (v - cy) * z / fy, z}; }
  // The unit direction of the ray through every pixel, Unproject(u, v, 1)
  // normalised (the same doubles), in column v * width + u. Throws as
  // Check.
  Eigen::Matrix3Xd UnitRays() const;
  // The pixel where a point in the camera frame projects (z must be > 0).
  Eigen::Vector2d Project(const Eigen::Vector3d& point_in_camera) const {
    return {fx * point_in_camera.x() / point_in_camera.z() + cx, fy * point_in_camera.y() / point_in_camera.z() + cy};
  }

  bool operator==(const Intrinsics&) const = default;
};

// The camera_from_world pose of a camera at `eye` looking at `target`
// (OpenCV axes: x right, y down, z forward), with `world_up` pointing up in
// the image. Throws std::invalid_argument when eye == target or the view
// direction is parallel to world_up.
Sim3d CameraLookAt(const Eigen::Vector3d& eye, const Eigen::Vector3d& target,
                   const Eigen::Vector3d& world_up = Eigen::Vector3d::UnitY());

// The intrinsics of the NOCS dataset's two parts (from the NOCS code).
Intrinsics NocsCameraIntrinsics();  // synthetic CAMERA frames, 640x480
Intrinsics NocsRealIntrinsics();    // REAL275 (RealSense D435), 640x480

}  // namespace gcasp
