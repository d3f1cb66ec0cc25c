#include "gcasp/segment/segment_input.h"

#include <Eigen/Geometry>
#include <algorithm>
#include <numeric>
#include <stdexcept>

#include "gcasp/core/logging.h"

namespace gcasp {
namespace {

double Percentile(std::vector<double> values, double fraction) {
  const size_t k = std::min(values.size() - 1, static_cast<size_t>(fraction * static_cast<double>(values.size())));
  std::nth_element(values.begin(), values.begin() + static_cast<long>(k), values.end());
  return values[k];
}

// `v` less its part along the unit `normal`.
Eigen::Vector3d NormalTo(const Eigen::Vector3d& v, const Eigen::Vector3d& normal) { return v - v.dot(normal) * normal; }

// Rows x, y, z of the view axes for a cloud centred on `ray` (unit).
Eigen::Matrix3d ViewAxes(const Eigen::Vector3d& ray) {
  Eigen::Vector3d x = NormalTo(Eigen::Vector3d::UnitX(), ray);
  if (x.norm() < 1e-6) x = NormalTo(Eigen::Vector3d::UnitY(), ray);
  x.normalize();
  Eigen::Matrix3d axes;
  axes.row(0) = x.transpose();
  axes.row(1) = ray.cross(x).transpose();
  axes.row(2) = ray.transpose();
  return axes;
}

// Rows x, y, z of the gravity axes: y = -up, z the ray's horizontal part.
Eigen::Matrix3d GravityAxes(const Eigen::Vector3d& ray, const Eigen::Vector3d& up_in_camera) {
  const double length = up_in_camera.norm();
  if (!(length > 1e-12) || !up_in_camera.allFinite()) {
    throw std::invalid_argument("ComputeCloudFrame: the up direction must be finite and non-zero");
  }
  const Eigen::Vector3d up = up_in_camera / length;
  Eigen::Vector3d forward = NormalTo(ray, up);
  // Looking (nearly) straight down or up the ray has no horizontal part:
  // the image's up direction points away from the camera then.
  if (forward.norm() < 0.05) forward = NormalTo(-Eigen::Vector3d::UnitY(), up);
  if (forward.norm() < 1e-6) forward = NormalTo(Eigen::Vector3d::UnitX(), up);
  forward.normalize();
  Eigen::Matrix3d axes;
  axes.row(1) = -up.transpose();
  axes.row(2) = forward.transpose();
  axes.row(0) = (-up).cross(forward).transpose();
  return axes;
}

}  // namespace

const char* Name(CloudAxes axes) {
  switch (axes) {
    case CloudAxes::kView:
      return "view";
    case CloudAxes::kGravity:
      return "gravity";
  }
  LOG(FATAL) << "unknown CloudAxes " << static_cast<int>(axes);
}

CloudAxes ParseCloudAxes(const std::string& name) {
  for (const CloudAxes axes : {CloudAxes::kView, CloudAxes::kGravity}) {
    if (name == Name(axes)) return axes;
  }
  throw std::invalid_argument("unknown cloud axes '" + name + "' (view or gravity)");
}

CloudFrame ComputeCloudFrame(const Eigen::Matrix3Xd& points_in_camera, CloudAxes axes,
                             const Eigen::Vector3d& up_in_camera) {
  const Eigen::Index n = points_in_camera.cols();
  if (n == 0) throw std::invalid_argument("ComputeCloudFrame: no points");
  CloudFrame frame;
  std::vector<double> values(static_cast<size_t>(n));
  for (int axis = 0; axis < 3; ++axis) {
    for (Eigen::Index i = 0; i < n; ++i) values[static_cast<size_t>(i)] = points_in_camera(axis, i);
    frame.center_in_camera(axis) = Percentile(values, 0.5);
  }
  const double range = frame.center_in_camera.norm();
  if (!(range > 1e-9)) throw std::invalid_argument("ComputeCloudFrame: the cloud's centre is at the camera");
  const Eigen::Vector3d ray = frame.center_in_camera / range;
  frame.cloud_from_camera = axes == CloudAxes::kView ? ViewAxes(ray) : GravityAxes(ray, up_in_camera);
  for (Eigen::Index i = 0; i < n; ++i) {
    values[static_cast<size_t>(i)] = (points_in_camera.col(i) - frame.center_in_camera).norm();
  }
  frame.scale = std::max(Percentile(values, 0.9), 1e-4);
  return frame;
}

Eigen::Matrix3Xf ToCloudFrame(const CloudFrame& frame, const Eigen::Matrix3Xd& points_in_camera) {
  const Eigen::Matrix3Xd local =
      (frame.cloud_from_camera * (points_in_camera.colwise() - frame.center_in_camera)) / frame.scale;
  return local.cast<float>().cwiseMax(-kCloudClamp).cwiseMin(kCloudClamp);
}

std::vector<int> SampleCloudIndices(int available, int count, std::mt19937_64& rng) {
  if (available < 1 || count < 1) throw std::invalid_argument("SampleCloudIndices: needs points and a count >= 1");
  std::vector<int> all(static_cast<size_t>(available));
  std::iota(all.begin(), all.end(), 0);
  std::vector<int> out;
  out.reserve(static_cast<size_t>(count));
  while (static_cast<int>(out.size()) < count) {
    const int take = std::min(available, count - static_cast<int>(out.size()));
    // A partial Fisher-Yates shuffle: the first `take` are a uniform draw.
    for (int i = 0; i < take; ++i) {
      std::uniform_int_distribution<int> pick(i, available - 1);
      std::swap(all[static_cast<size_t>(i)], all[static_cast<size_t>(pick(rng))]);
    }
    out.insert(out.end(), all.begin(), all.begin() + take);
  }
  return out;
}

}  // namespace gcasp
