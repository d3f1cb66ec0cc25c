#include "gcasp/core/backproject.h"

#include <cmath>
#include <stdexcept>
#include <string>

namespace gcasp {

BackprojectedPoints BackprojectDepth(const cv::Mat& depth_m,
                                     const Intrinsics& intrinsics,
                                     const cv::Mat& mask) {
  if (depth_m.type() != CV_32FC1) {
    throw std::invalid_argument("BackprojectDepth: depth must be CV_32FC1 (metres)");
  }
  if (depth_m.cols != intrinsics.width || depth_m.rows != intrinsics.height) {
    throw std::invalid_argument(
        "BackprojectDepth: depth is " + std::to_string(depth_m.cols) + "x" +
        std::to_string(depth_m.rows) + ", intrinsics say " +
        std::to_string(intrinsics.width) + "x" + std::to_string(intrinsics.height));
  }
  if (!mask.empty() && (mask.type() != CV_8UC1 || mask.size() != depth_m.size())) {
    throw std::invalid_argument("BackprojectDepth: mask must be CV_8UC1 of the depth's size");
  }
  BackprojectedPoints result;
  std::vector<Eigen::Vector3d> points;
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
      points.push_back(intrinsics.Unproject(u, v, z));
      result.pixels.emplace_back(u, v);
    }
  }
  result.points_in_camera.resize(3, static_cast<Eigen::Index>(points.size()));
  for (size_t i = 0; i < points.size(); ++i) result.points_in_camera.col(i) = points[i];
  return result;
}

BackprojectedPoints BackprojectInstance(const RgbdFrame& frame, int32_t instance_id) {
  return BackprojectDepth(frame.depth_m, frame.intrinsics, frame.InstanceMask(instance_id));
}

}  // namespace gcasp
