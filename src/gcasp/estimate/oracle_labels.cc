#include "gcasp/estimate/oracle_labels.h"

#include <algorithm>
#include <random>
#include <stdexcept>

#include "gcasp/estimate/primitives.h"
#include "gcasp/segment/primitive_labels.h"

namespace gcasp {

void OracleLabelOptions::Check() const {
  if (!(flip_fraction >= 0 && flip_fraction <= 1))
    throw std::invalid_argument("OracleLabelOptions.flip_fraction must be in [0, 1]");
  if (!(dust_fraction >= 0 && dust_fraction < 1))
    throw std::invalid_argument("OracleLabelOptions.dust_fraction must be in [0, 1)");
}

std::vector<int> OracleLabels(const Eigen::Matrix3Xd& points_in_camera, const std::vector<char>& on_object,
                              const Sim3d& camera_from_object, const std::vector<Sphere>& spheres,
                              const OracleLabelOptions& options) {
  options.Check();
  if (on_object.size() != static_cast<size_t>(points_in_camera.cols())) {
    throw std::invalid_argument("OracleLabels: on_object has " + std::to_string(on_object.size()) + " entries for " +
                                std::to_string(points_in_camera.cols()) + " points");
  }
  if (spheres.empty()) throw std::invalid_argument("OracleLabels: no spheres");
  const int n_spheres = static_cast<int>(spheres.size());
  Eigen::Matrix3Xd centers(3, n_spheres);
  for (int i = 0; i < n_spheres; ++i) centers.col(i) = spheres[static_cast<size_t>(i)].center.cast<double>();
  std::vector<int> labels = NearestPrimitiveLabels(points_in_camera, on_object, camera_from_object, centers);
  std::vector<size_t> object_points;
  for (size_t p = 0; p < labels.size(); ++p) {
    if (labels[p] != kDustLabel) object_points.push_back(p);
  }
  std::mt19937_64 rng(options.seed);
  std::shuffle(object_points.begin(), object_points.end(), rng);
  const size_t n_flip = static_cast<size_t>(std::llround(options.flip_fraction * object_points.size()));
  const size_t n_dust = static_cast<size_t>(std::llround(options.dust_fraction * object_points.size()));
  std::uniform_int_distribution<int> other(0, n_spheres - 2);
  for (size_t q = 0; q < object_points.size(); ++q) {
    int& label = labels[object_points[q]];
    if (q < n_flip) {
      const int draw = other(rng);
      label = draw >= label ? draw + 1 : draw;  // any primitive but the true one
    } else if (q < n_flip + n_dust) {
      label = kDustLabel;
    }
  }
  return labels;
}

}  // namespace gcasp
