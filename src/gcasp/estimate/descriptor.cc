#include "gcasp/estimate/descriptor.h"

#include <random>
#include <stdexcept>

namespace gcasp {

DescriptorIndex SampleDescriptorIndex(int num_centers, int count, uint64_t seed) {
  if (num_centers < 3) throw std::invalid_argument("SampleDescriptorIndex: needs >= 3 centres");
  if (count < 1) throw std::invalid_argument("SampleDescriptorIndex: count must be >= 1");
  std::mt19937_64 rng(seed);
  std::uniform_int_distribution<int> pick(0, num_centers - 1);
  DescriptorIndex index;
  index.reserve(static_cast<size_t>(count));
  while (static_cast<int>(index.size()) < count) {
    const std::array<int, 4> q = {pick(rng), pick(rng), pick(rng), pick(rng)};
    if (q[0] == q[1] || q[2] == q[3]) continue;
    if (std::min(q[0], q[1]) == std::min(q[2], q[3]) && std::max(q[0], q[1]) == std::max(q[2], q[3])) continue;
    index.push_back(q);
  }
  return index;
}

namespace {

constexpr double kTiny = 1e-12;

}  // namespace

Eigen::VectorXd ComputeDescriptor(const Eigen::Matrix3Xd& centers, const DescriptorIndex& index) {
  Eigen::VectorXd f(static_cast<Eigen::Index>(index.size()));
  for (size_t m = 0; m < index.size(); ++m) {
    const auto& [a, b, c, d] = index[m];
    const Eigen::Vector3d u = centers.col(b) - centers.col(a), v = centers.col(d) - centers.col(c);
    const double nu = u.norm(), nv = v.norm();
    f(static_cast<Eigen::Index>(m)) = (nu < kTiny || nv < kTiny) ? 0.0 : u.dot(v) / (nu * nv);
  }
  return f;
}

Eigen::Matrix3Xd DescriptorGradient(const Eigen::Matrix3Xd& centers, const DescriptorIndex& index,
                                    const Eigen::VectorXd& weights) {
  Eigen::Matrix3Xd g = Eigen::Matrix3Xd::Zero(3, centers.cols());
  for (size_t m = 0; m < index.size(); ++m) {
    const auto& [a, b, c, d] = index[m];
    const Eigen::Vector3d u = centers.col(b) - centers.col(a), v = centers.col(d) - centers.col(c);
    const double nu = u.norm(), nv = v.norm();
    if (nu < kTiny || nv < kTiny) continue;
    const Eigen::Vector3d uh = u / nu, vh = v / nv;
    const double cosine = uh.dot(vh), w = weights(static_cast<Eigen::Index>(m));
    // d cos / d u = (vh - cos uh) / |u|, and likewise for v.
    const Eigen::Vector3d du = w * (vh - cosine * uh) / nu, dv = w * (uh - cosine * vh) / nv;
    g.col(b) += du;
    g.col(a) -= du;
    g.col(d) += dv;
    g.col(c) -= dv;
  }
  return g;
}

}  // namespace gcasp
