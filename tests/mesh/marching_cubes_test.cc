#include "gcasp/mesh/marching_cubes.h"

#include <cmath>
#include <functional>
#include <numbers>
#include <stdexcept>

#include <gtest/gtest.h>

#include "gcasp/mesh/mesh_check.h"
#include "mesh/mesh_fixtures.h"

namespace gcasp {
namespace {

using testing::BoxSdf;

ScalarGrid SampleGrid(const Eigen::Vector3i& size, const Eigen::Vector3d& origin, double spacing,
                      const std::function<double(const Eigen::Vector3d&)>& field) {
  ScalarGrid grid(size, origin, spacing);
  for (int k = 0; k < size.z(); ++k)
    for (int j = 0; j < size.y(); ++j)
      for (int i = 0; i < size.x(); ++i) grid.at(i, j, k) = static_cast<float>(field(grid.Point(i, j, k)));
  return grid;
}

// A sphere off the grid's symmetry planes.
const Eigen::Vector3d kCenter(0.013, -0.021, 0.007);
constexpr double kRadius = 0.5;
constexpr double kSpacing = 1.2 / 64;

double SphereSdf(const Eigen::Vector3d& p) { return (p - kCenter).norm() - kRadius; }

ScalarGrid SphereGrid() {
  return SampleGrid(Eigen::Vector3i::Constant(65), Eigen::Vector3d::Constant(-0.6), kSpacing, SphereSdf);
}

TEST(ScalarGrid, LayoutIsXFastest) {
  ScalarGrid grid(Eigen::Vector3i(3, 4, 5), Eigen::Vector3d(1.0, 2.0, 3.0), 0.5, 7.0f);
  ASSERT_EQ(grid.values.size(), 60u);
  EXPECT_EQ(grid.values[59], 7.0f);
  grid.at(2, 1, 3) = -1.0f;
  EXPECT_EQ(grid.values[2 + 3 * (1 + 4 * 3)], -1.0f);
  EXPECT_EQ(grid.Point(2, 1, 3), Eigen::Vector3d(2.0, 2.5, 4.5));
}

// Marching cubes puts each vertex at the root of the linear interpolant on
// a grid edge. Along a line, f = |p - c| - R has f'' <= 1/|p - c|, so the
// true field there is within h^2 / (8 (R - h)) of the interpolant's zero:
// that bounds the vertices' distance to the sphere. The field is convex, so
// the chord lies above it and every vertex is inside (f <= 0); the mesh is
// then inside the ball and its volume below the sphere's.
TEST(ExtractIsosurface, SphereIsWatertightAndAccurate) {
  const TriangleMesh mesh = ExtractIsosurface(SphereGrid());
  ASSERT_GT(mesh.NumFaces(), 1000);
  const MeshCheck check = CheckMesh(mesh);
  EXPECT_TRUE(check.Watertight()) << check.Summary();
  EXPECT_EQ(check.num_components, 1);

  const double bound = kSpacing * kSpacing / (8.0 * (kRadius - kSpacing));  // ~9e-5
  // float storage of the grid values (relative 2^-24 of |f| <= h) and of
  // VTK's points (2^-24 of coordinates below 1) add < 1e-7.
  double worst = 0.0, most_outside = -1.0;
  for (int v = 0; v < mesh.NumVertices(); ++v) {
    const double f = SphereSdf(mesh.vertices.col(v));
    worst = std::max(worst, std::abs(f));
    most_outside = std::max(most_outside, f);
  }
  EXPECT_LT(worst, bound + 2e-7);
  EXPECT_LT(most_outside, 2e-7);

  const double volume = 4.0 / 3.0 * std::numbers::pi * std::pow(kRadius, 3);
  const double area = 4.0 * std::numbers::pi * kRadius * kRadius;
  EXPECT_LT(mesh.SignedVolume(), volume);
  // A point of a face is a convex combination of vertices at radius
  // >= R - bound, so |x|^2 >= (R - bound)^2 - e^2 / 3 with e <= h sqrt 3 the
  // longest edge in a cell: the mesh encloses the ball of radius
  // R - bound - h^2 / (2 R) (0.09% of R), so the volume is within 0.27%.
  const double inner = kRadius - bound - kSpacing * kSpacing / (2.0 * kRadius);
  EXPECT_GT(mesh.SignedVolume(), volume * std::pow(inner / kRadius, 3));
  EXPECT_NEAR(mesh.SurfaceArea(), area, 0.01 * area);
  // Outward: each face normal points away from the centre.
  const Eigen::Matrix3Xd normals = mesh.FaceNormals();
  int inward = 0;
  for (int f = 0; f < mesh.NumFaces(); ++f) {
    inward += normals.col(f).dot(mesh.vertices.col(mesh.faces(0, f)) - kCenter) <= 0.0;
  }
  EXPECT_EQ(inward, 0);
}

TEST(ExtractIsosurface, NonZeroIsoValue) {
  // The level set f = 0.05 of the sphere's SDF is the sphere of radius R + 0.05.
  const TriangleMesh mesh = ExtractIsosurface(SphereGrid(), 0.05);
  EXPECT_TRUE(CheckMesh(mesh).Watertight());
  const double radius = kRadius + 0.05;
  const double bound = kSpacing * kSpacing / (8.0 * (radius - kSpacing));
  for (int v = 0; v < mesh.NumVertices(); ++v) {
    ASSERT_LT(std::abs((mesh.vertices.col(v) - kCenter).norm() - radius), bound + 2e-7);
  }
}

TEST(ExtractIsosurface, OrientedTowardsIncreasingValues) {
  // Negated SDF (positive inside): the normals point inwards.
  ScalarGrid grid = SphereGrid();
  for (float& v : grid.values) v = -v;
  const TriangleMesh mesh = ExtractIsosurface(grid);
  const MeshCheck check = CheckMesh(mesh, false);
  EXPECT_TRUE(check.manifold);
  EXPECT_TRUE(check.closed);
  EXPECT_FALSE(check.outward);
  const double volume = 4.0 / 3.0 * std::numbers::pi * std::pow(kRadius, 3);
  EXPECT_NEAR(mesh.SignedVolume(), -volume, 0.01 * volume);
  const TriangleMesh outward = ExtractIsosurface(SphereGrid());
  EXPECT_NEAR(mesh.SignedVolume(), -outward.SignedVolume(), 1e-9);
}

TEST(ExtractIsosurface, PlaneNormalFollowsTheGradient) {
  // f = x + 2y + 3z - 0.31: linear, so marching cubes is exact and every
  // face normal is the unit gradient.
  const Eigen::Vector3d gradient(1.0, 2.0, 3.0);
  const ScalarGrid grid = SampleGrid(Eigen::Vector3i(9, 8, 7), Eigen::Vector3d::Zero(), 0.1,
                                     [&](const Eigen::Vector3d& p) { return gradient.dot(p) - 0.31; });
  const TriangleMesh mesh = ExtractIsosurface(grid);
  ASSERT_GT(mesh.NumFaces(), 0);
  const Eigen::Matrix3Xd normals = mesh.FaceNormals();
  for (int f = 0; f < mesh.NumFaces(); ++f) {
    if (normals.col(f).isZero()) continue;  // tiny slivers may round to zero area
    ASSERT_NEAR(normals.col(f).dot(gradient.normalized()), 1.0, 1e-4) << "face " << f;
  }
  for (int v = 0; v < mesh.NumVertices(); ++v) {
    ASSERT_NEAR(gradient.dot(mesh.vertices.col(v)) - 0.31, 0.0, 1e-6);
  }
  // The plane reaches the border: an open surface.
  const MeshCheck check = CheckMesh(mesh, false);
  EXPECT_TRUE(check.manifold);
  EXPECT_FALSE(check.closed);
  EXPECT_GT(check.num_boundary_edges, 0);
}

TEST(ExtractIsosurface, SurfaceReachingTheBorderIsOpen) {
  // Only the upper half (z >= center) of the sphere's grid.
  const ScalarGrid grid = SampleGrid(Eigen::Vector3i(65, 65, 33),
                                     Eigen::Vector3d(-0.6, -0.6, kCenter.z() + 0.25 * kSpacing), kSpacing, SphereSdf);
  const MeshCheck check = CheckMesh(ExtractIsosurface(grid), false);
  EXPECT_TRUE(check.manifold);
  EXPECT_FALSE(check.closed);
  EXPECT_GT(check.num_boundary_edges, 100);
}

// A box SDF whose faces, edges and corners lie on grid points: many values
// are exactly 0. They are nudged off the iso value (to the outside), so the
// mesh stays a closed manifold: the faces lie ~1e-7 inside the box's, each
// box edge is chamfered (cells along it lose the half-cell prism of volume
// h^3 / 2 beyond the cut) and each corner cell keeps only the tetrahedron
// h^3 / 6 at its inner corner. With E = 4 (2a + 2b + 2c) the edge length,
// the volume is 8abc - (E - 24h) h^2 / 2 - 8 (5/6) h^3.
TEST(ExtractIsosurface, ExactIsoValuesKeepItManifold) {
  const double h = 1.0 / 16;  // binary: grid points and box faces coincide exactly
  const Eigen::Vector3d half(8 * h, 6 * h, 4 * h);
  const ScalarGrid grid = SampleGrid(Eigen::Vector3i(25, 21, 17), Eigen::Vector3d(-12 * h, -10 * h, -8 * h), h,
                                     [&](const Eigen::Vector3d& p) { return BoxSdf(p, half); });
  int exact_zeros = 0;
  for (float v : grid.values) exact_zeros += v == 0.0f;
  // Every grid point on the box's surface: 17 x 13 x 9 in the closed box, 15 x 11 x 7 inside.
  ASSERT_EQ(exact_zeros, 17 * 13 * 9 - 15 * 11 * 7);
  const TriangleMesh mesh = ExtractIsosurface(grid);
  const MeshCheck check = CheckMesh(mesh, /*check_self_intersections=*/false);
  EXPECT_TRUE(check.manifold) << check.Summary();
  EXPECT_TRUE(check.closed) << check.Summary();
  EXPECT_TRUE(check.outward) << check.Summary();
  EXPECT_EQ(check.num_components, 1);
  const double edges = 8.0 * half.sum();
  const double volume = 8.0 * half.prod() - (edges - 24 * h) * h * h / 2 - 8.0 * 5.0 / 6.0 * h * h * h;
  // The nudge (1e-7) moves the faces by ~1e-7: area 2.1 x 1e-7 ~ 2e-7.
  EXPECT_NEAR(mesh.SignedVolume(), volume, 1e-6);
  for (int v = 0; v < mesh.NumVertices(); ++v) {
    ASSERT_LT(std::abs(BoxSdf(mesh.vertices.col(v), half)), 1e-5);
  }
}

TEST(ExtractIsosurface, ExactNonZeroIsoValuesKeepItManifold) {
  // The same with the field shifted by 0.25 and iso = 0.25.
  const double h = 1.0 / 16;
  const Eigen::Vector3d half(8 * h, 6 * h, 4 * h);
  const ScalarGrid grid = SampleGrid(Eigen::Vector3i(25, 21, 17), Eigen::Vector3d(-12 * h, -10 * h, -8 * h), h,
                                     [&](const Eigen::Vector3d& p) { return BoxSdf(p, half) + 0.25; });
  int exact = 0;
  for (float v : grid.values) exact += v == 0.25f;
  ASSERT_EQ(exact, 17 * 13 * 9 - 15 * 11 * 7);
  const MeshCheck check = CheckMesh(ExtractIsosurface(grid, 0.25), false);
  EXPECT_TRUE(check.manifold && check.closed && check.outward) << check.Summary();
}

TEST(ExtractIsosurface, NoCrossingGivesAnEmptyMesh) {
  const ScalarGrid grid(Eigen::Vector3i(4, 4, 4), Eigen::Vector3d::Zero(), 1.0, 1.0f);
  EXPECT_TRUE(ExtractIsosurface(grid).Empty());
}

TEST(ExtractIsosurface, SingleCellTetrahedronCorner) {
  // One cell, only corner (0,0,0) inside at -1, the others +1: one triangle
  // cutting the three edges at their midpoints, facing away from the corner.
  ScalarGrid grid(Eigen::Vector3i(2, 2, 2), Eigen::Vector3d::Zero(), 2.0, 1.0f);
  grid.at(0, 0, 0) = -1.0f;
  const TriangleMesh mesh = ExtractIsosurface(grid);
  ASSERT_EQ(mesh.NumFaces(), 1);
  ASSERT_EQ(mesh.NumVertices(), 3);
  const Eigen::Vector3d n = mesh.FaceNormals().col(0);
  EXPECT_LT((n - Eigen::Vector3d::Ones().normalized()).norm(), 1e-12);
  for (int v = 0; v < 3; ++v) {
    EXPECT_NEAR(mesh.vertices.col(v).sum(), 1.0, 1e-12);  // midpoints of edges of length 2
    EXPECT_NEAR(mesh.vertices.col(v).maxCoeff(), 1.0, 1e-12);
  }
}

TEST(ExtractIsosurface, RejectsTooSmallGrids) {
  const ScalarGrid grid(Eigen::Vector3i(1, 5, 5), Eigen::Vector3d::Zero(), 1.0);
  EXPECT_THROW(ExtractIsosurface(grid), std::invalid_argument);
}

}  // namespace
}  // namespace gcasp
