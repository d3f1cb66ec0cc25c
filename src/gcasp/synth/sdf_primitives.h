// Signed-distance building blocks for procedural shapes (metres, y up).
// Distances are exact for the primitives and bounds (never overestimates)
// for their unions, intersections and anisotropic scalings, which is what
// sphere tracing and narrow-band meshing need.
#pragma once

#include <functional>
#include <vector>

#include <Eigen/Core>

namespace gcasp {

using Sdf = std::function<double(const Eigen::Vector3d&)>;

// A closed polygon in the (r, y) half-plane, r >= 0, counter- or clockwise.
using Profile = std::vector<Eigen::Vector2d>;

// Signed distance to a closed 2D polygon (negative inside).
double PolygonDistance(const Profile& polygon, const Eigen::Vector2d& p);
// Unsigned distance to an open 2D polyline.
double PolylineDistance(const std::vector<Eigen::Vector2d>& polyline, const Eigen::Vector2d& p);

// The solid of revolution of `profile` about the y axis. A profile may
// start and end on the axis (r = 0); it is then closed through its mirror. x and z may be
// scaled (radius_scale_x/z, e.g. for oval bottles).
Sdf Revolve(Profile profile, double radius_scale_x = 1.0, double radius_scale_z = 1.0);
// A box of half-extents `half` centred at `centre`, edges rounded by `radius`
// (radius <= min(half)).
Sdf RoundedBox(const Eigen::Vector3d& centre, const Eigen::Vector3d& half, double radius);
// A box rotated by `rotation` (box frame -> model frame) about its centre.
Sdf OrientedRoundedBox(const Eigen::Vector3d& centre, const Eigen::Matrix3d& rotation, const Eigen::Vector3d& half,
                       double radius);
// A capped cylinder along `axis` (unit) from `base` over `length`.
Sdf Cylinder(const Eigen::Vector3d& base, const Eigen::Vector3d& axis, double radius, double length);
// A tube around a polyline lying in the z = 0 plane, with a rounded
// rectangular cross-section: half-width `half_in_plane` within the plane,
// `half_z` along z, corner radius `rounding`.
Sdf PlanarTube(std::vector<Eigen::Vector2d> polyline, double half_in_plane, double half_z, double rounding);

Sdf Union(std::vector<Sdf> parts);
// Polynomial smooth union with blend radius k.
Sdf SmoothUnion(Sdf a, Sdf b, double k);
Sdf Subtract(Sdf a, Sdf b);  // a minus b
Sdf Intersect(Sdf a, Sdf b);

// Samples a smooth curve: `count` + 1 points of f(s) for s in [0, 1].
std::vector<Eigen::Vector2d> SampleCurve(const std::function<Eigen::Vector2d(double)>& f, int count);

}  // namespace gcasp
