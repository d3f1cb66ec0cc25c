#include "gcasp/estimate/primitives.h"

#include <algorithm>
#include <cmath>
#include <map>
#include <stdexcept>

namespace gcasp {

void PrimitiveOptions::Check() const {
  if (min_points_per_label < 1) throw std::invalid_argument("PrimitiveOptions.min_points_per_label must be >= 1");
  if (min_labels < 3) throw std::invalid_argument("PrimitiveOptions.min_labels must be >= 3");
  if (min_points < 1) throw std::invalid_argument("PrimitiveOptions.min_points must be >= 1");
  if (!(min_confidence >= 0 && min_confidence < 1)) {
    throw std::invalid_argument("PrimitiveOptions.min_confidence must be in [0, 1)");
  }
  if (!(outlier_radius_relative >= 0))
    throw std::invalid_argument("PrimitiveOptions.outlier_radius_relative must be >= 0");
}

namespace {

// The median of each coordinate of the points `members`.
Eigen::Vector3d CoordinateMedian(const Eigen::Matrix3Xd& points, const std::vector<int>& members) {
  Eigen::Vector3d median;
  std::vector<double> values(members.size());
  for (int axis = 0; axis < 3; ++axis) {
    for (size_t i = 0; i < members.size(); ++i) values[i] = points(axis, members[i]);
    std::nth_element(values.begin(), values.begin() + static_cast<long>(values.size() / 2), values.end());
    median(axis) = values[values.size() / 2];
  }
  return median;
}

// The RMS distance of the points `members` from their mean.
double RmsExtent(const Eigen::Matrix3Xd& points, const std::vector<int>& members) {
  Eigen::Vector3d mean = Eigen::Vector3d::Zero();
  for (int i : members) mean += points.col(i);
  mean /= static_cast<double>(members.size());
  double sum = 0.0;
  for (int i : members) sum += (points.col(i) - mean).squaredNorm();
  return std::sqrt(sum / static_cast<double>(members.size()));
}

}  // namespace

PrimitivesOrReason CentralizePrimitives(const Eigen::Matrix3Xd& points, const std::vector<int>& labels,
                                        const PrimitiveOptions& options, const std::vector<float>& confidences) {
  options.Check();
  if (static_cast<size_t>(points.cols()) != labels.size()) {
    throw std::invalid_argument("CentralizePrimitives: " + std::to_string(points.cols()) + " points but " +
                                std::to_string(labels.size()) + " labels");
  }
  if (!confidences.empty() && confidences.size() != labels.size()) {
    throw std::invalid_argument("CentralizePrimitives: " + std::to_string(confidences.size()) + " confidences for " +
                                std::to_string(labels.size()) + " labels");
  }
  auto weight = [&](int i) {
    return confidences.empty() ? 1.0 : static_cast<double>(confidences[static_cast<size_t>(i)]);
  };
  std::map<int, std::vector<int>> members;
  std::vector<int> used;
  for (size_t i = 0; i < labels.size(); ++i) {
    if (labels[i] < 0 || weight(static_cast<int>(i)) < options.min_confidence) continue;
    members[labels[i]].push_back(static_cast<int>(i));
    used.push_back(static_cast<int>(i));
  }
  PrimitivesOrReason result;
  if (static_cast<int>(used.size()) < options.min_points) {
    result.reason =
        std::to_string(used.size()) + " labelled points, fewer than min_points " + std::to_string(options.min_points);
    return result;
  }
  const double outlier_radius = options.outlier_radius_relative * RmsExtent(points, used);
  ObservedPrimitives p;
  std::vector<Eigen::Vector3d> centers;
  for (auto& [label, indices] : members) {
    if (static_cast<int>(indices.size()) < options.min_points_per_label) continue;
    if (outlier_radius > 0) {
      const Eigen::Vector3d median = CoordinateMedian(points, indices);
      std::erase_if(indices, [&](int i) { return (points.col(i) - median).norm() > outlier_radius; });
      if (static_cast<int>(indices.size()) < options.min_points_per_label) continue;
    }
    Eigen::Vector3d sum = Eigen::Vector3d::Zero();
    double total = 0.0;
    for (int i : indices) {
      sum += weight(i) * points.col(i);
      total += weight(i);
    }
    if (!(total > 0)) continue;
    p.labels.push_back(label);
    p.counts.push_back(static_cast<int>(indices.size()));
    p.num_points += static_cast<int>(indices.size());
    centers.push_back(sum / total);
  }
  if (static_cast<int>(p.labels.size()) < options.min_labels) {
    result.reason = std::to_string(p.labels.size()) +
                    " labels with >= " + std::to_string(options.min_points_per_label) +
                    " points, fewer than min_labels " + std::to_string(options.min_labels);
    return result;
  }
  p.centers.resize(3, static_cast<Eigen::Index>(centers.size()));
  for (size_t k = 0; k < centers.size(); ++k) p.centers.col(static_cast<Eigen::Index>(k)) = centers[k];
  result.primitives = std::move(p);
  return result;
}

}  // namespace gcasp
