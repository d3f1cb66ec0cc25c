#include "gcasp/core/camera.h"

#include <cmath>
#include <stdexcept>
#include <string>
#include <vector>

namespace gcasp {
namespace {

void CheckPositive(double value, const char* field) {
  if (!std::isfinite(value) || value <= 0.0) {
    throw std::invalid_argument(std::string("Intrinsics.") + field + " must be finite and > 0, got " +
                                std::to_string(value));
  }
}

void CheckFinite(double value, const char* field) {
  if (!std::isfinite(value)) {
    throw std::invalid_argument(std::string("Intrinsics.") + field + " must be finite, got " + std::to_string(value));
  }
}

}  // namespace

void Intrinsics::Check() const {
  if (width <= 0) {
    throw std::invalid_argument("Intrinsics.width must be > 0, got " + std::to_string(width));
  }
  if (height <= 0) {
    throw std::invalid_argument("Intrinsics.height must be > 0, got " + std::to_string(height));
  }
  CheckPositive(fx, "fx");
  CheckPositive(fy, "fy");
  CheckFinite(cx, "cx");
  CheckFinite(cy, "cy");
}

Eigen::Matrix3Xd Intrinsics::UnitRays() const {
  Check();
  // Unproject's x and y at z = 1 by column and by row ((u - cx) * 1 / fx is
  // (u - cx) / fx exactly).
  std::vector<double> x(static_cast<size_t>(width)), y(static_cast<size_t>(height));
  for (int u = 0; u < width; ++u) x[u] = (u - cx) / fx;
  for (int v = 0; v < height; ++v) y[v] = (v - cy) / fy;
  Eigen::Matrix3Xd rays(3, static_cast<Eigen::Index>(width) * height);
  for (int v = 0; v < height; ++v) {
    for (int u = 0; u < width; ++u) {
      rays.col(static_cast<Eigen::Index>(v) * width + u) = Eigen::Vector3d(x[u], y[v], 1.0).normalized();
    }
  }
  return rays;
}

Eigen::Matrix3d Intrinsics::K() const {
  Eigen::Matrix3d k;
  k << fx, 0.0, cx, 0.0, fy, cy, 0.0, 0.0, 1.0;
  return k;
}

Sim3d CameraLookAt(const Eigen::Vector3d& eye, const Eigen::Vector3d& target, const Eigen::Vector3d& world_up) {
  const Eigen::Vector3d forward = target - eye;
  if (!(forward.norm() > 0.0)) throw std::invalid_argument("CameraLookAt: eye and target coincide");
  const Eigen::Vector3d z = forward.normalized();
  const Eigen::Vector3d x_unnormalised = z.cross(world_up);
  if (!(x_unnormalised.norm() > 1e-9)) {
    throw std::invalid_argument("CameraLookAt: view direction parallel to world_up");
  }
  const Eigen::Vector3d x = x_unnormalised.normalized();
  const Eigen::Vector3d y = z.cross(x);
  Eigen::Matrix3d world_from_camera;
  world_from_camera << x, y, z;
  return Sim3d(1.0, world_from_camera, eye).Inverse();
}

Intrinsics NocsCameraIntrinsics() {
  return {.width = 640, .height = 480, .fx = 577.5, .fy = 577.5, .cx = 319.5, .cy = 239.5};
}

Intrinsics NocsRealIntrinsics() {
  return {.width = 640, .height = 480, .fx = 591.0125, .fy = 590.16775, .cx = 322.525, .cy = 244.11084};
}

}  // namespace gcasp
