// Chamfer distance between point sets.
#pragma once

#include <Eigen/Core>

namespace gcasp {

// The SPD / SGPA convention: the mean squared nearest-neighbour distance
// from a to b plus that from b to a (squared units; papers report it
// x 10^-3 for shapes in the NOCS frame). Nearest neighbours come from a
// kd-tree (PCL/FLANN), O(N log N). Throws std::invalid_argument when a set
// is empty or not finite.
double ChamferDistance(const Eigen::Matrix3Xd& a, const Eigen::Matrix3Xd& b);

// The one-sided part: mean over a of the squared distance to the nearest b.
double MeanSquaredNearestDistance(const Eigen::Matrix3Xd& a, const Eigen::Matrix3Xd& b);

// For each column of `queries`, the distance to its nearest column of
// `points` (kd-tree). Throws std::invalid_argument when `points` is empty
// or a set is not finite.
Eigen::VectorXd NearestDistances(const Eigen::Matrix3Xd& queries, const Eigen::Matrix3Xd& points);

}  // namespace gcasp
