#include "gcasp/mesh/mesh_check.h"

#include <string>

#include <gtest/gtest.h>

#include "mesh/mesh_fixtures.h"

namespace gcasp {
namespace {

using testing::BoxMesh;
using testing::IcoSphere;
using testing::UnitCube;

TriangleMesh WithoutFace(const TriangleMesh& mesh, int face) {
  TriangleMesh out = mesh;
  out.faces.resize(3, mesh.NumFaces() - 1);
  out.faces << mesh.faces.leftCols(face), mesh.faces.rightCols(mesh.NumFaces() - face - 1);
  return out;
}

TEST(MeshCheck, UnitCubeIsWatertight) {
  const MeshCheck check = CheckMesh(UnitCube());
  EXPECT_TRUE(check.manifold);
  EXPECT_TRUE(check.closed);
  EXPECT_TRUE(check.outward);
  EXPECT_FALSE(check.self_intersecting);
  EXPECT_EQ(check.num_components, 1);
  EXPECT_EQ(check.num_boundary_edges, 0);
  EXPECT_TRUE(check.Watertight()) << check.Summary();
  EXPECT_EQ(check.Summary(), "manifold, closed, outward, 1 component(s)");
}

TEST(MeshCheck, IcoSphereIsWatertight) {
  const MeshCheck check = CheckMesh(IcoSphere(0.3, 3));
  EXPECT_TRUE(check.Watertight()) << check.Summary();
  EXPECT_EQ(check.num_components, 1);
}

TEST(MeshCheck, RemovingAFaceLeavesThreeBoundaryEdges) {
  const MeshCheck check = CheckMesh(WithoutFace(UnitCube(), 5));
  EXPECT_TRUE(check.manifold);
  EXPECT_FALSE(check.closed);
  EXPECT_EQ(check.num_boundary_edges, 3);
  EXPECT_FALSE(check.outward);  // only defined for closed meshes
  EXPECT_FALSE(check.Watertight());
  EXPECT_EQ(check.num_components, 1);
  EXPECT_NE(check.Summary().find("open (3 boundary edges)"), std::string::npos) << check.Summary();
}

TEST(MeshCheck, RemovingAQuadLeavesFourBoundaryEdges) {
  // Faces 10 and 11 are the +z quad's two triangles.
  const MeshCheck check = CheckMesh(WithoutFace(WithoutFace(UnitCube(), 11), 10));
  EXPECT_TRUE(check.manifold);
  EXPECT_FALSE(check.closed);
  EXPECT_EQ(check.num_boundary_edges, 4);
}

TEST(MeshCheck, DuplicatedFaceIsNonManifold) {
  TriangleMesh mesh = UnitCube();
  mesh.faces.conservativeResize(3, 13);
  mesh.faces.col(12) = mesh.faces.col(3);
  const MeshCheck check = CheckMesh(mesh);
  EXPECT_FALSE(check.manifold);
  EXPECT_FALSE(check.Watertight());
  EXPECT_NE(check.Summary().find("non-manifold"), std::string::npos);
}

TEST(MeshCheck, EdgeSharedByThreeFacesIsNonManifold) {
  // A fin: an extra triangle on the cube edge between vertices 0 and 1.
  TriangleMesh mesh = UnitCube();
  mesh.vertices.conservativeResize(3, 9);
  mesh.vertices.col(8) << 0.5, -1.0, -1.0;
  mesh.faces.conservativeResize(3, 13);
  mesh.faces.col(12) << 0, 1, 8;
  EXPECT_FALSE(CheckMesh(mesh).manifold);
}

TEST(MeshCheck, InconsistentOrientationIsNonManifold) {
  TriangleMesh mesh = UnitCube();
  std::swap(mesh.faces(1, 4), mesh.faces(2, 4));  // one flipped triangle
  EXPECT_FALSE(CheckMesh(mesh).manifold);
}

TEST(MeshCheck, PinchedVertexIsNonManifold) {
  // Two cubes sharing only the corner (1, 1, 1) as one vertex index.
  TriangleMesh a = UnitCube();
  TriangleMesh b = BoxMesh(Eigen::Vector3d::Ones(), Eigen::Vector3d::Constant(2.0));
  TriangleMesh mesh = a;
  mesh.Append(b);
  // b's vertex 0 is (1, 1, 1) = a's vertex 7: point b's faces at a's copy.
  for (int f = 12; f < 24; ++f) {
    for (int k = 0; k < 3; ++k) {
      if (mesh.faces(k, f) == 8) mesh.faces(k, f) = 7;
    }
  }
  EXPECT_FALSE(CheckMesh(mesh).manifold);
}

TEST(MeshCheck, InwardCubeIsNotOutward) {
  TriangleMesh mesh = UnitCube();
  mesh.FlipOrientation();
  const MeshCheck check = CheckMesh(mesh);
  EXPECT_TRUE(check.manifold);
  EXPECT_TRUE(check.closed);
  EXPECT_FALSE(check.outward);
  EXPECT_FALSE(check.Watertight());
  EXPECT_NE(check.Summary().find("not outward"), std::string::npos);
}

TEST(MeshCheck, DisjointCubesAreTwoComponents) {
  TriangleMesh mesh = UnitCube();
  mesh.Append(BoxMesh(Eigen::Vector3d(2, 0, 0), Eigen::Vector3d(3, 1, 1)));
  const MeshCheck check = CheckMesh(mesh);
  EXPECT_TRUE(check.Watertight()) << check.Summary();
  EXPECT_EQ(check.num_components, 2);
}

TEST(MeshCheck, InterpenetratingCubesSelfIntersect) {
  TriangleMesh mesh = UnitCube();
  mesh.Append(BoxMesh(Eigen::Vector3d::Constant(0.5), Eigen::Vector3d::Constant(1.5)));
  const MeshCheck check = CheckMesh(mesh);
  EXPECT_TRUE(check.manifold);
  EXPECT_TRUE(check.closed);
  EXPECT_TRUE(check.outward);
  EXPECT_TRUE(check.self_intersecting);
  EXPECT_FALSE(check.Watertight());
  EXPECT_EQ(check.num_components, 2);
  EXPECT_NE(check.Summary().find("self-intersecting"), std::string::npos);
  // Skipping the check reports no self-intersection.
  EXPECT_FALSE(CheckMesh(mesh, /*check_self_intersections=*/false).self_intersecting);
}

TEST(MeshCheck, NestedCubesDoNotIntersect) {
  TriangleMesh mesh = BoxMesh(Eigen::Vector3d::Constant(-1.0), Eigen::Vector3d::Constant(2.0));
  mesh.Append(UnitCube());
  EXPECT_FALSE(CheckMesh(mesh).self_intersecting);
}

TEST(MeshCheck, InvalidMeshThrows) {
  TriangleMesh mesh = UnitCube();
  mesh.faces(0, 0) = 99;
  EXPECT_THROW(CheckMesh(mesh), std::invalid_argument);
}

}  // namespace
}  // namespace gcasp
