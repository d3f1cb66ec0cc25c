#include "gcasp/mesh/sdf_grid.h"

#include <cmath>
#include <functional>
#include <stdexcept>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "gcasp/mesh/mesh_check.h"
#include "mesh/mesh_fixtures.h"

namespace gcasp {
namespace {

using testing::BoxSdf;

using PointSdf = std::function<double(const Eigen::Vector3d&)>;

BatchSdf Batch(const PointSdf& f, long* calls = nullptr) {
  return [f, calls](const Eigen::Matrix3Xd& points, Eigen::VectorXd* distances) {
    EXPECT_EQ(distances->size(), points.cols());  // pre-sized by the caller
    distances->resize(points.cols());
    for (Eigen::Index i = 0; i < points.cols(); ++i) (*distances)(i) = f(points.col(i));
    if (calls) *calls += points.cols();
  };
}

const Eigen::Vector3d kCenter(0.013, -0.021, 0.007);

double Sphere(const Eigen::Vector3d& p) { return (p - kCenter).norm() - 0.4; }
double Box(const Eigen::Vector3d& p) { return BoxSdf(p - kCenter, Eigen::Vector3d(0.35, 0.22, 0.3)); }
// A sphere of radius 1.28 fine cells at fine index (34, 34, 34), two fine
// cells from the nearest coarse point for coarse factors 4 and 8: all
// corners of its coarse cell are outside it.
double TinySphere(const Eigen::Vector3d& p) { return p.norm() - 0.02; }

// Bounds of side 1 at resolution 65 with a margin of 4: spacing 1/64
// exactly, 64 + 2 * 4 cells, a multiple of 8: the fine grids of coarse
// factors 1, 2, 4 and 8 coincide.
const Eigen::AlignedBox3d kBounds(Eigen::Vector3d::Constant(-0.5), Eigen::Vector3d::Constant(0.5));

SdfGridOptions Options(int coarse_factor, double band_scale = 1.5) {
  SdfGridOptions options;
  options.resolution = 65;
  options.coarse_factor = coarse_factor;
  options.band_scale = band_scale;
  options.margin = 4;
  return options;
}

int Sign(float v) { return (v > 0.0f) - (v < 0.0f); }

TEST(SdfGridOptions, CheckNamesTheField) {
  auto message = [](const SdfGridOptions& o) {
    try {
      o.Check();
    } catch (const std::invalid_argument& e) {
      return std::string(e.what());
    }
    return std::string("<no throw>");
  };
  EXPECT_NO_THROW(SdfGridOptions{}.Check());
  SdfGridOptions o;
  o.resolution = 7;
  EXPECT_NE(message(o).find("resolution"), std::string::npos);
  o = {};
  o.coarse_factor = 3;
  EXPECT_NE(message(o).find("coarse_factor"), std::string::npos);
  o.coarse_factor = 0;
  EXPECT_NE(message(o).find("coarse_factor"), std::string::npos);
  o = {};
  o.band_scale = 0.99;
  EXPECT_NE(message(o).find("band_scale"), std::string::npos);
  o.band_scale = std::nan("");
  EXPECT_NE(message(o).find("band_scale"), std::string::npos);
  o = {};
  o.margin = 0;
  EXPECT_NE(message(o).find("margin"), std::string::npos);
  // The last level's band is a kLevels option; the other modes refuse it.
  o = {};
  o.finest_band_scale = 0.0;
  EXPECT_NE(message(o).find("finest_band_scale"), std::string::npos);
  o.refinement = SdfGridRefinement::kLevelsTrackingSurface;
  EXPECT_NE(message(o).find("finest_band_scale"), std::string::npos);
  o.refinement = SdfGridRefinement::kLevels;
  EXPECT_NO_THROW(o.Check());
}

TEST(SampleSdfGrid, RejectsEmptyBoundsAndBadOptions) {
  EXPECT_THROW(SampleSdfGrid(Batch(Sphere), Eigen::AlignedBox3d()), std::invalid_argument);
  SdfGridOptions bad;
  bad.coarse_factor = 6;
  EXPECT_THROW(SampleSdfGrid(Batch(Sphere), kBounds, bad), std::invalid_argument);
}

TEST(SampleSdfGrid, GridCoversTheBoundsWithTheMargin) {
  const Eigen::AlignedBox3d bounds(Eigen::Vector3d(-0.3, 0.1, 2.0), Eigen::Vector3d(0.5, 0.4, 2.25));
  for (int c : {1, 2, 4, 8}) {
    SdfGridOptions options;
    options.resolution = 33;
    options.coarse_factor = c;
    options.margin = 3;
    const ScalarGrid grid = SampleSdfGrid(Batch(Sphere), bounds, options).grid;
    EXPECT_DOUBLE_EQ(grid.spacing, 0.8 / 32);
    const Eigen::Vector3d last = grid.Point(grid.size.x() - 1, grid.size.y() - 1, grid.size.z() - 1);
    for (int a = 0; a < 3; ++a) {
      EXPECT_EQ((grid.size(a) - 1) % c, 0) << "axis " << a << " c " << c;
      EXPECT_LE(grid.origin(a), bounds.min()(a) - 3 * grid.spacing + 1e-12) << "axis " << a << " c " << c;
      EXPECT_GE(last(a), bounds.max()(a) + 3 * grid.spacing - 1e-12) << "axis " << a << " c " << c;
      // Centred on the bounds, and no more than c - 1 extra cells.
      EXPECT_NEAR(0.5 * (grid.origin(a) + last(a)), bounds.center()(a), 1e-12);
      EXPECT_LE(grid.size(a) - 1, std::ceil(bounds.sizes()(a) / grid.spacing - 1e-9) + 1 + 6 + (c - 1));
    }
    EXPECT_EQ(grid.values.size(), static_cast<size_t>(grid.size.prod()));
  }
}

TEST(SampleSdfGrid, CoarseFactorOneEvaluatesEveryPoint) {
  long calls = 0;
  const SdfGridResult result = SampleSdfGrid(Batch(Sphere, &calls), kBounds, Options(1));
  const ScalarGrid& grid = result.grid;
  EXPECT_EQ(grid.size, Eigen::Vector3i::Constant(73));
  EXPECT_EQ(grid.spacing, 1.0 / 64);
  EXPECT_EQ(result.num_evaluations, grid.size.prod());
  EXPECT_EQ(calls, result.num_evaluations);
  for (int k = 0; k < grid.size.z(); ++k)
    for (int j = 0; j < grid.size.y(); ++j)
      for (int i = 0; i < grid.size.x(); ++i) {
        ASSERT_EQ(grid.at(i, j, k), static_cast<float>(Sphere(grid.Point(i, j, k))));
      }
}

// Coarse-to-fine gives the same signs at every grid point as evaluating
// everywhere; points evaluated finely hold the exact value, the others at
// least band_scale half-diagonals of a coarse cell; every coarse cell whose
// centre is within that band is evaluated finely; and marching cubes gives
// the identical mesh at a fraction of the evaluations.
void ExpectCoarseToFineMatches(const PointSdf& f, const char* name, double band_scale) {
  SCOPED_TRACE(name);
  const SdfGridResult full = SampleSdfGrid(Batch(f), kBounds, Options(1));
  for (int c : {2, 4, 8}) {
    SCOPED_TRACE("coarse_factor " + std::to_string(c));
    long calls = 0;
    const SdfGridResult coarse = SampleSdfGrid(Batch(f, &calls), kBounds, Options(c, band_scale));
    const ScalarGrid &a = full.grid, &b = coarse.grid;
    ASSERT_EQ(b.size, a.size);
    ASSERT_EQ(b.origin, a.origin);
    ASSERT_EQ(b.spacing, a.spacing);
    EXPECT_EQ(calls, coarse.num_evaluations);
    // (At coarse factor 8 the band covers nearly the whole grid at this
    // resolution; see RefinesOnlyTheDocumentedBand.)
    if (c <= 4) {
      EXPECT_LT(coarse.num_evaluations, full.num_evaluations);
    }
    const double half_diagonal = 0.5 * std::sqrt(3.0) * c * a.spacing;
    int sign_errors = 0, exact = 0, too_small = 0;
    for (size_t i = 0; i < a.values.size(); ++i) {
      sign_errors += Sign(a.values[i]) != Sign(b.values[i]);
      if (a.values[i] == b.values[i]) {
        ++exact;
      } else {
        too_small += std::abs(b.values[i]) < band_scale * half_diagonal;
      }
    }
    EXPECT_EQ(sign_errors, 0);
    EXPECT_EQ(too_small, 0);
    EXPECT_GT(exact, 0);
    int missed_cells = 0;
    for (int k = 0; k + c < a.size.z(); k += c)
      for (int j = 0; j + c < a.size.y(); j += c)
        for (int i = 0; i + c < a.size.x(); i += c) {
          const Eigen::Vector3d centre = a.Point(i, j, k) + 0.5 * c * a.spacing * Eigen::Vector3d::Ones();
          if (std::abs(f(centre)) >= band_scale * half_diagonal) continue;
          for (int dk = 0; dk <= c; ++dk)
            for (int dj = 0; dj <= c; ++dj)
              for (int di = 0; di <= c; ++di) {
                missed_cells += b.at(i + di, j + dj, k + dk) != a.at(i + di, j + dj, k + dk);
              }
        }
    EXPECT_EQ(missed_cells, 0);
    const TriangleMesh mesh_full = ExtractIsosurface(a), mesh_coarse = ExtractIsosurface(b);
    ASSERT_GT(mesh_full.NumFaces(), 0);
    EXPECT_EQ(mesh_coarse.vertices, mesh_full.vertices);
    EXPECT_EQ(mesh_coarse.faces, mesh_full.faces);
  }
}

TEST(SampleSdfGrid, CoarseToFineMatchesFullForASphere) { ExpectCoarseToFineMatches(Sphere, "sphere", 1.5); }
TEST(SampleSdfGrid, CoarseToFineMatchesFullForABox) { ExpectCoarseToFineMatches(Box, "box", 1.5); }
TEST(SampleSdfGrid, CoarseToFineFindsASphereSmallerThanACoarseCell) {
  ExpectCoarseToFineMatches(TinySphere, "tiny sphere", 1.0);
}
TEST(SampleSdfGrid, BandScaleOneIsExactForATrueDistance) { ExpectCoarseToFineMatches(Box, "box", 1.0); }

// At the default resolution the narrow band pays: a quarter of the
// evaluations for the sphere.
TEST(SampleSdfGrid, CoarseToFineSavesEvaluationsAtTheDefaultResolution) {
  SdfGridOptions options;  // resolution 128, coarse_factor 4
  const SdfGridResult result = SampleSdfGrid(Batch(Sphere), kBounds, options);
  const long all_points = result.grid.size.cast<long>().prod();
  EXPECT_LT(result.num_evaluations, all_points / 2) << result.num_evaluations << " of " << all_points;
}

// sdf_grid.h: fine points are evaluated inside coarse cells with a corner
// whose |SDF| is below band_scale * the cell's half-diagonal (a surface
// point inside a cell is within half a diagonal of its nearest corner).
TEST(SampleSdfGrid, RefinesOnlyTheDocumentedBand) {
  const int c = 4;
  const double band_scale = 1.5;
  const SdfGridResult result = SampleSdfGrid(Batch(Sphere), kBounds, Options(c, band_scale));
  const ScalarGrid& grid = result.grid;
  const double half_diagonal = 0.5 * std::sqrt(3.0) * c * grid.spacing;
  std::vector<char> documented(grid.values.size(), 0);
  for (int k = 0; k + c < grid.size.z(); k += c)
    for (int j = 0; j + c < grid.size.y(); j += c)
      for (int i = 0; i + c < grid.size.x(); i += c) {
        bool near = false;
        for (int corner = 0; corner < 8; ++corner) {
          near = near || std::abs(Sphere(grid.Point(i + c * (corner & 1), j + c * ((corner >> 1) & 1),
                                                    k + c * ((corner >> 2) & 1)))) < band_scale * half_diagonal;
        }
        if (!near) continue;
        for (int dk = 0; dk <= c; ++dk)
          for (int dj = 0; dj <= c; ++dj)
            for (int di = 0; di <= c; ++di) {
              documented[(i + di) + grid.size.x() * ((j + dj) + grid.size.y() * static_cast<size_t>(k + dk))] = 1;
            }
      }
  long num_documented = 0;
  for (char d : documented) num_documented += d;
  const Eigen::Vector3i coarse_size = (grid.size.array() - 1) / c + 1;
  const long num_coarse = coarse_size.cast<long>().prod();
  EXPECT_LE(result.num_evaluations - num_coarse, num_documented);
}

TEST(SampleSdfGrid, MeshOfTheSphereIsWatertight) {
  const SdfGridResult result = SampleSdfGrid(Batch(Sphere), kBounds, Options(4));
  const TriangleMesh mesh = ExtractIsosurface(result.grid);
  EXPECT_TRUE(CheckMesh(mesh, false).Watertight());
}

// Every grid point has the sign of the full evaluation's, and the meshes
// are identical.
void ExpectSameSignsAndMesh(const SdfGridResult& full, const SdfGridResult& pruned) {
  int sign_errors = 0;
  for (size_t i = 0; i < full.grid.values.size(); ++i) {
    sign_errors += Sign(full.grid.values[i]) != Sign(pruned.grid.values[i]);
  }
  EXPECT_EQ(sign_errors, 0);
  const TriangleMesh mesh_full = ExtractIsosurface(full.grid), mesh_pruned = ExtractIsosurface(pruned.grid);
  ASSERT_GT(mesh_full.NumFaces(), 0);
  EXPECT_EQ(mesh_pruned.vertices, mesh_full.vertices);
  EXPECT_EQ(mesh_pruned.faces, mesh_full.faces);
}

// Level-by-level refinement: the same signs and the identical mesh as
// evaluating everywhere, with fewer evaluations than refining at once.
void ExpectHierarchicalMatches(const PointSdf& f, const char* name, double band_scale) {
  SCOPED_TRACE(name);
  const SdfGridResult full = SampleSdfGrid(Batch(f), kBounds, Options(1));
  for (int c : {4, 8}) {
    SCOPED_TRACE("coarse_factor " + std::to_string(c));
    SdfGridOptions options = Options(c, band_scale);
    const SdfGridResult at_once = SampleSdfGrid(Batch(f), kBounds, options);
    options.refinement = SdfGridRefinement::kLevels;
    long calls = 0;
    const SdfGridResult levels = SampleSdfGrid(Batch(f, &calls), kBounds, options);
    EXPECT_EQ(calls, levels.num_evaluations);
    EXPECT_LT(levels.num_evaluations, at_once.num_evaluations);
    ExpectSameSignsAndMesh(full, levels);
  }
}

TEST(SampleSdfGrid, HierarchicalMatchesFullForASphere) { ExpectHierarchicalMatches(Sphere, "sphere", 1.0); }
TEST(SampleSdfGrid, HierarchicalMatchesFullForABox) { ExpectHierarchicalMatches(Box, "box", 1.0); }
TEST(SampleSdfGrid, HierarchicalFindsASphereSmallerThanACoarseCell) {
  ExpectHierarchicalMatches(TinySphere, "tiny sphere", 1.0);
}

// A wall 1.3 fine cells thick (the exact distance to a spherical shell):
// its points are decided on clearance at every level, none at the last
// level next to an edge that crosses it.
TEST(SampleSdfGrid, HierarchicalMatchesFullForAThinShell) {
  ExpectHierarchicalMatches([](const Eigen::Vector3d& p) { return std::abs(Sphere(p) + 0.1) - 0.01; }, "thin shell",
                            1.0);
}
// A field flatter than a distance (|grad| = 0.9) under the mesher's band
// scale 1.1.
TEST(SampleSdfGrid, HierarchicalMatchesFullForAFlatterField) {
  ExpectHierarchicalMatches([](const Eigen::Vector3d& p) { return 0.9 * Box(p); }, "0.9 box", 1.1);
}

// Surface tracking at the last level: the identical mesh (and the same
// signs everywhere) as evaluating every point, with fewer evaluations than
// the full last level.
void ExpectTrackingMatches(const PointSdf& f, const char* name) {
  SCOPED_TRACE(name);
  const SdfGridResult full = SampleSdfGrid(Batch(f), kBounds, Options(1));
  for (int c : {4, 8}) {
    SCOPED_TRACE("coarse_factor " + std::to_string(c));
    SdfGridOptions options = Options(c, 1.1);
    options.refinement = SdfGridRefinement::kLevels;
    options.finest_band_scale = 0.0;
    const SdfGridResult untracked = SampleSdfGrid(Batch(f), kBounds, options);
    options.refinement = SdfGridRefinement::kLevelsTrackingSurface;
    options.finest_band_scale = -1.0;
    long calls = 0;
    const SdfGridResult tracked = SampleSdfGrid(Batch(f, &calls), kBounds, options);
    EXPECT_EQ(calls, tracked.num_evaluations);
    EXPECT_LT(tracked.num_evaluations, untracked.num_evaluations);
    ExpectSameSignsAndMesh(full, tracked);
  }
}

TEST(SampleSdfGrid, TrackingMatchesFullForASphere) { ExpectTrackingMatches(Sphere, "sphere"); }
TEST(SampleSdfGrid, TrackingMatchesFullForABox) { ExpectTrackingMatches(Box, "box"); }
TEST(SampleSdfGrid, TrackingMatchesFullForTwoSeparateShapes) {
  ExpectTrackingMatches([](const Eigen::Vector3d& p) { return std::min(Sphere(p), TinySphere(p)); },
                        "sphere and tiny sphere");
}

// Beyond the trusted distance the guard decides: a thin spherical wall
// whose "distance" is only true near it (1 elsewhere, like a network
// trained on truncated distances) comes out wrong without the guard, where
// no coarse corner is near the wall, and exactly right with one.
TEST(SampleSdfGrid, HierarchicalAsksTheGuardBeyondTheTrustedDistance) {
  const PointSdf liar = [](const Eigen::Vector3d& p) {
    const double d = std::abs(Sphere(p)) - 0.01;
    return std::abs(d) < 0.02 ? d : (d > 0 ? 1.0 : -1.0);
  };
  SdfGridOptions options = Options(8, 1.0);
  options.refinement = SdfGridRefinement::kLevels;
  options.trusted_distance = 0.02;
  const SdfGridResult full = SampleSdfGrid(Batch(liar), kBounds, Options(1));
  const SdfGridResult unguarded = SampleSdfGrid(Batch(liar), kBounds, options);
  options.must_refine = [](const Eigen::AlignedBox3d& box) {
    return std::abs(Sphere(box.center())) < 0.5 * box.diagonal().norm() + 0.02;
  };
  const SdfGridResult guarded = SampleSdfGrid(Batch(liar), kBounds, options);
  const TriangleMesh mesh_full = ExtractIsosurface(full.grid);
  EXPECT_NE(ExtractIsosurface(unguarded.grid).faces, mesh_full.faces);
  EXPECT_EQ(ExtractIsosurface(guarded.grid).faces, mesh_full.faces);
}

}  // namespace
}  // namespace gcasp
