// Points of a mesh as a depth camera at the origin sees them, for tests of
// what consumes observed points.
#pragma once

#include <Eigen/Core>
#include <cstdint>
#include <random>
#include <vector>

#include "gcasp/core/sim3.h"
#include "gcasp/mesh/triangle_mesh.h"

namespace gcasp::testing {

// `n` surface samples of `mesh` (a draw of `seed`) placed by `pose`; with
// `visible_only`, only those on faces turned to the camera: one side of the
// object.
inline Eigen::Matrix3Xd PosedSurfacePoints(const TriangleMesh& mesh, const Sim3d& pose, int n, uint64_t seed,
                                           bool visible_only = true) {
  std::mt19937_64 rng(seed);
  std::vector<int> faces;
  const Eigen::Matrix3Xd samples = mesh.SampleSurface(n, rng, &faces);
  Eigen::Matrix3Xd kept(3, n);
  Eigen::Index k = 0;
  for (Eigen::Index i = 0; i < samples.cols(); ++i) {
    const Eigen::Vector3i f = mesh.faces.col(faces[static_cast<size_t>(i)]);
    const Eigen::Vector3d a = mesh.vertices.col(f(0)), b = mesh.vertices.col(f(1)), c = mesh.vertices.col(f(2));
    const Eigen::Vector3d normal = pose.RotationMatrix() * (b - a).cross(c - a);
    const Eigen::Vector3d p = pose * Eigen::Vector3d(samples.col(i));
    if (!visible_only || normal.dot(-p) > 0) kept.col(k++) = p;
  }
  return kept.leftCols(k);
}

}  // namespace gcasp::testing
