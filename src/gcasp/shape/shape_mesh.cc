#include "gcasp/shape/shape_mesh.h"

#include <algorithm>
#include <array>
#include <stdexcept>
#include <string>

#include "gcasp/mesh/marching_cubes.h"
#include "gcasp/mesh/sdf_grid.h"

namespace gcasp {

void LatentMeshOptions::Check() const {
  if (resolution < kMinResolution || resolution > kMaxResolution) {
    throw std::invalid_argument("LatentMeshOptions.resolution must be in [" + std::to_string(kMinResolution) + ", " +
                                std::to_string(kMaxResolution) + "], got " + std::to_string(resolution));
  }
  if (coarse_factor < 1 || (coarse_factor & (coarse_factor - 1)) != 0) {
    throw std::invalid_argument("LatentMeshOptions.coarse_factor must be a power of two >= 1");
  }
  if (!(band_scale >= 1.0)) throw std::invalid_argument("LatentMeshOptions.band_scale must be >= 1");
  if (!(trusted_distance > 0)) throw std::invalid_argument("LatentMeshOptions.trusted_distance must be > 0");
  if (!(sphere_margin >= 0)) throw std::invalid_argument("LatentMeshOptions.sphere_margin must be >= 0");
  if (refinement == SdfGridRefinement::kBand) {
    throw std::invalid_argument("LatentMeshOptions.refinement must be kLevels or kLevelsTrackingSurface");
  }
  if (refinement != SdfGridRefinement::kLevels && finest_band_scale != -1.0) {
    throw std::invalid_argument("LatentMeshOptions.finest_band_scale applies to refinement kLevels only");
  }
  if (!(half_extent > 0)) throw std::invalid_argument("LatentMeshOptions.half_extent must be > 0");
  if (!(thin_offset_cells >= 0)) throw std::invalid_argument("LatentMeshOptions.thin_offset_cells must be >= 0");
}

LatentMeshResult ExtractLatentMesh(const ShapeModel& model, const LatentCode& z, const LatentMeshOptions& options) {
  options.Check();
  SdfGridOptions grid_options;
  grid_options.resolution = options.resolution;
  grid_options.coarse_factor = options.coarse_factor;
  grid_options.band_scale = options.band_scale;
  grid_options.margin = 1;
  grid_options.refinement = options.refinement;
  grid_options.finest_band_scale = options.finest_band_scale;
  grid_options.trusted_distance = options.trusted_distance;
  // g_c's spheres for the guard: centres and squared reach (radius plus
  // margin), laid out for a plain loop with an early exit.
  const std::vector<Sphere> spheres = model.Spheres(z);
  std::vector<std::array<double, 4>> reach;  // x, y, z, (radius + margin)^2
  reach.reserve(spheres.size());
  for (const Sphere& s : spheres) {
    const double r = s.radius + options.sphere_margin;
    reach.push_back({s.center.x(), s.center.y(), s.center.z(), r * r});
  }
  grid_options.must_refine = [&](const Eigen::AlignedBox3d& cell) {
    const Eigen::Vector3d lo = cell.min(), hi = cell.max();
    for (const std::array<double, 4>& s : reach) {
      double squared = 0.0;
      for (int a = 0; a < 3; ++a) {
        const double outside = std::max({lo(a) - s[a], s[a] - hi(a), 0.0});
        squared += outside * outside;
      }
      if (squared < s[3]) return true;
    }
    return false;
  };
  const Eigen::AlignedBox3d bounds(Eigen::Vector3d::Constant(-options.half_extent),
                                   Eigen::Vector3d::Constant(options.half_extent));
  const double offset = options.thin_offset_cells * SdfGridSpacing(bounds, grid_options);
  const BatchSdf sdf = [&](const Eigen::Matrix3Xd& points, Eigen::VectorXd* distances) {
    *distances = model.Sdf(z, points.cast<float>()).cast<double>().array() - offset;
  };
  const SdfGridResult grid = SampleSdfGrid(sdf, bounds, grid_options);
  LatentMeshResult result;
  result.mesh = ExtractIsosurface(grid.grid, 0.0);
  if (offset > 0 && !result.mesh.Empty()) {
    // Erode back: area-weighted vertex normals (outward).
    TriangleMesh& mesh = result.mesh;
    Eigen::Matrix3Xd normals = Eigen::Matrix3Xd::Zero(3, mesh.NumVertices());
    for (int f = 0; f < mesh.NumFaces(); ++f) {
      const Eigen::Vector3i t = mesh.faces.col(f);
      const Eigen::Vector3d n =
          (mesh.vertices.col(t[1]) - mesh.vertices.col(t[0])).cross(mesh.vertices.col(t[2]) - mesh.vertices.col(t[0]));
      for (int c = 0; c < 3; ++c) normals.col(t[c]) += n;
    }
    for (int v = 0; v < mesh.NumVertices(); ++v) {
      const double norm = normals.col(v).norm();
      if (norm > 0) mesh.vertices.col(v) -= offset * normals.col(v) / norm;
    }
  }
  result.num_evaluations = grid.num_evaluations;
  return result;
}

}  // namespace gcasp
