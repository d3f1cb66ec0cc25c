#include "gcasp/geometry/box3d.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <vector>

#include <Eigen/Geometry>

namespace gcasp {
namespace {

struct Plane {
  Eigen::Vector3d normal;  // outward, unit
  double offset;           // inside: normal . p <= offset
};

std::array<Plane, 6> FacePlanes(const OrientedBox& box) {
  std::array<Plane, 6> planes;
  for (int axis = 0; axis < 3; ++axis) {
    const Eigen::Vector3d n = box.rotation.col(axis);
    const double half = 0.5 * box.extents(axis);
    planes[2 * axis] = {n, n.dot(box.center) + half};
    planes[2 * axis + 1] = {-n, -n.dot(box.center) + half};
  }
  return planes;
}

bool Inside(const std::array<Plane, 6>& planes, const Eigen::Vector3d& p, double eps) {
  for (const Plane& plane : planes) {
    if (plane.normal.dot(p) > plane.offset + eps) return false;
  }
  return true;
}

// The 12 edges of a box as pairs of corner indices (corners differ in one axis).
std::vector<std::pair<int, int>> BoxEdges() {
  std::vector<std::pair<int, int>> edges;
  const Eigen::Matrix<double, 3, 8> c = BoxCorners(Eigen::Vector3d::Ones());
  for (int i = 0; i < 8; ++i) {
    for (int j = i + 1; j < 8; ++j) {
      if ((c.col(i) - c.col(j)).cwiseAbs().sum() == 1.0) edges.emplace_back(i, j);
    }
  }
  return edges;
}

// Adds the crossings of `box`'s edges with `planes` that lie inside `other`.
void AddEdgeCrossings(const Eigen::Matrix<double, 3, 8>& corners,
                      const std::array<Plane, 6>& planes, double eps,
                      std::vector<Eigen::Vector3d>* points) {
  static const std::vector<std::pair<int, int>> kEdges = BoxEdges();
  for (const auto& [i, j] : kEdges) {
    const Eigen::Vector3d p = corners.col(i);
    const Eigen::Vector3d d = corners.col(j) - p;
    for (const Plane& plane : planes) {
      const double denominator = plane.normal.dot(d);
      if (std::abs(denominator) < 1e-15) continue;
      const double t = (plane.offset - plane.normal.dot(p)) / denominator;
      if (t < 0.0 || t > 1.0) continue;
      const Eigen::Vector3d x = p + t * d;
      if (Inside(planes, x, eps)) points->push_back(x);
    }
  }
}

// Area of the convex polygon spanned by `points` (in any order, duplicates
// allowed), all lying in a plane with unit normal `normal`. Reorders points.
double ConvexPolygonArea(const Eigen::Vector3d& normal, std::vector<Eigen::Vector3d>* points) {
  Eigen::Vector3d centroid = Eigen::Vector3d::Zero();
  for (const Eigen::Vector3d& p : *points) centroid += p;
  centroid /= static_cast<double>(points->size());
  const Eigen::Vector3d e1 = normal.unitOrthogonal();
  const Eigen::Vector3d e2 = normal.cross(e1);
  auto angle = [&](const Eigen::Vector3d& p) {
    return std::atan2((p - centroid).dot(e2), (p - centroid).dot(e1));
  };
  std::sort(points->begin(), points->end(),
            [&](const Eigen::Vector3d& p, const Eigen::Vector3d& q) { return angle(p) < angle(q); });
  Eigen::Vector3d area_vector = Eigen::Vector3d::Zero();
  const size_t n = points->size();
  for (size_t i = 0; i < n; ++i) {
    area_vector += ((*points)[i] - centroid).cross((*points)[(i + 1) % n] - centroid);
  }
  return 0.5 * std::abs(area_vector.dot(normal));
}

}  // namespace

Eigen::Matrix<double, 3, 8> BoxCorners(const Eigen::Vector3d& size) {
  Eigen::Matrix<double, 3, 8> corners;
  const Eigen::Vector3d h = 0.5 * size;
  corners << +h.x(), +h.x(), -h.x(), -h.x(), +h.x(), +h.x(), -h.x(), -h.x(),  //
      +h.y(), +h.y(), +h.y(), +h.y(), -h.y(), -h.y(), -h.y(), -h.y(),         //
      +h.z(), -h.z(), +h.z(), -h.z(), +h.z(), -h.z(), +h.z(), -h.z();
  return corners;
}

OrientedBox OrientedBox::FromPose(const Sim3d& world_from_object, const Eigen::Vector3d& size) {
  OrientedBox box;
  box.center = world_from_object.translation;
  box.rotation = world_from_object.RotationMatrix();
  box.extents = world_from_object.scale * size;
  return box;
}

Eigen::Matrix<double, 3, 8> OrientedBox::Corners() const {
  return (rotation * BoxCorners(extents)).colwise() + center;
}

double IntersectionVolume(const OrientedBox& a, const OrientedBox& b) {
  if (a.Volume() <= 0.0 || b.Volume() <= 0.0) return 0.0;
  const double eps = 1e-9 * std::max(a.extents.maxCoeff(), b.extents.maxCoeff());
  const std::array<Plane, 6> planes_a = FacePlanes(a);
  const std::array<Plane, 6> planes_b = FacePlanes(b);
  const Eigen::Matrix<double, 3, 8> corners_a = a.Corners();
  const Eigen::Matrix<double, 3, 8> corners_b = b.Corners();

  // Vertices of the intersection polytope are among: corners of one box
  // inside the other, and crossings of one box's edges with the other's faces.
  std::vector<Eigen::Vector3d> points;
  for (int i = 0; i < 8; ++i) {
    if (Inside(planes_b, corners_a.col(i), eps)) points.push_back(corners_a.col(i));
    if (Inside(planes_a, corners_b.col(i), eps)) points.push_back(corners_b.col(i));
  }
  AddEdgeCrossings(corners_a, planes_b, eps, &points);
  AddEdgeCrossings(corners_b, planes_a, eps, &points);
  if (points.size() < 4) return 0.0;

  Eigen::Vector3d interior = Eigen::Vector3d::Zero();
  for (const Eigen::Vector3d& p : points) interior += p;
  interior /= static_cast<double>(points.size());

  // Every face of the polytope lies in one of the 12 face planes (a plane
  // the two boxes share counts once): sum the pyramids from the interior
  // point over the faces.
  std::vector<Plane> planes(planes_a.begin(), planes_a.end());
  for (const Plane& pb : planes_b) {
    const bool shared = std::any_of(planes_a.begin(), planes_a.end(), [&](const Plane& pa) {
      return (pa.normal - pb.normal).norm() < 1e-12 && std::abs(pa.offset - pb.offset) <= 10 * eps;
    });
    if (!shared) planes.push_back(pb);
  }
  double volume = 0.0;
  std::vector<Eigen::Vector3d> face;
  for (const Plane& plane : planes) {
    face.clear();
    for (const Eigen::Vector3d& p : points) {
      if (std::abs(plane.normal.dot(p) - plane.offset) <= 10 * eps) face.push_back(p);
    }
    if (face.size() < 3) continue;
    const double height = plane.offset - plane.normal.dot(interior);
    volume += ConvexPolygonArea(plane.normal, &face) * std::max(0.0, height) / 3.0;
  }
  return volume;
}

double IntersectionOverUnion(const OrientedBox& a, const OrientedBox& b) {
  const double intersection = IntersectionVolume(a, b);
  const double union_volume = a.Volume() + b.Volume() - intersection;
  return union_volume > 0.0 ? intersection / union_volume : 0.0;
}

}  // namespace gcasp
