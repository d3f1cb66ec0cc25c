#include "gcasp/mesh/simplify.h"

#include <array>
#include <stdexcept>
#include <vector>

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Polygon_mesh_processing/polygon_soup_to_polygon_mesh.h>
#include <CGAL/Surface_mesh.h>
#include <CGAL/Surface_mesh_simplification/Policies/Edge_collapse/Count_stop_predicate.h>
#include <CGAL/Surface_mesh_simplification/edge_collapse.h>

namespace gcasp {
namespace {
using Kernel = CGAL::Exact_predicates_inexact_constructions_kernel;
using SurfaceMesh = CGAL::Surface_mesh<Kernel::Point_3>;
namespace PMP = CGAL::Polygon_mesh_processing;
namespace SMS = CGAL::Surface_mesh_simplification;
}  // namespace

TriangleMesh SimplifyMesh(const TriangleMesh& mesh, int target_faces) {
  if (target_faces < 4) throw std::invalid_argument("SimplifyMesh: target_faces must be >= 4");
  mesh.Check();
  if (mesh.NumFaces() <= target_faces) return mesh;
  std::vector<Kernel::Point_3> points;
  points.reserve(mesh.NumVertices());
  for (int v = 0; v < mesh.NumVertices(); ++v)
    points.emplace_back(mesh.vertices(0, v), mesh.vertices(1, v), mesh.vertices(2, v));
  std::vector<std::array<std::size_t, 3>> polygons;
  polygons.reserve(mesh.NumFaces());
  for (int f = 0; f < mesh.NumFaces(); ++f) {
    polygons.push_back({static_cast<std::size_t>(mesh.faces(0, f)), static_cast<std::size_t>(mesh.faces(1, f)),
                        static_cast<std::size_t>(mesh.faces(2, f))});
  }
  if (!PMP::is_polygon_soup_a_polygon_mesh(polygons)) {
    throw std::invalid_argument("SimplifyMesh: the mesh is not a manifold polygon mesh");
  }
  SurfaceMesh surface;
  PMP::polygon_soup_to_polygon_mesh(points, polygons, surface);
  // A closed triangle mesh has 3/2 edges per face.
  SMS::Count_stop_predicate<SurfaceMesh> stop(static_cast<std::size_t>(1.5 * target_faces));
  SMS::edge_collapse(surface, stop);
  surface.collect_garbage();

  TriangleMesh out;
  out.vertices.resize(3, static_cast<Eigen::Index>(surface.number_of_vertices()));
  for (auto v : surface.vertices()) {
    const auto& p = surface.point(v);
    out.vertices.col(static_cast<Eigen::Index>(v.idx())) << p.x(), p.y(), p.z();
  }
  out.faces.resize(3, static_cast<Eigen::Index>(surface.number_of_faces()));
  Eigen::Index f = 0;
  for (auto face : surface.faces()) {
    int k = 0;
    for (auto v : CGAL::vertices_around_face(surface.halfedge(face), surface)) {
      if (k < 3) out.faces(k, f) = static_cast<int>(v.idx());
      ++k;
    }
    ++f;
  }
  return out;
}

}  // namespace gcasp
