// Meshing a latent shape: g_f sampled on a regular grid over the canonical
// bounds, finely only near the surface (coarse-to-fine, mesh/sdf_grid.h),
// then marching cubes (mesh/marching_cubes.h).
#pragma once

#include "gcasp/mesh/triangle_mesh.h"
#include "gcasp/shape/shape_model.h"

namespace gcasp {

struct LatentMeshOptions {
  // Grid points along each side of the canonical cube; >= 8.
  int resolution = 48;
  // Coarse grid step in fine cells (a power of two). g_f is trained on
  // distances clamped at 0.1 network units (0.05 NOCS): beyond that its
  // magnitudes are not distances, so the coarse cell's half-diagonal must
  // stay inside the truncation for the pruning to be safe; 2 keeps it so at
  // resolution >= 32.
  int coarse_factor = 2;
  // Refine coarse cells with a corner within band_scale * half-diagonal; >= 1.
  double band_scale = 1.2;
  // Half side of the canonical cube, NOCS units (the NOCS box fits in 0.5).
  double half_extent = 0.5;

  // Throws std::invalid_argument naming the field.
  void Check() const;
};

struct LatentMeshResult {
  TriangleMesh mesh;  // NOCS frame, outward
  long num_evaluations = 0;
};

LatentMeshResult ExtractLatentMesh(const ShapeModel& model, const LatentCode& z, const LatentMeshOptions& options = {});

}  // namespace gcasp
