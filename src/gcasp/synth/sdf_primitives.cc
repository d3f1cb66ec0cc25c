#include "gcasp/synth/sdf_primitives.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace gcasp {

double PolygonDistance(const Profile& v, const Eigen::Vector2d& p) {
  double d = (p - v[0]).squaredNorm();
  double s = 1.0;
  const size_t n = v.size();
  for (size_t i = 0, j = n - 1; i < n; j = i, ++i) {
    const Eigen::Vector2d e = v[j] - v[i];
    const Eigen::Vector2d w = p - v[i];
    const Eigen::Vector2d b = w - e * std::clamp(w.dot(e) / e.dot(e), 0.0, 1.0);
    d = std::min(d, b.squaredNorm());
    const bool c1 = p.y() >= v[i].y(), c2 = p.y()<v[j].y(), c3 = e.x() * w.y()> e.y() * w.x();
    if ((c1 && c2 && c3) || (!c1 && !c2 && !c3)) s = -s;
  }
  return s * std::sqrt(d);
}

double PolylineDistance(const std::vector<Eigen::Vector2d>& v, const Eigen::Vector2d& p) {
  double d = std::numeric_limits<double>::infinity();
  for (size_t i = 0; i + 1 < v.size(); ++i) {
    const Eigen::Vector2d e = v[i + 1] - v[i];
    const Eigen::Vector2d w = p - v[i];
    const double t = std::clamp(w.dot(e) / e.dot(e), 0.0, 1.0);
    d = std::min(d, (w - t * e).squaredNorm());
  }
  return std::sqrt(d);
}

Sdf Revolve(Profile profile, double radius_scale_x, double radius_scale_z) {
  // A profile that starts and ends on the axis would have the axis as one
  // of its edges, and the distance would vanish along it inside the solid:
  // use the whole cross-section (the profile and its mirror image) instead.
  if (profile.size() >= 3 && profile.front().x() == 0.0 && profile.back().x() == 0.0) {
    const size_t n = profile.size();
    for (size_t i = n - 2; i >= 1; --i) profile.push_back({-profile[i].x(), profile[i].y()});
  }
  const double lipschitz_scale = std::min({1.0, radius_scale_x, radius_scale_z});
  return [profile = std::move(profile), radius_scale_x, radius_scale_z, lipschitz_scale](const Eigen::Vector3d& p) {
    const double r = std::hypot(p.x() / radius_scale_x, p.z() / radius_scale_z);
    return lipschitz_scale * PolygonDistance(profile, {r, p.y()});
  };
}

namespace {
double RoundedBoxLocal(const Eigen::Vector3d& p, const Eigen::Vector3d& half, double radius) {
  const Eigen::Vector3d q = p.cwiseAbs() - half + Eigen::Vector3d::Constant(radius);
  return q.cwiseMax(0.0).norm() + std::min(q.maxCoeff(), 0.0) - radius;
}
}  // namespace

Sdf RoundedBox(const Eigen::Vector3d& centre, const Eigen::Vector3d& half, double radius) {
  return [=](const Eigen::Vector3d& p) { return RoundedBoxLocal(p - centre, half, radius); };
}

Sdf OrientedRoundedBox(const Eigen::Vector3d& centre, const Eigen::Matrix3d& rotation, const Eigen::Vector3d& half,
                       double radius) {
  const Eigen::Matrix3d box_from_model = rotation.transpose();
  return [=](const Eigen::Vector3d& p) { return RoundedBoxLocal(box_from_model * (p - centre), half, radius); };
}

Sdf Cylinder(const Eigen::Vector3d& base, const Eigen::Vector3d& axis, double radius, double length) {
  return [=](const Eigen::Vector3d& p) {
    const Eigen::Vector3d w = p - base;
    const double along = w.dot(axis);
    const double across = (w - along * axis).norm();
    const double qx = across - radius;
    const double qy = std::abs(along - 0.5 * length) - 0.5 * length;
    return std::min(std::max(qx, qy), 0.0) + std::hypot(std::max(qx, 0.0), std::max(qy, 0.0));
  };
}

Sdf PlanarTube(std::vector<Eigen::Vector2d> polyline, double half_in_plane, double half_z, double rounding) {
  return [polyline = std::move(polyline), half_in_plane, half_z, rounding](const Eigen::Vector3d& p) {
    const double d = PolylineDistance(polyline, {p.x(), p.y()});
    const double qx = d - half_in_plane + rounding;
    const double qy = std::abs(p.z()) - half_z + rounding;
    return std::hypot(std::max(qx, 0.0), std::max(qy, 0.0)) + std::min(std::max(qx, qy), 0.0) - rounding;
  };
}

Sdf Union(std::vector<Sdf> parts) {
  return [parts = std::move(parts)](const Eigen::Vector3d& p) {
    double d = std::numeric_limits<double>::infinity();
    for (const Sdf& part : parts) d = std::min(d, part(p));
    return d;
  };
}

Sdf SmoothUnion(Sdf a, Sdf b, double k) {
  return [a = std::move(a), b = std::move(b), k](const Eigen::Vector3d& p) {
    const double da = a(p), db = b(p);
    const double h = std::clamp(0.5 + 0.5 * (db - da) / k, 0.0, 1.0);
    return db + (da - db) * h - k * h * (1.0 - h);
  };
}

Sdf Subtract(Sdf a, Sdf b) {
  return [a = std::move(a), b = std::move(b)](const Eigen::Vector3d& p) { return std::max(a(p), -b(p)); };
}

Sdf Intersect(Sdf a, Sdf b) {
  return [a = std::move(a), b = std::move(b)](const Eigen::Vector3d& p) { return std::max(a(p), b(p)); };
}

std::vector<Eigen::Vector2d> SampleCurve(const std::function<Eigen::Vector2d(double)>& f, int count) {
  std::vector<Eigen::Vector2d> points;
  for (int i = 0; i <= count; ++i) points.push_back(f(static_cast<double>(i) / count));
  return points;
}

}  // namespace gcasp
