#include "gcasp/eval/chamfer.h"

#include <stdexcept>
#include <vector>

#include <pcl/kdtree/kdtree_flann.h>
#include <pcl/point_cloud.h>
#include <pcl/point_types.h>

namespace gcasp {

Eigen::VectorXd NearestDistances(const Eigen::Matrix3Xd& queries, const Eigen::Matrix3Xd& points) {
  if (points.cols() == 0) throw std::invalid_argument("nearest distances to an empty point set");
  if (!queries.allFinite() || !points.allFinite()) {
    throw std::invalid_argument("nearest distances of non-finite points");
  }
  // Centre both on the points' mean so that float32 (PCL's point type)
  // keeps the precision of the differences.
  const Eigen::Vector3d origin = points.rowwise().mean();
  auto cloud = pcl::make_shared<pcl::PointCloud<pcl::PointXYZ>>();
  cloud->resize(points.cols());
  for (Eigen::Index i = 0; i < points.cols(); ++i) {
    const Eigen::Vector3d p = points.col(i) - origin;
    (*cloud)[i] = pcl::PointXYZ(static_cast<float>(p.x()), static_cast<float>(p.y()), static_cast<float>(p.z()));
  }
  pcl::KdTreeFLANN<pcl::PointXYZ> tree;
  tree.setInputCloud(cloud);
  std::vector<int> index(1);
  std::vector<float> squared_distance(1);
  Eigen::VectorXd distances(queries.cols());
  for (Eigen::Index i = 0; i < queries.cols(); ++i) {
    const Eigen::Vector3d p = queries.col(i) - origin;
    const pcl::PointXYZ query(static_cast<float>(p.x()), static_cast<float>(p.y()), static_cast<float>(p.z()));
    tree.nearestKSearch(query, 1, index, squared_distance);
    // Recompute in double from the original points.
    distances(i) = (queries.col(i) - points.col(index[0])).norm();
  }
  return distances;
}

double MeanSquaredNearestDistance(const Eigen::Matrix3Xd& a, const Eigen::Matrix3Xd& b) {
  if (a.cols() == 0 || b.cols() == 0) {
    throw std::invalid_argument("chamfer distance of an empty point set");
  }
  if (!a.allFinite() || !b.allFinite()) {
    throw std::invalid_argument("chamfer distance of non-finite points");
  }
  return NearestDistances(a, b).squaredNorm() / static_cast<double>(a.cols());
}

double ChamferDistance(const Eigen::Matrix3Xd& a, const Eigen::Matrix3Xd& b) {
  return MeanSquaredNearestDistance(a, b) + MeanSquaredNearestDistance(b, a);
}

}  // namespace gcasp
