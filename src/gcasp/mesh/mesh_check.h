// Topological and geometric checks of triangle meshes (CGAL).
#pragma once

#include <string>

#include "gcasp/mesh/triangle_mesh.h"

namespace gcasp {

struct MeshCheck {
  // Every edge shared by exactly two faces, no pinched vertices, faces
  // consistently oriented (CGAL: the soup is a valid polygon mesh).
  bool manifold = false;
  // No boundary edges (only meaningful when manifold).
  bool closed = false;
  // Some pair of non-adjacent faces intersect (only checked when asked).
  bool self_intersecting = false;
  // Encloses positive volume with outward normals (closed meshes).
  bool outward = false;
  int num_components = 0;
  int num_boundary_edges = 0;

  // Closed, manifold, outward and free of self-intersections.
  bool Watertight() const { return manifold && closed && outward && !self_intersecting; }
  std::string Summary() const;
};

// Checks `mesh`; self-intersection costs O(F log F) and can be skipped.
MeshCheck CheckMesh(const TriangleMesh& mesh, bool check_self_intersections = true);

}  // namespace gcasp
