#include "gcasp/core/backproject.h"

#include <cmath>
#include <stdexcept>
#include <string>

#include <opencv2/core.hpp>

namespace gcasp {

BackprojectedPoints BackprojectDepth(const cv::Mat& depth_m, const Intrinsics& intrinsics, const cv::Mat& mask) {
  if (depth_m.type() != CV_32FC1) {
    throw std::invalid_argument("BackprojectDepth: depth must be CV_32FC1 (metres)");
  }
  if (depth_m.cols != intrinsics.width || depth_m.rows != intrinsics.height) {
    throw std::invalid_argument("BackprojectDepth: depth is " + std::to_string(depth_m.cols) + "x" +
                                std::to_string(depth_m.rows) + ", intrinsics say " + std::to_string(intrinsics.width) +
                                "x" + std::to_string(intrinsics.height));
  }
  if (!mask.empty() && (mask.type() != CV_8UC1 || mask.size() != depth_m.size())) {
    throw std::invalid_argument("BackprojectDepth: mask must be CV_8UC1 of the depth's size");
  }
  BackprojectedPoints result;
  // One pass to size the outputs, one to fill them.
  const int selected = mask.empty() ? static_cast<int>(depth_m.total()) : cv::countNonZero(mask);
  result.points_in_camera.resize(3, selected);
  result.pixels.reserve(selected);
  Eigen::Index n = 0;
  const double inv_fx = 1.0 / intrinsics.fx, inv_fy = 1.0 / intrinsics.fy;
  for (int v = 0; v < depth_m.rows; ++v) {
    const float* depth_row = depth_m.ptr<float>(v);
    const uint8_t* mask_row = mask.empty() ? nullptr : mask.ptr<uint8_t>(v);
    for (int u = 0; u < depth_m.cols; ++u) {
      if (mask_row != nullptr && mask_row[u] == 0) continue;
      const float z = depth_row[u];
      if (!std::isfinite(z) || z <= 0.0f) {
        ++result.num_invalid;
        continue;
      }
      result.points_in_camera.col(n++) << (u - intrinsics.cx) * z * inv_fx, (v - intrinsics.cy) * z * inv_fy, z;
      result.pixels.emplace_back(u, v);
    }
  }
  result.points_in_camera.conservativeResize(3, n);
  return result;
}

BackprojectedPoints BackprojectInstance(const RgbdFrame& frame, int32_t instance_id) {
  return BackprojectDepth(frame.depth_m, frame.intrinsics, frame.InstanceMask(instance_id));
}

}  // namespace gcasp
