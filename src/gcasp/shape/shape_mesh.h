// Meshing a latent shape: g_f sampled on a regular grid over the canonical
// bounds, finely only near the surface (coarse-to-fine, mesh/sdf_grid.h),
// then marching cubes (mesh/marching_cubes.h).
#pragma once

#include "gcasp/mesh/sdf_grid.h"
#include "gcasp/mesh/triangle_mesh.h"
#include "gcasp/shape/shape_model.h"

namespace gcasp {

struct LatentMeshOptions {
  // Grid points along each side of the canonical cube; in [kMinResolution,
  // kMaxResolution] (beyond it the grid does not fit in memory).
  int resolution = 48;
  static constexpr int kMinResolution = 8, kMaxResolution = 512;
  // Coarse grid step in fine cells (a power of two); refinement goes level
  // by level (mesh/sdf_grid.h, kLevels). 1: evaluate everywhere. On
  // `gcasp bench mesh`, 8 evaluates ~12 % fewer points than 4 and is faster
  // than 16 (2 % fewer points, more network calls), with the same meshes.
  int coarse_factor = 8;
  // The Lipschitz bound assumed of g_f when points are decided without
  // evaluation from a neighbour's value (mesh/sdf_grid.h, kLevels);
  // >= 1.
  double band_scale = 1.1;
  // kLevelsTrackingSurface: the last level follows the surface and
  // evaluates only the corners of the cells it crosses; `gcasp bench mesh`
  // checks the meshes against evaluating every grid point. kLevels with
  // finest_band_scale (mesh/sdf_grid.h) is the alternative; kBand is
  // refused (the guard of g_c's spheres below works level by level).
  SdfGridRefinement refinement = SdfGridRefinement::kLevelsTrackingSurface;
  // kLevels only: the last level's band scale; negative: band_scale; 0: the
  // sign-changing cells only, which evaluates about half the points of -1.
  double finest_band_scale = -1.0;
  // g_f is trained on distances clamped at 0.1 network units (0.05 NOCS):
  // beyond that its magnitudes are not distances. A point decided on a
  // clearance beyond this is evaluated all the same when its cell comes
  // within sphere_margin of one of g_c's spheres (the surface lies near
  // them).
  double trusted_distance = 0.05;
  double sphere_margin = 0.05;
  // Half side of the canonical cube, NOCS units (the NOCS box fits in 0.5).
  double half_extent = 0.5;
  // Parts thinner than a grid cell (laptop screens: ~0.012 NOCS, a 48^3
  // cell is 0.021) break up when the zero level set is sampled. The
  // surface is extracted at +thin_offset grid cells (dilated: thin parts
  // survive) and every vertex then moved back by the same distance against
  // its normal (eroded: no bias on thick parts). The erosion keeps the
  // mesh closed and oriented but can fold marching cubes' sliver triangles
  // into small self-intersections. 0: plain zero level; >= 0.
  double thin_offset_cells = 0.5;

  // Throws std::invalid_argument naming the field.
  void Check() const;
};

struct LatentMeshResult {
  TriangleMesh mesh;  // NOCS frame, outward
  long num_evaluations = 0;
};

LatentMeshResult ExtractLatentMesh(const ShapeModel& model, const LatentCode& z, const LatentMeshOptions& options = {});

}  // namespace gcasp
