#include "gcasp/mesh/triangle_mesh.h"

#include <array>
#include <cmath>
#include <limits>
#include <random>
#include <stdexcept>
#include <string>

#include <gtest/gtest.h>

#include "mesh/mesh_fixtures.h"

namespace gcasp {
namespace {

using testing::BoxMesh;
using testing::UnitCube;

Sim3d ExampleSim3() {
  return Sim3d(1.7, Eigen::Matrix3d(Eigen::AngleAxisd(0.9, Eigen::Vector3d(1.0, -2.0, 0.5).normalized())),
               Eigen::Vector3d(0.3, -1.2, 4.0));
}

TEST(TriangleMesh, UnitCubeVolumeAreaBoundsNormals) {
  const TriangleMesh cube = UnitCube();
  ASSERT_EQ(cube.NumVertices(), 8);
  ASSERT_EQ(cube.NumFaces(), 12);
  EXPECT_FALSE(cube.Empty());
  EXPECT_NO_THROW(cube.Check());
  // Every term is a small integer combination of 0/1 coordinates: exact.
  EXPECT_EQ(cube.SignedVolume(), 1.0);
  EXPECT_EQ(cube.SurfaceArea(), 6.0);
  EXPECT_EQ(cube.Bounds().min(), Eigen::Vector3d::Zero());
  EXPECT_EQ(cube.Bounds().max(), Eigen::Vector3d::Ones());
  // Outward: each normal is the axis direction of the face's side, pointing
  // away from the centre.
  const Eigen::Matrix3Xd normals = cube.FaceNormals();
  ASSERT_EQ(normals.cols(), 12);
  for (int f = 0; f < 12; ++f) {
    const int axis = f / 4, side = (f / 2) % 2;
    Eigen::Vector3d expected = Eigen::Vector3d::Zero();
    expected(axis) = side ? 1.0 : -1.0;
    EXPECT_EQ(normals.col(f), expected) << "face " << f;
    const Eigen::Vector3d centroid = (cube.vertices.col(cube.faces(0, f)) + cube.vertices.col(cube.faces(1, f)) +
                                      cube.vertices.col(cube.faces(2, f))) /
                                     3.0;
    EXPECT_GT(normals.col(f).dot(centroid - Eigen::Vector3d::Constant(0.5)), 0.0) << "face " << f;
  }
}

TEST(TriangleMesh, BoxVolumeAndAreaAreProductsOfSides) {
  const TriangleMesh box = BoxMesh(Eigen::Vector3d(-1.0, 0.5, 2.0), Eigen::Vector3d(1.0, 1.5, 5.0));
  // Sides 2 x 1 x 3.
  EXPECT_NEAR(box.SignedVolume(), 6.0, 1e-12);
  EXPECT_NEAR(box.SurfaceArea(), 2.0 * (2.0 + 6.0 + 3.0), 1e-12);
}

TEST(TriangleMesh, EmptyMesh) {
  const TriangleMesh empty;
  EXPECT_TRUE(empty.Empty());
  EXPECT_EQ(empty.NumVertices(), 0);
  EXPECT_NO_THROW(empty.Check());
  EXPECT_EQ(empty.SignedVolume(), 0.0);
  EXPECT_EQ(empty.SurfaceArea(), 0.0);
  EXPECT_TRUE(empty.Bounds().isEmpty());
  std::mt19937_64 rng(1);
  EXPECT_THROW(empty.SampleSurface(10, rng), std::invalid_argument);
}

TEST(TriangleMesh, DegenerateFaceHasZeroNormalAndAreaAndCannotBeSampled) {
  TriangleMesh sliver;
  sliver.vertices.resize(3, 3);
  sliver.vertices << 0, 1, 2,  //
      0, 1, 2,                 //
      0, 1, 2;                 // collinear
  sliver.faces.resize(3, 1);
  sliver.faces << 0, 1, 2;
  EXPECT_EQ(sliver.FaceNormals().col(0), Eigen::Vector3d::Zero());
  EXPECT_EQ(sliver.SurfaceArea(), 0.0);
  std::mt19937_64 rng(1);
  EXPECT_THROW(sliver.SampleSurface(10, rng), std::invalid_argument);
}

TEST(TriangleMesh, CheckRejectsBadIndicesNonFiniteVerticesAndColourCounts) {
  TriangleMesh mesh = UnitCube();
  mesh.faces(2, 5) = 8;
  EXPECT_THROW(mesh.Check(), std::invalid_argument);
  mesh.faces(2, 5) = -1;
  EXPECT_THROW(mesh.Check(), std::invalid_argument);

  mesh = UnitCube();
  mesh.vertices(1, 3) = std::numeric_limits<double>::quiet_NaN();
  EXPECT_THROW(mesh.Check(), std::invalid_argument);
  mesh.vertices(1, 3) = std::numeric_limits<double>::infinity();
  EXPECT_THROW(mesh.Check(), std::invalid_argument);

  mesh = UnitCube();
  mesh.vertex_colors.resize(3, 7);
  mesh.vertex_colors.setZero();
  try {
    mesh.Check();
    ADD_FAILURE() << "no exception";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("vertex_colors"), std::string::npos) << e.what();
  }
  mesh.vertex_colors.resize(3, 8);
  mesh.vertex_colors.setZero();
  EXPECT_NO_THROW(mesh.Check());
}

TEST(TriangleMesh, TransformedMapsVerticesAndScalesVolumeAndArea) {
  TriangleMesh cube = UnitCube();
  cube.vertex_colors.resize(3, 8);
  for (int v = 0; v < 8; ++v) cube.vertex_colors.col(v) << 10 * v, 20 * v, 30 * v;
  const Sim3d t = ExampleSim3();
  const TriangleMesh moved = cube.Transformed(t);
  ASSERT_EQ(moved.NumVertices(), 8);
  EXPECT_EQ(moved.faces, cube.faces);
  EXPECT_EQ(moved.vertex_colors, cube.vertex_colors);
  for (int v = 0; v < 8; ++v) {
    const Eigen::Vector3d expected = t.scale * (t.rotation * Eigen::Vector3d(cube.vertices.col(v))) + t.translation;
    EXPECT_LT((moved.vertices.col(v) - expected).norm(), 1e-12);
  }
  EXPECT_NEAR(moved.SignedVolume(), std::pow(t.scale, 3), 1e-12);
  EXPECT_NEAR(moved.SurfaceArea(), 6.0 * t.scale * t.scale, 1e-12);
  // Normals rotate with the mesh (a similarity keeps them unit and outward).
  const Eigen::Matrix3Xd expected_normals = t.RotationMatrix() * cube.FaceNormals();
  EXPECT_LT((moved.FaceNormals() - expected_normals).cwiseAbs().maxCoeff(), 1e-12);
}

TEST(TriangleMesh, FlipOrientationNegatesVolumeAndNormals) {
  const TriangleMesh cube = UnitCube();
  TriangleMesh flipped = cube;
  flipped.FlipOrientation();
  EXPECT_EQ(flipped.SignedVolume(), -1.0);
  EXPECT_EQ(flipped.SurfaceArea(), 6.0);
  EXPECT_EQ(flipped.FaceNormals(), -cube.FaceNormals());
  // The first vertex of each face is kept; the other two swap.
  EXPECT_EQ(flipped.faces.row(0), cube.faces.row(0));
  EXPECT_EQ(flipped.faces.row(1), cube.faces.row(2));
  EXPECT_EQ(flipped.faces.row(2), cube.faces.row(1));
  flipped.FlipOrientation();
  EXPECT_EQ(flipped.faces, cube.faces);
}

TEST(TriangleMesh, AppendOffsetsIndicesAndAddsVolumes) {
  const TriangleMesh a = UnitCube();
  const TriangleMesh b = BoxMesh(Eigen::Vector3d(3, 0, 0), Eigen::Vector3d(5, 2, 2));
  TriangleMesh merged = a;
  merged.Append(b);
  ASSERT_EQ(merged.NumVertices(), 16);
  ASSERT_EQ(merged.NumFaces(), 24);
  EXPECT_NO_THROW(merged.Check());
  EXPECT_EQ(merged.vertices.leftCols(8), a.vertices);
  EXPECT_EQ(merged.vertices.rightCols(8), b.vertices);
  EXPECT_EQ(merged.faces.leftCols(12), a.faces);
  EXPECT_EQ(merged.faces.rightCols(12), (b.faces.array() + 8).matrix());
  EXPECT_NEAR(merged.SignedVolume(), 1.0 + 8.0, 1e-12);
  EXPECT_NEAR(merged.SurfaceArea(), 6.0 + 24.0, 1e-12);
  EXPECT_EQ(merged.vertex_colors.cols(), 0);

  // Appending to an empty mesh gives the other mesh.
  TriangleMesh empty;
  empty.Append(b);
  EXPECT_EQ(empty.vertices, b.vertices);
  EXPECT_EQ(empty.faces, b.faces);
}

TEST(TriangleMesh, AppendKeepsColoursOnlyWhenBothHaveThem) {
  TriangleMesh coloured = UnitCube();
  coloured.vertex_colors.resize(3, 8);
  coloured.vertex_colors.setConstant(200);
  TriangleMesh other = UnitCube();
  other.vertex_colors.resize(3, 8);
  other.vertex_colors.setConstant(7);

  TriangleMesh both = coloured;
  both.Append(other);
  ASSERT_EQ(both.vertex_colors.cols(), 16);
  EXPECT_TRUE((both.vertex_colors.leftCols(8).array() == 200).all());
  EXPECT_TRUE((both.vertex_colors.rightCols(8).array() == 7).all());
  EXPECT_NO_THROW(both.Check());

  TriangleMesh first_only = coloured;
  first_only.Append(UnitCube());
  EXPECT_EQ(first_only.vertex_colors.cols(), 0);
  EXPECT_NO_THROW(first_only.Check());

  TriangleMesh second_only = UnitCube();
  second_only.Append(other);
  EXPECT_EQ(second_only.vertex_colors.cols(), 0);
  EXPECT_NO_THROW(second_only.Check());
}

// Which face of the box [lo, hi] a surface point is on (0..5: -x, +x, -y,
// +y, -z, +z), or -1 if none within `tolerance`.
int BoxFaceOf(const Eigen::Vector3d& p, const Eigen::Vector3d& lo, const Eigen::Vector3d& hi, double tolerance) {
  for (int a = 0; a < 3; ++a) {
    if (std::abs(p(a) - lo(a)) <= tolerance) return 2 * a;
    if (std::abs(p(a) - hi(a)) <= tolerance) return 2 * a + 1;
  }
  return -1;
}

// Points lie on the surface, and are area-uniform: counts per face and per
// quadrant of each face (quadrants cut across the triangles, so this also
// tests uniformity inside each triangle) pass a chi-square test.
TEST(TriangleMesh, SampleSurfaceReportsEachPointsFace) {
  const TriangleMesh box = BoxMesh(Eigen::Vector3d(-0.5, 0.0, 1.0), Eigen::Vector3d(0.5, 2.0, 4.0));
  std::mt19937_64 rng(3), same(3);
  std::vector<int> faces;
  const Eigen::Matrix3Xd points = box.SampleSurface(500, rng, &faces);
  ASSERT_EQ(faces.size(), 500u);
  EXPECT_TRUE(points.isApprox(box.SampleSurface(500, same)));  // same draws with or without faces
  for (int i = 0; i < 500; ++i) {
    const Eigen::Vector3i f = box.faces.col(faces[static_cast<size_t>(i)]);
    const Eigen::Vector3d a = box.vertices.col(f(0)), b = box.vertices.col(f(1)), c = box.vertices.col(f(2));
    const Eigen::Vector3d n = (b - a).cross(c - a);
    // In the face's plane and inside the triangle (barycentric >= 0).
    EXPECT_NEAR(n.normalized().dot(points.col(i) - a), 0.0, 1e-12) << i;
    const Eigen::Vector3d p = points.col(i);
    EXPECT_GE((b - a).cross(p - a).dot(n), -1e-12) << i;
    EXPECT_GE((c - b).cross(p - b).dot(n), -1e-12) << i;
    EXPECT_GE((a - c).cross(p - c).dot(n), -1e-12) << i;
  }
}

TEST(TriangleMesh, SampleSurfaceIsOnTheSurfaceAndAreaUniform) {
  const Eigen::Vector3d lo(-0.5, 0.0, 1.0), hi(0.5, 2.0, 4.0);  // sides 1, 2, 3
  const TriangleMesh box = BoxMesh(lo, hi);
  constexpr int kN = 44000;
  std::mt19937_64 rng(12345);
  const Eigen::Matrix3Xd points = box.SampleSurface(kN, rng);
  ASSERT_EQ(points.cols(), kN);
  // 24 cells: 6 faces x 4 quadrants.
  std::array<int, 24> counts{};
  const double total_area = box.SurfaceArea();
  std::array<double, 24> expected{};
  const Eigen::Vector3d sides = hi - lo;
  for (int face = 0; face < 6; ++face) {
    const int axis = face / 2;
    const double area = sides.prod() / sides(axis);
    for (int q = 0; q < 4; ++q) expected[4 * face + q] = kN * area / total_area / 4.0;
  }
  for (int i = 0; i < kN; ++i) {
    const Eigen::Vector3d p = points.col(i);
    // Inside the box to rounding, and on one of its faces.
    ASSERT_TRUE(((p - lo).array() >= -1e-12).all() && ((hi - p).array() >= -1e-12).all()) << p.transpose();
    const int face = BoxFaceOf(p, lo, hi, 1e-12);
    ASSERT_GE(face, 0) << p.transpose();
    const int axis = face / 2, a1 = (axis + 1) % 3, a2 = (axis + 2) % 3;
    const int q = (p(a1) > 0.5 * (lo(a1) + hi(a1)) ? 1 : 0) + (p(a2) > 0.5 * (lo(a2) + hi(a2)) ? 2 : 0);
    ++counts[4 * face + q];
  }
  double chi2_cells = 0.0;
  std::array<double, 6> face_counts{}, face_expected{};
  for (int c = 0; c < 24; ++c) {
    chi2_cells += std::pow(counts[c] - expected[c], 2) / expected[c];
    face_counts[c / 4] += counts[c];
    face_expected[c / 4] += expected[c];
  }
  double chi2_faces = 0.0;
  for (int f = 0; f < 6; ++f) chi2_faces += std::pow(face_counts[f] - face_expected[f], 2) / face_expected[f];
  // 99.9% quantiles of chi-square with 5 and 23 degrees of freedom (fixed
  // seed, so this is deterministic; a biased sampler, e.g. by face count
  // instead of area, gives values in the thousands).
  EXPECT_LT(chi2_faces, 20.52);
  EXPECT_LT(chi2_cells, 49.73);
}

TEST(TriangleMesh, SampleSurfaceIsDeterministicForASeed) {
  const TriangleMesh cube = UnitCube();
  std::mt19937_64 a(7), b(7);
  EXPECT_EQ(cube.SampleSurface(100, a), cube.SampleSurface(100, b));
}

}  // namespace
}  // namespace gcasp
