// Iso-surfaces of scalar fields sampled on regular grids (VTK's flying
// edges, a marching-cubes variant producing shared, crack-free vertices).
#pragma once

#include <vector>

#include <Eigen/Core>

#include "gcasp/mesh/triangle_mesh.h"

namespace gcasp {

// Values at origin + spacing * (i, j, k), stored x fastest:
// values[i + size.x() * (j + size.y() * k)].
struct ScalarGrid {
  Eigen::Vector3i size = Eigen::Vector3i::Zero();
  Eigen::Vector3d origin = Eigen::Vector3d::Zero();
  double spacing = 1.0;
  std::vector<float> values;

  ScalarGrid() = default;
  ScalarGrid(const Eigen::Vector3i& size, const Eigen::Vector3d& origin, double spacing, float fill = 0.0f);
  // The index into `values` of point (i, j, k), and back.
  size_t Index(int i, int j, int k) const { return i + size.x() * (j + size.y() * static_cast<size_t>(k)); }
  Eigen::Vector3i Coordinates(size_t index) const {
    return Eigen::Vector3i(static_cast<int>(index % size.x()), static_cast<int>((index / size.x()) % size.y()),
                           static_cast<int>(index / (static_cast<size_t>(size.x()) * size.y())));
  }
  float& at(int i, int j, int k) { return values[Index(i, j, k)]; }
  float at(int i, int j, int k) const { return values[Index(i, j, k)]; }
  Eigen::Vector3d Point(int i, int j, int k) const { return origin + spacing * Eigen::Vector3d(i, j, k); }
};

// The surface where the field equals `iso`, oriented so that normals point
// towards larger values (outwards for a signed distance, negative inside).
// Values exactly at `iso` are nudged off it so that the result is manifold.
// A field whose surface reaches the grid's border gives an open mesh.
TriangleMesh ExtractIsosurface(const ScalarGrid& grid, double iso = 0.0);

}  // namespace gcasp
