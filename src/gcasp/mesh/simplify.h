// Mesh simplification by edge collapse (CGAL's Surface_mesh_simplification,
// Lindstrom-Turk cost and placement), which keeps a closed manifold closed
// and manifold.
#pragma once

#include "gcasp/mesh/triangle_mesh.h"

namespace gcasp {

// Collapses edges until at most `target_faces` faces remain (returns the
// input when it has no more). Throws std::invalid_argument when the mesh is
// not a manifold polygon mesh or target_faces < 4.
TriangleMesh SimplifyMesh(const TriangleMesh& mesh, int target_faces);

}  // namespace gcasp
