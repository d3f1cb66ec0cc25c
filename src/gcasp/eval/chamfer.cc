#include "gcasp/eval/chamfer.h"

#include <stdexcept>
#include <vector>

#include <pcl/kdtree/kdtree_flann.h>
#include <pcl/point_cloud.h>
#include <pcl/point_types.h>

namespace gcasp {

double MeanSquaredNearestDistance(const Eigen::Matrix3Xd& a, const Eigen::Matrix3Xd& b) {
  if (a.cols() == 0 || b.cols() == 0) {
    throw std::invalid_argument("chamfer distance of an empty point set");
  }
  if (!a.allFinite() || !b.allFinite()) {
    throw std::invalid_argument("chamfer distance of non-finite points");
  }
  // Centre both on b's mean so that float32 (PCL's point type) keeps the
  // precision of the differences.
  const Eigen::Vector3d origin = b.rowwise().mean();
  auto cloud = pcl::make_shared<pcl::PointCloud<pcl::PointXYZ>>();
  cloud->resize(b.cols());
  for (Eigen::Index i = 0; i < b.cols(); ++i) {
    const Eigen::Vector3d p = b.col(i) - origin;
    (*cloud)[i] = pcl::PointXYZ(static_cast<float>(p.x()), static_cast<float>(p.y()),
                                static_cast<float>(p.z()));
  }
  pcl::KdTreeFLANN<pcl::PointXYZ> tree;
  tree.setInputCloud(cloud);
  std::vector<int> index(1);
  std::vector<float> squared_distance(1);
  double sum = 0.0;
  for (Eigen::Index i = 0; i < a.cols(); ++i) {
    const Eigen::Vector3d p = a.col(i) - origin;
    const pcl::PointXYZ query(static_cast<float>(p.x()), static_cast<float>(p.y()),
                              static_cast<float>(p.z()));
    tree.nearestKSearch(query, 1, index, squared_distance);
    // Recompute in double from the original points.
    sum += (a.col(i) - b.col(index[0])).squaredNorm();
  }
  return sum / static_cast<double>(a.cols());
}

double ChamferDistance(const Eigen::Matrix3Xd& a, const Eigen::Matrix3Xd& b) {
  return MeanSquaredNearestDistance(a, b) + MeanSquaredNearestDistance(b, a);
}

}  // namespace gcasp
