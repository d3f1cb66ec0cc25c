#include "gcasp/mesh/simplify.h"

#include <cmath>
#include <numbers>
#include <random>
#include <stdexcept>

#include <gtest/gtest.h>

#include "gcasp/mesh/mesh_check.h"
#include "mesh/mesh_fixtures.h"

namespace gcasp {
namespace {

using testing::IcoSphere;
using testing::UnitCube;

// Distance from the origin to `mesh` along unit direction d (the nearest
// positive hit; Moeller-Trumbore, brute force), or -1.
double RadiusAlong(const TriangleMesh& mesh, const Eigen::Vector3d& d) {
  double best = -1.0;
  for (int f = 0; f < mesh.NumFaces(); ++f) {
    const Eigen::Vector3d a = mesh.vertices.col(mesh.faces(0, f)), b = mesh.vertices.col(mesh.faces(1, f)),
                          c = mesh.vertices.col(mesh.faces(2, f));
    const Eigen::Vector3d e1 = b - a, e2 = c - a, p = d.cross(e2);
    const double det = e1.dot(p);
    if (std::abs(det) < 1e-15) continue;
    const Eigen::Vector3d s = -a;
    const double u = s.dot(p) / det;
    if (u < 0.0 || u > 1.0) continue;
    const Eigen::Vector3d q = s.cross(e1);
    const double v = d.dot(q) / det;
    if (v < 0.0 || u + v > 1.0) continue;
    const double t = e2.dot(q) / det;
    if (t > 0.0 && (best < 0.0 || t < best)) best = t;
  }
  return best;
}

// Largest radial deviation of `mesh` from the sphere of `radius` about the
// origin, both ways: the mesh's vertices and surface samples off the sphere,
// and the sphere's points (along many directions) off the mesh.
double RadialDeviation(const TriangleMesh& mesh, double radius) {
  double worst = 0.0;
  for (int v = 0; v < mesh.NumVertices(); ++v) {
    worst = std::max(worst, std::abs(mesh.vertices.col(v).norm() - radius));
  }
  std::mt19937_64 rng(5);
  const Eigen::Matrix3Xd samples = mesh.SampleSurface(4000, rng);
  for (Eigen::Index i = 0; i < samples.cols(); ++i) {
    worst = std::max(worst, std::abs(samples.col(i).norm() - radius));
  }
  // Fibonacci directions.
  constexpr int kDirections = 400;
  for (int i = 0; i < kDirections; ++i) {
    const double z = 1.0 - (2.0 * i + 1.0) / kDirections;
    const double phi = i * std::numbers::pi * (3.0 - std::sqrt(5.0));
    const Eigen::Vector3d d(std::sqrt(1 - z * z) * std::cos(phi), std::sqrt(1 - z * z) * std::sin(phi), z);
    const double r = RadiusAlong(mesh, d);
    if (r < 0.0) return std::numeric_limits<double>::infinity();  // a hole
    worst = std::max(worst, std::abs(r - radius));
  }
  return worst;
}

TEST(SimplifyMesh, RejectsSmallTargetsAndNonManifoldInput) {
  EXPECT_THROW(SimplifyMesh(UnitCube(), 3), std::invalid_argument);
  TriangleMesh duplicated = IcoSphere(1.0, 2);
  duplicated.faces.conservativeResize(3, duplicated.NumFaces() + 1);
  duplicated.faces.col(duplicated.NumFaces() - 1) = duplicated.faces.col(0);
  EXPECT_THROW(SimplifyMesh(duplicated, 50), std::invalid_argument);
  TriangleMesh bad_index = UnitCube();
  bad_index.faces(0, 0) = 100;
  EXPECT_THROW(SimplifyMesh(bad_index, 4), std::invalid_argument);
}

TEST(SimplifyMesh, SmallEnoughMeshIsReturnedUnchanged) {
  const TriangleMesh sphere = IcoSphere(1.0, 1);  // 80 faces
  for (int target : {80, 1000}) {
    const TriangleMesh out = SimplifyMesh(sphere, target);
    EXPECT_EQ(out.vertices, sphere.vertices);
    EXPECT_EQ(out.faces, sphere.faces);
  }
}

// 5120 -> 500 faces. The input is within 1e-3 of the sphere (sagitta of
// its triangles). Faces of area 4 pi R^2 / 500 have edges e ~ 0.24 R and lie
// up to ~e^2 / (6 R) ~ 0.01 R inside the sphere; edge collapse does not
// spread them evenly, hence the bound 0.03 R.
TEST(SimplifyMesh, SphereStaysClosedManifoldAndClose) {
  constexpr double kRadius = 1.0;
  const TriangleMesh sphere = IcoSphere(kRadius, 4);
  ASSERT_EQ(sphere.NumFaces(), 5120);
  ASSERT_LT(RadialDeviation(sphere, kRadius), 1.5e-3);
  constexpr int kTarget = 500;
  const TriangleMesh out = SimplifyMesh(sphere, kTarget);
  EXPECT_LE(out.NumFaces(), kTarget);
  // Each collapse removes two faces; it stops as soon as it is under target.
  EXPECT_GE(out.NumFaces(), kTarget - 4);
  EXPECT_NO_THROW(out.Check());
  const MeshCheck check = CheckMesh(out);
  EXPECT_TRUE(check.Watertight()) << check.Summary();
  EXPECT_EQ(check.num_components, 1);
  // Genus 0: V - E + F = 2 with E = 3F/2; no unreferenced vertices.
  EXPECT_EQ(out.NumVertices(), out.NumFaces() / 2 + 2);
  EXPECT_LT(RadialDeviation(out, kRadius), 0.03 * kRadius);
  const double volume = 4.0 / 3.0 * std::numbers::pi;
  // Lindstrom-Turk placement preserves volume at each collapse; the loss
  // is mostly the input's own (its chords lie inside the sphere).
  EXPECT_NEAR(out.SignedVolume(), volume, 0.01 * volume);
}

TEST(SimplifyMesh, ManyTargetsStayWatertight) {
  const TriangleMesh sphere = IcoSphere(0.2, 3, Eigen::Vector3d(1.0, 2.0, -0.5));  // 1280 faces
  for (int target : {1000, 300, 100, 40}) {
    const TriangleMesh out = SimplifyMesh(sphere, target);
    EXPECT_LE(out.NumFaces(), target) << target;
    EXPECT_TRUE(CheckMesh(out).Watertight()) << target;
  }
}

TEST(SimplifyMesh, OpenMeshStaysManifoldAndUnderTarget) {
  // A sphere with one face removed: a boundary of three edges.
  TriangleMesh open = IcoSphere(1.0, 3);
  open.faces.conservativeResize(3, open.NumFaces() - 1);
  ASSERT_EQ(CheckMesh(open, false).num_boundary_edges, 3);
  const TriangleMesh out = SimplifyMesh(open, 200);
  EXPECT_LE(out.NumFaces(), 200);
  const MeshCheck check = CheckMesh(out, false);
  EXPECT_TRUE(check.manifold) << check.Summary();
  EXPECT_FALSE(check.closed);
}

}  // namespace
}  // namespace gcasp
