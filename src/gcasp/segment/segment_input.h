// What the segmentation network sees of an object: a fixed number of its
// points in a normalised frame that depends only on the points.
//
// The cloud frame: the origin at the points' coordinate-wise median (robust
// to background points that a loose mask lets in), axes turned so that z
// runs along the camera ray through that centre and x stays in the plane of
// the camera's x axis and the ray (the view is the same wherever the object
// sits in the image), and lengths divided by the 90th percentile of the
// points' distances from the centre (the object's extent, not that of a few
// far outliers). Normalised coordinates are clamped to +-kCloudClamp, so a
// wall metres behind the object stays a bounded input.
#pragma once

#include <Eigen/Core>
#include <cstdint>
#include <random>
#include <vector>

namespace gcasp {

inline constexpr float kCloudClamp = 4.0f;

struct CloudFrame {
  Eigen::Vector3d center_in_camera = Eigen::Vector3d::Zero();
  // Rows: the frame's x, y, z axes in camera coordinates.
  Eigen::Matrix3d cloud_from_camera = Eigen::Matrix3d::Identity();
  // Metres per normalised unit; > 0.
  double scale = 1.0;
};

// The frame of a cloud (3xN, N >= 1). Throws std::invalid_argument for an
// empty cloud or one at the camera centre.
CloudFrame ComputeCloudFrame(const Eigen::Matrix3Xd& points_in_camera);

// Points (3xN, camera) in `frame`, clamped to +-kCloudClamp.
Eigen::Matrix3Xf ToCloudFrame(const CloudFrame& frame, const Eigen::Matrix3Xd& points_in_camera);

// `count` indices into `available` points: distinct while there are enough,
// then drawn again (each point at most once more than any other).
std::vector<int> SampleCloudIndices(int available, int count, std::mt19937_64& rng);

}  // namespace gcasp
