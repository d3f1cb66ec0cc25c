#include "gcasp/refine/support_plane.h"

#include <pcl/point_cloud.h>
#include <pcl/point_types.h>
#include <pcl/sample_consensus/ransac.h>
#include <pcl/sample_consensus/sac_model_plane.h>

#include <algorithm>
#include <cmath>
#include <opencv2/imgproc.hpp>
#include <stdexcept>
#include <vector>

#include "gcasp/core/backproject.h"

namespace gcasp {

namespace {

// The window about the mask's bounding box, inside the image.
cv::Rect Window(const cv::Rect& box, double scale, const cv::Size& image) {
  const double cx = box.x + 0.5 * box.width, cy = box.y + 0.5 * box.height;
  const double half_w = 0.5 * scale * box.width, half_h = 0.5 * scale * box.height;
  const cv::Rect grown(cv::Point(static_cast<int>(std::floor(cx - half_w)), static_cast<int>(std::floor(cy - half_h))),
                       cv::Point(static_cast<int>(std::ceil(cx + half_w)), static_cast<int>(std::ceil(cy + half_h))));
  return grown & cv::Rect(cv::Point(0, 0), image);
}

// The valid depth of the window's pixels away from every instance's mask.
pcl::PointCloud<pcl::PointXYZ>::Ptr BackgroundPoints(const RgbdFrame& frame, const cv::Rect& window,
                                                     const SupportPlaneOptions& options) {
  // The masks within the window, grown by the clearance (dilated over the
  // window and its border, so that masks just outside it count).
  const int c = options.mask_clearance_px;
  const cv::Rect border = cv::Rect(window.x - c, window.y - c, window.width + 2 * c, window.height + 2 * c) &
                          cv::Rect(0, 0, frame.depth_m.cols, frame.depth_m.rows);
  cv::Mat occupied = frame.instance_ids(border) != kNoInstance;
  if (c > 0) cv::dilate(occupied, occupied, cv::getStructuringElement(cv::MORPH_RECT, cv::Size(2 * c + 1, 2 * c + 1)));
  auto cloud = pcl::make_shared<pcl::PointCloud<pcl::PointXYZ>>();
  for (int v = window.y; v < window.y + window.height; v += options.stride_px) {
    for (int u = window.x; u < window.x + window.width; u += options.stride_px) {
      const float z = frame.depth_m.at<float>(v, u);
      if (!(z > 0.0f) || !std::isfinite(z) || occupied.at<uchar>(v - border.y, u - border.x)) continue;
      const Eigen::Vector3f p = frame.intrinsics.Unproject(u, v, z).cast<float>();
      cloud->push_back(pcl::PointXYZ(p.x(), p.y(), p.z()));
    }
  }
  return cloud;
}

}  // namespace

void SupportPlaneOptions::Check() const {
  if (!(window_scale >= 1)) throw std::invalid_argument("SupportPlaneOptions.window_scale must be >= 1");
  if (mask_clearance_px < 0) throw std::invalid_argument("SupportPlaneOptions.mask_clearance_px must be >= 0");
  if (stride_px < 1) throw std::invalid_argument("SupportPlaneOptions.stride_px must be >= 1");
  if (min_points < 3) throw std::invalid_argument("SupportPlaneOptions.min_points must be >= 3");
  if (!(inlier_distance_m > 0)) throw std::invalid_argument("SupportPlaneOptions.inlier_distance_m must be > 0");
  if (max_iterations < 1) throw std::invalid_argument("SupportPlaneOptions.max_iterations must be >= 1");
  if (!(min_inlier_share > 0 && min_inlier_share <= 1)) {
    throw std::invalid_argument("SupportPlaneOptions.min_inlier_share must be in (0, 1]");
  }
  if (!(max_share_behind >= 0 && max_share_behind <= 1)) {
    throw std::invalid_argument("SupportPlaneOptions.max_share_behind must be in [0, 1]");
  }
}

SupportPlaneOrReason FindSupportPlane(const RgbdFrame& frame, int32_t instance_id, const SupportPlaneOptions& options) {
  options.Check();
  const cv::Rect box = cv::boundingRect(frame.InstanceMask(instance_id));
  if (box.area() == 0) {
    throw std::invalid_argument("FindSupportPlane: instance " + std::to_string(instance_id) + " of " + frame.name +
                                " has no pixels");
  }
  const pcl::PointCloud<pcl::PointXYZ>::Ptr cloud =
      BackgroundPoints(frame, Window(box, options.window_scale, frame.depth_m.size()), options);
  const int n = static_cast<int>(cloud->size());
  if (n < options.min_points) {
    return {std::nullopt, std::to_string(n) + " depth points around the object (fewer than " +
                              std::to_string(options.min_points) + ")"};
  }
  // Not random: PCL seeds both generators with a constant; one thread, so
  // that the plane does not depend on the machine.
  auto model = pcl::make_shared<pcl::SampleConsensusModelPlane<pcl::PointXYZ>>(cloud);
  pcl::RandomSampleConsensus<pcl::PointXYZ> ransac(model, options.inlier_distance_m);
  ransac.setMaxIterations(options.max_iterations);
  ransac.setNumberOfThreads(1);
  pcl::Indices inliers;
  Eigen::VectorXf coefficients;
  if (!ransac.computeModel()) return {std::nullopt, "no plane in the depth around the object"};
  ransac.getInliers(inliers);
  ransac.getModelCoefficients(coefficients);
  Eigen::VectorXf refined;
  model->optimizeModelCoefficients(inliers, coefficients, refined);
  model->selectWithinDistance(refined, options.inlier_distance_m, inliers);
  const double share = static_cast<double>(inliers.size()) / n;
  if (share < options.min_inlier_share) {
    return {std::nullopt, "no dominant plane around the object (the best holds " +
                              std::to_string(static_cast<int>(std::lround(100 * share))) + " % of " +
                              std::to_string(n) + " depth points)"};
  }
  SupportPlane plane;
  const Eigen::Vector3d normal = refined.head<3>().cast<double>();
  const double norm = normal.norm();
  const double sign = refined(3) >= 0 ? 1.0 : -1.0;  // the camera's side is the positive one
  plane.normal_in_camera = sign * normal / norm;
  plane.offset_m = sign * refined(3) / norm;
  double sum_sq = 0.0;
  for (const pcl::index_t i : inliers) {
    const pcl::PointXYZ& p = (*cloud)[static_cast<size_t>(i)];
    sum_sq += std::pow(plane.Height(Eigen::Vector3d(p.x, p.y, p.z)), 2);
  }
  plane.num_inliers = static_cast<int>(inliers.size());
  plane.inlier_rmse_m = std::sqrt(sum_sq / std::max<size_t>(inliers.size(), 1));
  const Eigen::Matrix3Xd object = BackprojectInstance(frame, instance_id).points_in_camera;
  Eigen::Index behind = 0;
  for (Eigen::Index i = 0; i < object.cols(); ++i) behind += plane.Height(object.col(i)) < -options.inlier_distance_m;
  if (object.cols() == 0 || behind > options.max_share_behind * static_cast<double>(object.cols())) {
    return {std::nullopt, std::to_string(behind) + " of the object's " + std::to_string(object.cols()) +
                              " depth points lie behind the plane around it"};
  }
  return {plane, ""};
}

}  // namespace gcasp
