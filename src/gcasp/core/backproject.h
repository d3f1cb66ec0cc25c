// Back-projection of depth pixels to 3D points in the camera frame.
#pragma once

#include <vector>

#include <Eigen/Core>
#include <opencv2/core/mat.hpp>

#include "gcasp/core/camera.h"
#include "gcasp/core/frame.h"

namespace gcasp {

struct BackprojectedPoints {
  // 3xN points in the camera frame, metres.
  Eigen::Matrix3Xd points_in_camera;
  // The pixel (u = column, v = row) of each point.
  std::vector<Eigen::Vector2i> pixels;
  // Pixels selected by the mask whose depth was invalid (<= 0 or not finite).
  int num_invalid = 0;
};

// Back-projects every pixel of `depth_m` (CV_32FC1, metres) selected by
// `mask` (CV_8UC1, non-zero selects; empty selects all). Invalid depth is
// skipped and counted. Throws std::invalid_argument on size/type mismatch.
BackprojectedPoints BackprojectDepth(const cv::Mat& depth_m, const Intrinsics& intrinsics,
                                     const cv::Mat& mask = cv::Mat());

// The points of one instance of a frame.
BackprojectedPoints BackprojectInstance(const RgbdFrame& frame, int32_t instance_id);

}  // namespace gcasp
