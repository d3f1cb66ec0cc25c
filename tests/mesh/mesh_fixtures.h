// Small meshes and fields with known answers, shared by the mesh and
// raycast tests (header-only).
#pragma once

#include <algorithm>
#include <cmath>
#include <map>
#include <utility>

#include <Eigen/Core>
#include <Eigen/Geometry>

#include "gcasp/mesh/triangle_mesh.h"

namespace gcasp::testing {

// The axis-aligned box [lo, hi]: 8 vertices (vertex v has bit a set when
// coordinate a is hi), 12 outward counter-clockwise triangles. Faces come in
// the order -x, +x, -y, +y, -z, +z (two triangles each); each quad is split
// along the diagonal from its (0,0) to its (1,1) corner in the plane of the
// two other axes, (axis+1, axis+2) mod 3.
inline TriangleMesh BoxMesh(const Eigen::Vector3d& lo, const Eigen::Vector3d& hi) {
  TriangleMesh mesh;
  mesh.vertices.resize(3, 8);
  for (int v = 0; v < 8; ++v) {
    for (int a = 0; a < 3; ++a) mesh.vertices(a, v) = (v >> a) & 1 ? hi(a) : lo(a);
  }
  mesh.faces.resize(3, 12);
  int f = 0;
  for (int axis = 0; axis < 3; ++axis) {
    for (int side = 0; side < 2; ++side) {
      const int a1 = (axis + 1) % 3, a2 = (axis + 2) % 3;
      auto corner = [&](int b1, int b2) { return (side << axis) | (b1 << a1) | (b2 << a2); };
      // Counter-clockwise in (a1, a2) is counter-clockwise seen from +axis
      // (e_a1 x e_a2 = e_axis); the low side is reversed.
      int q[4] = {corner(0, 0), corner(1, 0), corner(1, 1), corner(0, 1)};
      if (side == 0) std::swap(q[1], q[3]);
      mesh.faces.col(f++) << q[0], q[1], q[2];
      mesh.faces.col(f++) << q[0], q[2], q[3];
    }
  }
  return mesh;
}

inline TriangleMesh UnitCube() { return BoxMesh(Eigen::Vector3d::Zero(), Eigen::Vector3d::Ones()); }

// An icosahedron subdivided `levels` times (20 * 4^levels faces), vertices
// projected onto the sphere; outward counter-clockwise faces.
inline TriangleMesh IcoSphere(double radius, int levels, const Eigen::Vector3d& center = Eigen::Vector3d::Zero()) {
  const double t = (1.0 + std::sqrt(5.0)) / 2.0;
  std::vector<Eigen::Vector3d> v = {{-1, t, 0},  {1, t, 0},  {-1, -t, 0}, {1, -t, 0}, {0, -1, t},  {0, 1, t},
                                    {0, -1, -t}, {0, 1, -t}, {t, 0, -1},  {t, 0, 1},  {-t, 0, -1}, {-t, 0, 1}};
  for (auto& p : v) p.normalize();
  std::vector<Eigen::Vector3i> f = {{0, 11, 5},  {0, 5, 1},  {0, 1, 7},  {0, 7, 10}, {0, 10, 11}, {1, 5, 9}, {5, 11, 4},
                                    {11, 10, 2}, {10, 7, 6}, {7, 1, 8},  {3, 9, 4},  {3, 4, 2},   {3, 2, 6}, {3, 6, 8},
                                    {3, 8, 9},   {4, 9, 5},  {2, 4, 11}, {6, 2, 10}, {8, 6, 7},   {9, 8, 1}};
  for (int level = 0; level < levels; ++level) {
    std::map<std::pair<int, int>, int> midpoints;
    auto midpoint = [&](int a, int b) {
      const auto key = std::minmax(a, b);
      const auto it = midpoints.find(key);
      if (it != midpoints.end()) return it->second;
      v.push_back((v[a] + v[b]).normalized());
      const int index = static_cast<int>(v.size()) - 1;
      midpoints.emplace(key, index);
      return index;
    };
    std::vector<Eigen::Vector3i> next;
    next.reserve(4 * f.size());
    for (const Eigen::Vector3i& face : f) {
      const int ab = midpoint(face(0), face(1)), bc = midpoint(face(1), face(2)), ca = midpoint(face(2), face(0));
      next.emplace_back(face(0), ab, ca);
      next.emplace_back(face(1), bc, ab);
      next.emplace_back(face(2), ca, bc);
      next.emplace_back(ab, bc, ca);
    }
    f = std::move(next);
  }
  TriangleMesh mesh;
  mesh.vertices.resize(3, static_cast<Eigen::Index>(v.size()));
  for (size_t i = 0; i < v.size(); ++i) mesh.vertices.col(static_cast<Eigen::Index>(i)) = center + radius * v[i];
  mesh.faces.resize(3, static_cast<Eigen::Index>(f.size()));
  for (size_t i = 0; i < f.size(); ++i) {
    Eigen::Vector3i face = f[i];
    const Eigen::Vector3d a = v[face(0)], b = v[face(1)], c = v[face(2)];
    if ((b - a).cross(c - a).dot(a + b + c) < 0.0) std::swap(face(1), face(2));
    mesh.faces.col(static_cast<Eigen::Index>(i)) = face;
  }
  return mesh;
}

// Exact signed distance of the box [-half, half] (negative inside).
inline double BoxSdf(const Eigen::Vector3d& p, const Eigen::Vector3d& half) {
  const Eigen::Vector3d q = p.cwiseAbs() - half;
  return q.cwiseMax(0.0).norm() + std::min(q.maxCoeff(), 0.0);
}

// Whether point p lies in triangle f of `mesh` (to `tolerance`).
inline bool InTriangle(const TriangleMesh& mesh, int f, const Eigen::Vector3d& p, double tolerance) {
  const Eigen::Vector3d a = mesh.vertices.col(mesh.faces(0, f)), b = mesh.vertices.col(mesh.faces(1, f)),
                        c = mesh.vertices.col(mesh.faces(2, f));
  const Eigen::Vector3d n = (b - a).cross(c - a).normalized();
  if (std::abs((p - a).dot(n)) > tolerance) return false;
  const Eigen::Vector3d edges[3] = {b - a, c - b, a - c}, starts[3] = {a, b, c};
  for (int k = 0; k < 3; ++k) {
    if (edges[k].cross(p - starts[k]).dot(n) < -tolerance * edges[k].norm()) return false;
  }
  return true;
}

}  // namespace gcasp::testing
