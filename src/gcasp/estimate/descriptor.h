// The SIM(3)-invariant descriptor of gCasp: for pairs of label pairs
// ((a, b), (c, d)), the cosine between the normalised difference vectors
// (C_b - C_a) / |C_b - C_a| and (C_d - C_c) / |C_d - C_c| of the primitive
// centres. Rotation, translation and uniform scale leave every cosine
// unchanged, so observed centres (camera frame, metres) compare directly
// with g_c's (canonical frame).
#pragma once

#include <array>
#include <cstdint>
#include <vector>

#include <Eigen/Core>

namespace gcasp {

// Atomic descriptors as indices into a list of K centres.
using DescriptorIndex = std::vector<std::array<int, 4>>;

// `count` random atomic descriptors over K centres (a != b, c != d,
// {a, b} != {c, d}), deterministic for the seed. Throws
// std::invalid_argument for K < 3 or count < 1.
DescriptorIndex SampleDescriptorIndex(int num_centers, int count, uint64_t seed);

// The cosines (one per atomic descriptor). Pairs of coincident centres give
// 0 (and no gradient).
Eigen::VectorXd ComputeDescriptor(const Eigen::Matrix3Xd& centers, const DescriptorIndex& index);

// d(w . descriptor) / d centres (3xK) for weights w (one per atomic
// descriptor).
Eigen::Matrix3Xd DescriptorGradient(const Eigen::Matrix3Xd& centers, const DescriptorIndex& index,
                                    const Eigen::VectorXd& weights);

}  // namespace gcasp
