// Semantic primitive labels of observed points from a known pose and shape:
// each point of the object gets the index of the nearest sphere centre of
// g_c(z) placed in the camera by camera_from_object; points that are not
// the object's get dust. This is the ground truth the segmentation network
// is trained on, and the estimator's oracle.
#pragma once

#include <Eigen/Core>
#include <vector>

#include "gcasp/core/sim3.h"

namespace gcasp {

// The label of points that belong to no primitive (background, noise).
inline constexpr int kDustLabel = -1;

// points_in_camera: 3xN; on_object[i]: whether point i is the object's;
// centers_in_object: 3xN_c sphere centres of g_c(z), NOCS frame.
// yaw_rad turns the object about its y axis before labelling: for an
// object symmetric about y, the labels under camera_from_object * R_y(-yaw)
// (an equally valid pose). Returns N labels in [0, N_c) or kDustLabel.
// Throws std::invalid_argument when the sizes disagree or there are no
// centres.
std::vector<int> NearestPrimitiveLabels(const Eigen::Matrix3Xd& points_in_camera, const std::vector<char>& on_object,
                                        const Sim3d& camera_from_object, const Eigen::Matrix3Xd& centers_in_object,
                                        double yaw_rad = 0.0);

}  // namespace gcasp
