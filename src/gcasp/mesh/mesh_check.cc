#include "gcasp/mesh/mesh_check.h"

#include <array>
#include <vector>

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Polygon_mesh_processing/connected_components.h>
#include <CGAL/Polygon_mesh_processing/orientation.h>
#include <CGAL/Polygon_mesh_processing/polygon_soup_to_polygon_mesh.h>
#include <CGAL/Polygon_mesh_processing/self_intersections.h>
#include <CGAL/Surface_mesh.h>
#include <CGAL/boost/graph/helpers.h>

namespace gcasp {
namespace {

using Kernel = CGAL::Exact_predicates_inexact_constructions_kernel;
using Point = Kernel::Point_3;
using SurfaceMesh = CGAL::Surface_mesh<Point>;
namespace PMP = CGAL::Polygon_mesh_processing;

}  // namespace

std::string MeshCheck::Summary() const {
  std::string s = manifold ? "manifold" : "non-manifold";
  s += closed ? ", closed" : ", open (" + std::to_string(num_boundary_edges) + " boundary edges)";
  s += outward ? ", outward" : ", not outward";
  s += self_intersecting ? ", self-intersecting" : "";
  s += ", " + std::to_string(num_components) + " component(s)";
  return s;
}

MeshCheck CheckMesh(const TriangleMesh& mesh, bool check_self_intersections) {
  mesh.Check();
  MeshCheck result;
  std::vector<Point> points;
  points.reserve(mesh.NumVertices());
  for (int v = 0; v < mesh.NumVertices(); ++v) {
    points.emplace_back(mesh.vertices(0, v), mesh.vertices(1, v), mesh.vertices(2, v));
  }
  std::vector<std::array<std::size_t, 3>> polygons;
  polygons.reserve(mesh.NumFaces());
  for (int f = 0; f < mesh.NumFaces(); ++f) {
    polygons.push_back({static_cast<std::size_t>(mesh.faces(0, f)), static_cast<std::size_t>(mesh.faces(1, f)),
                        static_cast<std::size_t>(mesh.faces(2, f))});
  }
  result.manifold = PMP::is_polygon_soup_a_polygon_mesh(polygons);
  if (!result.manifold) return result;
  SurfaceMesh surface;
  PMP::polygon_soup_to_polygon_mesh(points, polygons, surface);
  for (auto h : surface.halfedges()) result.num_boundary_edges += surface.is_border(h) ? 1 : 0;
  result.closed = result.num_boundary_edges == 0;
  auto component = surface.add_property_map<SurfaceMesh::Face_index, std::size_t>("f:component").first;
  result.num_components = static_cast<int>(PMP::connected_components(surface, component));
  result.outward = result.closed && mesh.SignedVolume() > 0.0;
  if (check_self_intersections) result.self_intersecting = PMP::does_self_intersect(surface);
  return result;
}

}  // namespace gcasp
