#include "gcasp/eval/box_iou.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include "gcasp/core/sim3.h"
#include "gcasp/geometry/box3d.h"

namespace gcasp {
namespace {

double LegacyIoU(const Eigen::Matrix4d& rt_1, const Eigen::Matrix4d& rt_2, const Eigen::Vector3d& size_1,
                 const Eigen::Vector3d& size_2) {
  auto transformed = [](const Eigen::Matrix4d& rt, const Eigen::Vector3d& size) {
    Eigen::Matrix<double, 4, 8> homogeneous;
    homogeneous.topRows<3>() = BoxCorners(size);
    homogeneous.row(3).setOnes();
    const Eigen::Matrix<double, 4, 8> out = rt * homogeneous;
    Eigen::Matrix<double, 3, 8> corners;
    for (int c = 0; c < 8; ++c) corners.col(c) = out.col(c).head<3>() / out(3, c);
    return corners;
  };
  const Eigen::Matrix<double, 3, 8> box_1 = transformed(rt_1, size_1);
  const Eigen::Matrix<double, 3, 8> box_2 = transformed(rt_2, size_2);
  // np.amax(bbox, axis=0) on the 3x8 array: one value per corner.
  const Eigen::Matrix<double, 1, 8> max_1 = box_1.colwise().maxCoeff();
  const Eigen::Matrix<double, 1, 8> min_1 = box_1.colwise().minCoeff();
  const Eigen::Matrix<double, 1, 8> max_2 = box_2.colwise().maxCoeff();
  const Eigen::Matrix<double, 1, 8> min_2 = box_2.colwise().minCoeff();
  const Eigen::Matrix<double, 1, 8> overlap = max_1.cwiseMin(max_2) - min_1.cwiseMax(min_2);
  double intersection = 0.0;
  if (overlap.minCoeff() >= 0.0) {
    intersection = 1.0;
    for (int c = 0; c < 8; ++c) intersection *= overlap(c);
  }
  double volume_1 = 1.0, volume_2 = 1.0;
  for (int c = 0; c < 8; ++c) {
    volume_1 *= max_1(c) - min_1(c);
    volume_2 *= max_2(c) - min_2(c);
  }
  return intersection / (volume_1 + volume_2 - intersection);
}

double ExactIoU(const Eigen::Matrix4d& rt_1, const Eigen::Matrix4d& rt_2, const Eigen::Vector3d& size_1,
                const Eigen::Vector3d& size_2) {
  constexpr double kAnyDeviation = std::numeric_limits<double>::infinity();
  const OrientedBox box_1 = OrientedBox::FromPose(Sim3d::FromMatrix(rt_1, kAnyDeviation), size_1);
  const OrientedBox box_2 = OrientedBox::FromPose(Sim3d::FromMatrix(rt_2, kAnyDeviation), size_2);
  return IntersectionOverUnion(box_1, box_2);
}

}  // namespace

double NocsBoxIoU(const Eigen::Matrix4d& camera_from_object_1, const Eigen::Matrix4d& camera_from_object_2,
                  const Eigen::Vector3d& size_1, const Eigen::Vector3d& size_2, IouMode mode) {
  switch (mode) {
    case IouMode::kLegacy:
      return LegacyIoU(camera_from_object_1, camera_from_object_2, size_1, size_2);
    case IouMode::kExact:
      return ExactIoU(camera_from_object_1, camera_from_object_2, size_1, size_2);
  }
  return 0.0;
}

double SymmetricNocsBoxIoU(const Eigen::Matrix4d& camera_from_object_1, const Eigen::Matrix4d& camera_from_object_2,
                           const Eigen::Vector3d& size_1, const Eigen::Vector3d& size_2, Category category_1,
                           Category category_2, bool handle_visible, IouMode mode) {
  if (category_1 != category_2 || !IsSymmetricAboutY(category_1, handle_visible)) {
    return NocsBoxIoU(camera_from_object_1, camera_from_object_2, size_1, size_2, mode);
  }
  constexpr int kNumRotations = 20;
  auto iou_at = [&](double theta) {
    Eigen::Matrix4d y_rotation = Eigen::Matrix4d::Identity();
    y_rotation(0, 0) = std::cos(theta);
    y_rotation(0, 2) = std::sin(theta);
    y_rotation(2, 0) = -std::sin(theta);
    y_rotation(2, 2) = std::cos(theta);
    return NocsBoxIoU(camera_from_object_1 * y_rotation, camera_from_object_2, size_1, size_2, mode);
  };
  double max_iou = 0.0, best_theta = 0.0;
  for (int i = 0; i < kNumRotations; ++i) {
    const double theta = 2.0 * M_PI * i / static_cast<double>(kNumRotations);
    const double iou = iou_at(theta);
    if (iou > max_iou) max_iou = iou, best_theta = theta;
  }
  if (mode == IouMode::kExact) {
    // The best of all turns: it lies within half a step of the best of the
    // 20, where the overlap rises toward it (golden-section search).
    constexpr double kInvPhi = 0.6180339887498949;
    double lo = best_theta - M_PI / kNumRotations, hi = best_theta + M_PI / kNumRotations;
    double a = hi - kInvPhi * (hi - lo), b = lo + kInvPhi * (hi - lo);
    double fa = iou_at(a), fb = iou_at(b);
    for (int it = 0; it < 60; ++it) {  // the interval shrinks to ~1e-13 rad
      if (fa < fb) {
        lo = a, a = b, fa = fb, b = lo + kInvPhi * (hi - lo), fb = iou_at(b);
      } else {
        hi = b, b = a, fb = fa, a = hi - kInvPhi * (hi - lo), fa = iou_at(a);
      }
    }
    max_iou = std::max({max_iou, fa, fb});
  }
  return max_iou;
}

}  // namespace gcasp
