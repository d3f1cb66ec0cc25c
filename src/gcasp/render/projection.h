// The OpenGL projection of a pinhole camera given by its intrinsics, so that
// rasterised pixels coincide with the pixels of the camera's images.
#pragma once

#include <Eigen/Core>

#include "gcasp/core/camera.h"

namespace gcasp {

// Maps points in the OpenCV camera frame (x right, y down, z forward,
// metres) to OpenGL clip coordinates such that, after the perspective
// divide and the viewport transform of a width x height framebuffer,
//   window x = u + 0.5,  window y = v + 0.5
// where (u, v) = intrinsics.Project(point): framebuffer row r holds image
// row r (no flip on readback), and OpenGL's pixel centres (at +0.5) are the
// camera's pixel centres (at integers). Depth z = near_m maps to NDC -1 and
// far_m to +1. Requires valid intrinsics and 0 < near_m < far_m (throws
// std::invalid_argument otherwise).
//
// Mind: the mapping mirrors the image vertically with respect to OpenGL's
// usual y-up window, so counter-clockwise triangles as seen in the image
// are clockwise in the framebuffer (matters only for face culling).
Eigen::Matrix4d ClipFromCamera(const Intrinsics& intrinsics, double near_m, double far_m);

}  // namespace gcasp
