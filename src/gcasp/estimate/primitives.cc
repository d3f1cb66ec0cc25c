#include "gcasp/estimate/primitives.h"

#include <map>
#include <stdexcept>

namespace gcasp {

void PrimitiveOptions::Check() const {
  if (min_points_per_label < 1) throw std::invalid_argument("PrimitiveOptions.min_points_per_label must be >= 1");
  if (min_labels < 3) throw std::invalid_argument("PrimitiveOptions.min_labels must be >= 3");
  if (min_points < 1) throw std::invalid_argument("PrimitiveOptions.min_points must be >= 1");
}

PrimitivesOrReason CentralizePrimitives(const Eigen::Matrix3Xd& points, const std::vector<int>& labels,
                                        const PrimitiveOptions& options) {
  options.Check();
  if (static_cast<size_t>(points.cols()) != labels.size()) {
    throw std::invalid_argument("CentralizePrimitives: " + std::to_string(points.cols()) + " points but " +
                                std::to_string(labels.size()) + " labels");
  }
  std::map<int, std::pair<Eigen::Vector3d, int>> sums;
  int used = 0;
  for (size_t i = 0; i < labels.size(); ++i) {
    if (labels[i] < 0) continue;
    auto& [sum, count] = sums.try_emplace(labels[i], Eigen::Vector3d::Zero(), 0).first->second;
    sum += points.col(static_cast<Eigen::Index>(i));
    ++count;
    ++used;
  }
  PrimitivesOrReason result;
  if (used < options.min_points) {
    result.reason = std::to_string(used) + " labelled points, fewer than min_points " + std::to_string(options.min_points);
    return result;
  }
  ObservedPrimitives p;
  for (const auto& [label, sum_count] : sums) {
    if (sum_count.second < options.min_points_per_label) continue;
    p.labels.push_back(label);
    p.counts.push_back(sum_count.second);
  }
  if (static_cast<int>(p.labels.size()) < options.min_labels) {
    result.reason = std::to_string(p.labels.size()) + " labels with >= " + std::to_string(options.min_points_per_label) +
                    " points, fewer than min_labels " + std::to_string(options.min_labels);
    return result;
  }
  p.centers.resize(3, static_cast<Eigen::Index>(p.labels.size()));
  for (size_t k = 0; k < p.labels.size(); ++k) {
    const auto& [sum, count] = sums.at(p.labels[k]);
    p.centers.col(static_cast<Eigen::Index>(k)) = sum / count;
    p.num_points += count;
  }
  result.primitives = std::move(p);
  return result;
}

}  // namespace gcasp
