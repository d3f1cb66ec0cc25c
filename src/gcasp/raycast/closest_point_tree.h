// Closest points on triangle meshes, with the pseudo-normals that sign the
// distance: the query behind signed-distance samples.
//
// An 8-wide bounding-volume hierarchy over the Morton order of the triangle
// centroids (built in linear time), whose leaves hold eight triangles each
// as structure-of-arrays floats relative to the leaf, so that a query tests
// a leaf branch-free in SIMD (AVX2 where the CPU has it). Every child is
// bounded by an axis-aligned box and an oriented one (the frame of its
// area-weighted normal: thin on a smooth surface, so that the many patches
// beside a query far from the surface are not visited). The search descends
// into the nearest child first (depth first), collecting the triangles
// whose float distance comes within a rounding margin of the best; those
// are then evaluated exactly in double (Ericson's test), so that the answer
// is the exact closest point (ties: the larger triangle) whatever the
// rounding. Why a tree of our own and not Embree's point queries or CGAL's
// AABB tree: measured, docs/method.md "Synthetic data".
#pragma once

#include <limits>
#include <memory>
#include <optional>

#include <Eigen/Core>

#include "gcasp/mesh/triangle_mesh.h"

namespace gcasp {

struct ClosestPoint {
  Eigen::Vector3d point = Eigen::Vector3d::Zero();
  double distance = 0.0;
  // The id given to AddMesh, and the triangle index within that mesh.
  int id = -1;
  int primitive = -1;
  // The angle-weighted pseudo-normal of the closest feature (face, edge or
  // vertex; Bærentzen & Aanæs 2005): for a closed, consistently oriented
  // mesh, (query - point) . pseudo_normal < 0 exactly when the query is inside.
  Eigen::Vector3d pseudo_normal = Eigen::Vector3d::Zero();
};

class ClosestPointTree {
 public:
  ClosestPointTree();
  ~ClosestPointTree();
  ClosestPointTree(const ClosestPointTree&) = delete;
  ClosestPointTree& operator=(const ClosestPointTree&) = delete;

  // Adds a mesh (copied) under `id` (ids need not be unique). Throws
  // std::invalid_argument for a mesh that fails TriangleMesh::Check.
  // Invalidates the built state.
  void AddMesh(const TriangleMesh& mesh, int id);
  // Builds the hierarchy; required before queries (aborts otherwise).
  // Called inside an OpenMP parallel region, the meshes' incidences (for
  // the pseudo-normals) are tasks that another thread of the region may
  // take while this one builds the hierarchy.
  void Build();

  // The closest surface point; nothing when there are no triangles. A known
  // upper bound on the distance prunes the search from the start.
  std::optional<ClosestPoint> Closest(const Eigen::Vector3d& query,
                                      double max_distance = std::numeric_limits<double>::infinity()) const;
  // The closest surface point if it lies within `radius` of the query.
  std::optional<ClosestPoint> ClosestWithin(const Eigen::Vector3d& query, double radius) const;
  // Signed distances of many queries (3xN): the closest point's distance,
  // negative where (query - point) . pseudo_normal < 0 (inside a closed,
  // outward mesh). In parallel (OpenMP), in a space-filling-curve order
  // that keeps the tree in cache. `max_distances`: empty, or one upper bound
  // per query (as Closest). NaN for every query when there are no triangles.
  Eigen::VectorXd SignedDistances(const Eigen::Matrix3Xd& queries, const Eigen::VectorXd& max_distances = {}) const;

  int NumTriangles() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace gcasp
