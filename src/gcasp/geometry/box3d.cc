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

// The quad of face `index` (2 * axis + (0: +, 1: -)) of a box.
std::vector<Eigen::Vector3d> FaceQuad(const OrientedBox& box, int index) {
  const int axis = index / 2;
  const double sign = index % 2 == 0 ? 1.0 : -1.0;
  const Eigen::Vector3d n = sign * box.rotation.col(axis);
  const Eigen::Vector3d a = 0.5 * box.extents((axis + 1) % 3) * box.rotation.col((axis + 1) % 3);
  const Eigen::Vector3d b = 0.5 * box.extents((axis + 2) % 3) * box.rotation.col((axis + 2) % 3);
  const Eigen::Vector3d c = box.center + 0.5 * box.extents(axis) * n;
  return {c + a + b, c - a + b, c - a - b, c + a - b};
}

// Sutherland-Hodgman: the part of a convex polygon with normal . p <= offset.
std::vector<Eigen::Vector3d> Clip(const std::vector<Eigen::Vector3d>& polygon, const Plane& plane) {
  std::vector<Eigen::Vector3d> out;
  const size_t n = polygon.size();
  for (size_t i = 0; i < n; ++i) {
    const Eigen::Vector3d& p = polygon[i];
    const Eigen::Vector3d& q = polygon[(i + 1) % n];
    const double dp = plane.normal.dot(p) - plane.offset;
    const double dq = plane.normal.dot(q) - plane.offset;
    if (dp <= 0.0) out.push_back(p);
    if ((dp < 0.0 && dq > 0.0) || (dp > 0.0 && dq < 0.0)) out.push_back(p + (dp / (dp - dq)) * (q - p));
  }
  return out;
}

// Area of a planar polygon with unit normal `normal` (vertices in order).
double PolygonArea(const std::vector<Eigen::Vector3d>& polygon, const Eigen::Vector3d& normal) {
  Eigen::Vector3d sum = Eigen::Vector3d::Zero();
  for (size_t i = 0; i < polygon.size(); ++i) sum += polygon[i].cross(polygon[(i + 1) % polygon.size()]);
  return 0.5 * std::abs(sum.dot(normal));
}

enum class Coplanar { kNone, kSameSide, kOppositeSide };

// Whether two face planes coincide (within rounding), and how.
Coplanar CompareFaces(const Plane& p, const Plane& q, double tolerance) {
  const double cosine = p.normal.dot(q.normal);
  if (cosine > 1.0 - 1e-12 && std::abs(p.offset - q.offset) <= tolerance) return Coplanar::kSameSide;
  if (cosine < -1.0 + 1e-12 && std::abs(p.offset + q.offset) <= tolerance) return Coplanar::kOppositeSide;
  return Coplanar::kNone;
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

Eigen::Matrix<double, 3, 8> OrientedBox::Corners() const { return (rotation * BoxCorners(extents)).colwise() + center; }

double IntersectionVolume(const OrientedBox& a, const OrientedBox& b) {
  if (a.Volume() <= 0.0 || b.Volume() <= 0.0) return 0.0;
  // The intersection is a convex polytope whose boundary consists of a's
  // faces clipped to b and b's faces clipped to a; by the divergence
  // theorem its volume is the sum of area * (offset - normal . reference) / 3
  // over those faces. Faces lying in one plane are decided explicitly rather
  // than by rounding: a face the two boxes share counts once (from a), and
  // faces that meet back to back mean the boxes only touch.
  const double tolerance = 1e-12 * std::max(a.extents.maxCoeff(), b.extents.maxCoeff());
  const std::array<Plane, 6> planes_a = FacePlanes(a);
  const std::array<Plane, 6> planes_b = FacePlanes(b);
  const Eigen::Vector3d reference = a.center;
  double volume = 0.0;
  for (const bool from_a : {true, false}) {
    const OrientedBox& box = from_a ? a : b;
    const std::array<Plane, 6>& own = from_a ? planes_a : planes_b;
    const std::array<Plane, 6>& other = from_a ? planes_b : planes_a;
    for (int f = 0; f < 6; ++f) {
      bool skip = false;
      std::vector<Eigen::Vector3d> polygon = FaceQuad(box, f);
      for (const Plane& plane : other) {
        const Coplanar relation = CompareFaces(own[f], plane, tolerance);
        if (relation == Coplanar::kOppositeSide) return 0.0;
        if (relation == Coplanar::kSameSide) {
          if (!from_a) skip = true;  // counted from a
          continue;                  // the face lies on this plane: not clipped by it
        }
        polygon = Clip(polygon, plane);
        if (polygon.size() < 3) break;
      }
      if (skip || polygon.size() < 3) continue;
      volume += PolygonArea(polygon, own[f].normal) * (own[f].offset - own[f].normal.dot(reference)) / 3.0;
    }
  }
  return std::clamp(volume, 0.0, std::min(a.Volume(), b.Volume()));
}

double IntersectionOverUnion(const OrientedBox& a, const OrientedBox& b) {
  const double intersection = IntersectionVolume(a, b);
  const double union_volume = a.Volume() + b.Volume() - intersection;
  return union_volume > 0.0 ? intersection / union_volume : 0.0;
}

}  // namespace gcasp
