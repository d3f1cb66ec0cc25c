// Sampling a signed-distance function on a regular grid, evaluating it
// finely only near the surface (coarse-to-fine): far from the surface the
// coarse value's sign is all marching cubes needs.
#pragma once

#include <functional>
#include <limits>

#include <Eigen/Core>
#include <Eigen/Geometry>

#include "gcasp/mesh/marching_cubes.h"

namespace gcasp {

// Evaluates the signed distance (negative inside) of every column of
// `points` into `distances` (resized by the callee or pre-sized N).
using BatchSdf = std::function<void(const Eigen::Matrix3Xd& points, Eigen::VectorXd* distances)>;

// How SampleSdfGrid refines the coarse grid.
enum class SdfGridRefinement {
  // From the coarse grid to the fine one at once: every fine point of a
  // coarse cell with a corner whose |SDF| is below band_scale * the cell's
  // half-diagonal; the others take the nearest coarse point's value.
  kBand,
  // Level by level (step coarse_factor, coarse_factor / 2, ..., 1), deciding
  // each new point on its own: a point whose distance d to an already known
  // neighbour (a corner of its cell, or a point of the same level with one
  // odd coordinate fewer) satisfies |SDF(neighbour)| >= band_scale * d
  // takes the neighbour's sign unevaluated, as no surface can lie between
  // them; what is left of the neighbour's clearance carries on to the next
  // level. At the last level the clearance must reach one grid step
  // further (no unevaluated value on an edge marching cubes interpolates),
  // so every grid point ends with the sign full evaluation would give it
  // and every vertex where full evaluation puts it (band_scale >= the
  // SDF's Lipschitz constant). Here band_scale is that constant, not a
  // cell band.
  kLevels,
  // kLevels down to the last level, which evaluates just the corners of the
  // fine cells the surface passes through, found by following it (face by
  // face) from the sign changes on the edges of the previous level's cells.
  // Fine points not evaluated take the sign of an evaluated neighbour.
  // Misses only surface parts that cross no edge of a sign-changing cell
  // (parts thinner than a fine cell), as kLevels with finest_band_scale 0
  // does too.
  kLevelsTrackingSurface,
};

struct SdfGridOptions {
  // Grid points along the longest side of `bounds`; >= 8.
  int resolution = 128;
  // The coarse grid has resolution / coarse_factor points per side; a power
  // of two >= 1 (1 = evaluate everywhere).
  int coarse_factor = 4;
  // Fine points are evaluated inside coarse cells with a corner whose |SDF|
  // is below band_scale * the cell's half-diagonal; >= 1 (1 suffices for a
  // true distance function; larger is safer for bounds of one).
  double band_scale = 1.5;
  // Empty cells of margin around `bounds` so that the surface is closed; >= 1.
  int margin = 2;
  // How the fine points are filled in from the coarse grid.
  SdfGridRefinement refinement = SdfGridRefinement::kBand;
  // kLevels only: the band scale of the last level; negative: band_scale.
  // 0 evaluates only the new points of the 2-cells whose corners change
  // sign, which can miss features thinner than two fine cells.
  double finest_band_scale = -1.0;
  // kLevels and kLevelsTrackingSurface: the SDF's magnitudes are true distances up to this
  // value (e.g. a network trained on truncated distances); a point decided
  // on clearance beyond it is decided so only where `must_refine` agrees.
  // Infinity: an exact distance.
  double trusted_distance = std::numeric_limits<double>::infinity();
  // kLevels and kLevelsTrackingSurface: whether the points of a cell of the level (its box;
  // grown by one grid step at the last level) must be evaluated although
  // their neighbours' values beyond trusted_distance say no surface is
  // near; asked at most once per cell and level.
  std::function<bool(const Eigen::AlignedBox3d&)> must_refine;

  // Throws std::invalid_argument naming the field.
  void Check() const;
};

struct SdfGridResult {
  ScalarGrid grid;
  // Number of SDF evaluations made (coarse + fine).
  long num_evaluations = 0;
};

// The grid spacing SampleSdfGrid uses for `bounds` and `options`.
double SdfGridSpacing(const Eigen::AlignedBox3d& bounds, const SdfGridOptions& options);

// Samples `sdf` over `bounds` (grown by the margin). Points not evaluated
// finely hold a value with the coarse sign and magnitude >= the band.
SdfGridResult SampleSdfGrid(const BatchSdf& sdf, const Eigen::AlignedBox3d& bounds, const SdfGridOptions& options = {});

}  // namespace gcasp
