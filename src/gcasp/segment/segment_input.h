// What the segmentation network sees of an object: a fixed number of its
// points in a normalised frame that depends only on the points and, for
// gravity axes, on which way is up.
//
// The cloud frame: the origin at the points' coordinate-wise median (robust
// to background points that a loose mask lets in), lengths divided by the
// 90th percentile of the points' distances from the centre (the object's
// extent, not that of a few far outliers), and axes by CloudAxes: either
// z along the camera ray through the centre and x in the plane of the
// camera's x axis and the ray (kView), or y pointing down along gravity and
// z along the ray's horizontal part (kGravity). Both keep the view the same
// wherever the object sits in the image; kGravity also keeps an object's up
// the same however the camera is tilted. Normalised coordinates are clamped
// to +-kCloudClamp, so a wall metres behind the object stays a bounded input.
#pragma once

#include <Eigen/Core>
#include <cstdint>
#include <random>
#include <string>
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

enum class CloudAxes {
  // z along the ray through the centre, x in the plane of the camera's x
  // axis and the ray.
  kView,
  // y down (minus `up_in_camera`), z the ray's part normal to up (looking
  // straight down: the image's up direction's part), x = y cross z.
  kGravity,
};
const char* Name(CloudAxes axes);
// Throws std::invalid_argument listing the valid names.
CloudAxes ParseCloudAxes(const std::string& name);

// Up where nothing better is known: the camera's -y (the image's up).
inline Eigen::Vector3d AssumedUpInCamera() { return -Eigen::Vector3d::UnitY(); }

// The frame of a cloud (3xN, N >= 1); `up_in_camera` (any length > 0) is
// used by kGravity only. Throws std::invalid_argument for an empty cloud,
// one at the camera centre or a zero up.
CloudFrame ComputeCloudFrame(const Eigen::Matrix3Xd& points_in_camera, CloudAxes axes = CloudAxes::kView,
                             const Eigen::Vector3d& up_in_camera = AssumedUpInCamera());

// Points (3xN, camera) in `frame`, clamped to +-kCloudClamp.
Eigen::Matrix3Xf ToCloudFrame(const CloudFrame& frame, const Eigen::Matrix3Xd& points_in_camera);

// `count` indices into `available` points: distinct while there are enough,
// then drawn again (each point at most once more than any other).
std::vector<int> SampleCloudIndices(int available, int count, std::mt19937_64& rng);

}  // namespace gcasp
