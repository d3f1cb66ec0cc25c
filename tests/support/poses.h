// A 4x4 [sR | t] built exactly from its parts (no quaternion round trip, so
// test inputs are bit-for-bit what the test states).
#pragma once

#include <cstdint>
#include <random>

#include <Eigen/Core>
#include <Eigen/Geometry>

namespace gcasp::testing {

inline Eigen::Matrix4d Pose(double scale, const Eigen::Matrix3d& rotation, const Eigen::Vector3d& translation) {
  Eigen::Matrix4d m = Eigen::Matrix4d::Identity();
  m.topLeftCorner<3, 3>() = scale * rotation;
  m.topRightCorner<3, 1>() = translation;
  return m;
}

// A rotation drawn uniformly (normalised Gaussian quaternion), deterministic
// for the seed.
inline Eigen::Matrix3d RandomRotation(uint64_t seed) {
  std::mt19937_64 rng(seed);
  std::normal_distribution<double> normal;
  return Eigen::Quaterniond(Eigen::Vector4d(normal(rng), normal(rng), normal(rng), normal(rng)).normalized())
      .toRotationMatrix();
}

// The next uniformly drawn rotation of a stream (normalised Gaussian
// quaternion), for tests that draw many from one generator.
inline Eigen::Matrix3d RandomRotation(std::mt19937_64* rng) {
  std::normal_distribution<double> normal;
  return Eigen::Quaterniond(normal(*rng), normal(*rng), normal(*rng), normal(*rng)).normalized().toRotationMatrix();
}

}  // namespace gcasp::testing
