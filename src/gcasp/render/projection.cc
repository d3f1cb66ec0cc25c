#include "gcasp/render/projection.h"

#include <cmath>
#include <stdexcept>
#include <string>

namespace gcasp {

Eigen::Matrix4d ClipFromCamera(const Intrinsics& intrinsics, double near_m, double far_m) {
  intrinsics.Check();
  if (!(std::isfinite(near_m) && near_m > 0.0)) {
    throw std::invalid_argument("near_m must be finite and > 0, got " + std::to_string(near_m));
  }
  if (!(std::isfinite(far_m) && far_m > near_m)) {
    throw std::invalid_argument("far_m must be finite and > near_m, got " + std::to_string(far_m));
  }
  const double w = intrinsics.width, h = intrinsics.height;
  // x_ndc = 2 (u + 0.5) / w - 1 with u = fx x / z + cx, times w_clip = z.
  Eigen::Matrix4d m = Eigen::Matrix4d::Zero();
  m(0, 0) = 2.0 * intrinsics.fx / w;
  m(0, 2) = (2.0 * intrinsics.cx + 1.0) / w - 1.0;
  m(1, 1) = 2.0 * intrinsics.fy / h;
  m(1, 2) = (2.0 * intrinsics.cy + 1.0) / h - 1.0;
  m(2, 2) = (far_m + near_m) / (far_m - near_m);
  m(2, 3) = -2.0 * far_m * near_m / (far_m - near_m);
  m(3, 2) = 1.0;
  return m;
}

}  // namespace gcasp
