#include "gcasp/synth/shape_families.h"

#include <algorithm>
#include <cmath>
#include <random>
#include <stdexcept>

#include "gcasp/mesh/marching_cubes.h"
#include "gcasp/mesh/sdf_grid.h"
#include "gcasp/mesh/simplify.h"

namespace gcasp {
namespace {

constexpr double kDegreesToRadians = M_PI / 180.0;

// Draws parameters and records them.
class Draw {
 public:
  Draw(uint64_t seed, ProceduralShape* shape) : rng_(seed), shape_(shape) {}
  double Uniform(const char* name, double lo, double hi) {
    const double value = std::uniform_real_distribution<double>(lo, hi)(rng_);
    shape_->parameters.push_back({name, value});
    return value;
  }
  bool Chance(const char* name, double p) {
    const bool value = std::uniform_real_distribution<double>(0.0, 1.0)(rng_) < p;
    shape_->parameters.push_back({name, value ? 1.0 : 0.0});
    return value;
  }
  int Pick(int n) { return std::uniform_int_distribution<int>(0, n - 1)(rng_); }
  void Record(const char* name, double value) { shape_->parameters.push_back({name, value}); }

 private:
  std::mt19937_64 rng_;
  ProceduralShape* shape_;
};

double SmoothStep(double t) {
  t = std::clamp(t, 0.0, 1.0);
  return t * t * (3.0 - 2.0 * t);
}

void Append(Profile* profile, const std::vector<Eigen::Vector2d>& points) {
  for (const Eigen::Vector2d& p : points) {
    if (profile->empty() || (profile->back() - p).norm() > 1e-7) profile->push_back(p);
  }
}

// ---------------------------------------------------------------- bottles
// Caps must fit within the narrow side of oval (shampoo) bottles.
double oval_guess(const std::string& variant) { return variant == "shampoo" ? 0.6 : 1.0; }

void MakeBottle(Draw& d, const std::string& variant, ProceduralShape* s) {
  struct Range {
    double r0, r1, hb0, hb1, hs0, hs1, rn0, rn1, ln0, ln1;
  };
  // Body radius, body height, shoulder height, neck radius, neck length (m).
  Range g;
  if (variant == "wine")
    g = {0.035, 0.043, 0.15, 0.21, 0.04, 0.08, 0.0125, 0.015, 0.07, 0.10};
  else if (variant == "beer")
    g = {0.028, 0.035, 0.10, 0.14, 0.04, 0.07, 0.0115, 0.014, 0.04, 0.07};
  else if (variant == "water")
    g = {0.03, 0.045, 0.13, 0.22, 0.025, 0.06, 0.0125, 0.017, 0.012, 0.03};
  else if (variant == "soda")
    g = {0.04, 0.052, 0.17, 0.26, 0.05, 0.09, 0.012, 0.015, 0.015, 0.03};
  else if (variant == "sauce")
    g = {0.028, 0.042, 0.07, 0.13, 0.015, 0.045, 0.011, 0.019, 0.015, 0.045};
  else
    g = {0.03, 0.05, 0.11, 0.19, 0.008, 0.03, 0.011, 0.016, 0.006, 0.02};  // shampoo
  const double radius = d.Uniform("body_radius_m", g.r0, g.r1);
  const double body_height = d.Uniform("body_height_m", g.hb0, g.hb1);
  const double shoulder = d.Uniform("shoulder_height_m", g.hs0, g.hs1);
  const double neck_radius = std::min(d.Uniform("neck_radius_m", g.rn0, g.rn1), 0.6 * radius);
  const double neck_length = d.Uniform("neck_length_m", g.ln0, g.ln1);
  const double taper = d.Uniform("body_taper", -0.08, 0.08);  // relative radius change bottom->top
  const double waist = variant == "soda" ? d.Uniform("waist_depth", 0.03, 0.1) : 0.0;
  const double bevel = d.Uniform("bottom_bevel_m", 0.002, 0.25 * radius);
  const double shoulder_power = d.Uniform("shoulder_shape", 0.6, 1.8);
  const bool cap = variant != "wine" ? true : d.Chance("has_capsule", 0.5);
  const double cap_radius = std::min(
      neck_radius + d.Uniform("cap_extra_radius_m", 0.0005, variant == "shampoo" || variant == "sauce" ? 0.012 : 0.003),
      0.7 * radius * oval_guess(variant));
  const double cap_height = d.Uniform("cap_height_m", 0.008, variant == "shampoo" || variant == "sauce" ? 0.04 : 0.022);
  const double lip = d.Uniform("lip_m", 0.0008, 0.003);
  const double oval = variant == "shampoo" ? d.Uniform("oval_ratio", 0.45, 0.8) : 1.0;

  Profile p;
  auto body_r = [&](double y) {
    const double t = y / body_height;
    return radius * (1.0 + taper * (t - 0.5)) * (1.0 - waist * std::sin(M_PI * std::clamp((t - 0.3) / 0.4, 0.0, 1.0)));
  };
  p.push_back({0.0, 0.0});
  Append(&p, SampleCurve(
                 [&](double t) {
                   const double a = 0.5 * M_PI * t;
                   return Eigen::Vector2d(body_r(0.0) - bevel + bevel * std::sin(a), bevel - bevel * std::cos(a));
                 },
                 8));
  Append(&p, SampleCurve(
                 [&](double t) {
                   const double y = bevel + t * (body_height - bevel);
                   return Eigen::Vector2d(body_r(y), y);
                 },
                 24));
  const double top_r = body_r(body_height);
  Append(&p, SampleCurve(
                 [&](double t) {
                   // From the body to the neck: a blend whose shape varies from round to conical.
                   const double blend = std::pow(SmoothStep(t), shoulder_power);
                   return Eigen::Vector2d(top_r + (neck_radius - top_r) * blend, body_height + t * shoulder);
                 },
                 24));
  const double neck_top = body_height + shoulder + neck_length;
  if (cap) {
    p.push_back({neck_radius, neck_top - cap_height});
    p.push_back({cap_radius, neck_top - cap_height});
    p.push_back({cap_radius, neck_top - 0.002});
    p.push_back({cap_radius - 0.002, neck_top});
  } else {
    p.push_back({neck_radius, neck_top - 0.004});
    p.push_back({neck_radius + lip, neck_top - 0.003});
    p.push_back({neck_radius + lip, neck_top});
  }
  p.push_back({0.0, neck_top});
  d.Record("height_m", neck_top);
  s->sdf = Revolve(std::move(p), 1.0, oval);
  const double r_max = radius * 1.1 + 0.012;
  s->bounds =
      Eigen::AlignedBox3d(Eigen::Vector3d(-r_max, -0.01, -r_max), Eigen::Vector3d(r_max, neck_top + 0.01, r_max));
}

// ---------------------------------------------------------------- bowls
void MakeBowl(Draw& d, const std::string& variant, ProceduralShape* s) {
  const bool straight = variant == "straight";
  const double radius = d.Uniform("rim_radius_m", 0.05, 0.13);
  const double depth = radius * (variant == "deep" ? d.Uniform("depth_ratio", 0.6, 0.95)
                                 : straight        ? d.Uniform("depth_ratio", 0.25, 0.9)
                                                   : d.Uniform("depth_ratio", 0.3, 0.65));
  // Outer wall: r(u) = R u, y(u) = D u^p; p ~ 1.3 conical, 2 round, 4 flat-bottomed.
  const double power = variant == "conical" ? d.Uniform("wall_power", 1.15, 1.6)
                       : variant == "flat"  ? d.Uniform("wall_power", 3.0, 6.0)
                       : straight           ? 0.0
                                            : d.Uniform("wall_power", 1.7, 3.0);
  const double thickness = d.Uniform("wall_thickness_m", 0.0035, 0.009);
  const double flare = straight ? 0.0 : d.Uniform("rim_flare_m", 0.0, 0.012);
  // Straight (dishes, ramekins, pie plates): a flat bottom and near-vertical
  // walls, the inner surface a superellipse quadrant |r/R|^n + |(D-y)/D|^n = 1
  // (n: corner sharpness) sheared outwards by `lean` towards the rim.
  const double exponent = straight ? d.Uniform("wall_superellipse_exponent", 2.5, 7.0) : 0.0;
  const double lean = straight ? d.Uniform("wall_lean", 0.0, 0.15) : 0.0;
  const bool foot = d.Chance("has_foot_ring", straight ? 0.3 : 0.7);
  const double foot_radius = radius * d.Uniform("foot_radius_ratio", 0.3, 0.55);
  const double foot_height = d.Uniform("foot_height_m", 0.004, 0.012);
  const double foot_width = d.Uniform("foot_width_m", 0.004, 0.01);

  const double inner_radius = (radius - thickness) / (1.0 + lean);
  auto inner_straight = [&](double u) {
    const double a = 0.5 * M_PI * std::clamp(u, 0.0, 1.0);
    const double y = thickness + (depth - thickness) * (1.0 - std::pow(std::cos(a), 2.0 / exponent));
    const double r = inner_radius * std::pow(std::sin(a), 2.0 / exponent);
    return Eigen::Vector2d(r + lean * inner_radius * (y - thickness) / (depth - thickness), y);
  };
  // Unit normal of a profile curve, rotated +90° from its tangent: up/in.
  auto normal_of = [](const auto& curve, double u) {
    const double h = 1e-4;
    const Eigen::Vector2d t = (curve(std::min(1.0, u + h)) - curve(std::max(0.0, u - h))).normalized();
    return Eigen::Vector2d(-t.y(), t.x());
  };
  auto outer = [&](double u) -> Eigen::Vector2d {
    // The wall rises from the centre (u = 0) to the rim (u = 1); flare bends the top outwards.
    if (!straight) return Eigen::Vector2d(radius * u + flare * std::pow(u, 6.0), depth * std::pow(u, power));
    // Offset outwards from the (convex) inner curve, so it never folds over.
    Eigen::Vector2d p = inner_straight(u) - thickness * normal_of(inner_straight, u);
    if (u <= 0.0) p = {0.0, 0.0};
    return p;
  };
  auto normal_in = [&](double u) { return normal_of(outer, u); };
  Profile p;
  p.push_back({0.0, 0.0});
  Append(&p, SampleCurve(outer, straight ? 96 : 64));
  // Rounded rim: a half circle from the outer to the inner surface.
  const Eigen::Vector2d rim = outer(1.0), n_rim = normal_in(1.0);
  const Eigen::Vector2d wall_up = (outer(1.0) - outer(1.0 - 1e-4)).normalized();
  Append(&p,
         SampleCurve(
             [&](double t) {
               const double a = M_PI * t;
               return Eigen::Vector2d(rim + 0.5 * thickness * (n_rim * (1.0 - std::cos(a)) + wall_up * std::sin(a)));
             },
             8));
  Append(&p, SampleCurve(
                 [&](double t) {
                   const double u = 1.0 - t;
                   return straight ? inner_straight(u) : Eigen::Vector2d(outer(u) + thickness * normal_in(u));
                 },
                 straight ? 96 : 64));
  p.back().x() = 0.0;
  Sdf bowl = Revolve(std::move(p));
  if (foot) {
    // Height of the outer wall at the foot radius (bisection; r grows with u).
    double lo = 0.0, hi = 1.0;
    for (int i = 0; i < 50; ++i) (outer(0.5 * (lo + hi)).x() < foot_radius ? lo : hi) = 0.5 * (lo + hi);
    const double y_at_foot = outer(hi).y();
    Profile ring = {{foot_radius - foot_width, -foot_height},
                    {foot_radius, -foot_height},
                    {foot_radius, y_at_foot + thickness * 0.5},
                    {foot_radius - foot_width, y_at_foot + thickness * 0.5}};
    bowl = Union({bowl, Revolve(std::move(ring))});
  }
  const double r_max = radius + flare + 0.02;
  s->sdf = bowl;
  s->bounds = Eigen::AlignedBox3d(Eigen::Vector3d(-r_max, -0.02, -r_max), Eigen::Vector3d(r_max, depth + 0.02, r_max));
}

// ---------------------------------------------------------------- cans
void MakeCan(Draw& d, const std::string& variant, ProceduralShape* s) {
  const double radius = d.Uniform("radius_m", 0.026, 0.05);
  const double ratio = variant == "short"  ? d.Uniform("height_to_diameter", 0.45, 1.0)
                       : variant == "tall" ? d.Uniform("height_to_diameter", 1.9, 3.2)
                                           : d.Uniform("height_to_diameter", 1.0, 1.9);
  const double height = 2.0 * radius * ratio;
  const double rim = d.Uniform("rim_height_m", 0.002, 0.006);
  const double rim_out = d.Uniform("rim_bulge_m", 0.0, 0.0015);
  const bool tapered = d.Chance("tapered_top", variant == "tall" ? 0.7 : 0.35);
  const double taper = tapered ? d.Uniform("top_taper_ratio", 0.05, 0.14) : 0.0;
  const double taper_height = tapered ? d.Uniform("taper_height_m", 0.006, 0.02) : 0.0;
  const double bottom_taper = d.Uniform("bottom_taper_m", 0.001, 0.006);
  const double top_radius = radius * (1.0 - taper);
  Profile p;
  p.push_back({0.0, 0.0});
  p.push_back({radius - bottom_taper, 0.0});
  p.push_back({radius, bottom_taper * 1.5});
  p.push_back({radius, height - rim - taper_height});
  Append(&p, SampleCurve(
                 [&](double t) {
                   return Eigen::Vector2d(radius + (top_radius - radius) * SmoothStep(t),
                                          height - rim - taper_height + t * taper_height);
                 },
                 10));
  p.push_back({top_radius + rim_out, height - 0.6 * rim});
  p.push_back({top_radius + rim_out, height});
  p.push_back({top_radius - 0.002, height});
  p.push_back({top_radius - 0.003, height - 0.5 * rim});
  p.push_back({0.0, height - 0.5 * rim});
  d.Record("height_m", height);
  s->sdf = Revolve(std::move(p));
  s->bounds = Eigen::AlignedBox3d(Eigen::Vector3d(-radius - 0.01, -0.01, -radius - 0.01),
                                  Eigen::Vector3d(radius + 0.01, height + 0.01, radius + 0.01));
}

// ---------------------------------------------------------------- mugs
void MakeMug(Draw& d, const std::string& variant, ProceduralShape* s) {
  const double radius = d.Uniform("radius_m", 0.032, 0.052);
  const double height = d.Uniform("height_m", 0.065, 0.125);
  const double wall = d.Uniform("wall_thickness_m", 0.003, 0.008);
  const double bottom = d.Uniform("bottom_thickness_m", 0.005, 0.012);
  const double taper = variant == "tapered" ? d.Uniform("taper", 0.05, 0.45) : 0.0;  // top wider
  const double bulge = variant == "barrel" ? d.Uniform("bulge", 0.06, 0.16) : 0.0;
  auto outer_r = [&](double y) {
    const double t = y / height;
    return radius * (1.0 - taper * (0.5 - t)) * (1.0 + bulge * std::sin(M_PI * t)) / (1.0 + 0.5 * bulge);
  };
  Profile p;
  p.push_back({0.0, 0.0});
  Append(&p, SampleCurve([&](double t) { return Eigen::Vector2d(outer_r(t * height), t * height); }, 32));
  Append(&p, SampleCurve(
                 [&](double t) {  // rounded rim
                   const double a = M_PI * t;
                   return Eigen::Vector2d(outer_r(height) - 0.5 * wall * (1.0 - std::cos(a)),
                                          height + 0.5 * wall * std::sin(a));
                 },
                 6));
  Append(&p, SampleCurve(
                 [&](double t) {
                   const double y = height - t * (height - bottom);
                   return Eigen::Vector2d(outer_r(y) - wall, y);
                 },
                 32));
  p.push_back({0.0, bottom});
  Sdf body = Revolve(std::move(p));
  Profile cavity_profile = {{0.0, bottom}};
  Append(&cavity_profile, SampleCurve(
                              [&](double t) {
                                const double y = bottom + t * (height + 0.05 - bottom);
                                return Eigen::Vector2d(outer_r(std::min(y, height)) - wall, y);
                              },
                              32));
  cavity_profile.push_back({0.0, height + 0.05});
  Sdf cavity = Revolve(std::move(cavity_profile));

  // The handle: a planar tube in the xy plane on the +x side.
  const int kind = d.Pick(3);  // 0 round, 1 square, 2 D
  d.Record("handle_kind", kind);
  const double span = height * d.Uniform("handle_span_ratio", 0.45, 0.8);
  const double centre_y = height * d.Uniform("handle_centre_ratio", 0.4, 0.65);
  const double reach = d.Uniform("handle_reach_m", 0.018, 0.06);
  const double half_width = d.Uniform("handle_half_thickness_m", 0.0035, 0.007);
  const double half_z = d.Uniform("handle_half_depth_m", 0.004, 0.011);
  const double y_top = std::min(centre_y + 0.5 * span, height - half_width - 0.003);
  const double y_bot = std::max(centre_y - 0.5 * span, bottom + half_width);
  const double x_top = outer_r(y_top) - 0.5 * wall, x_bot = outer_r(y_bot) - 0.5 * wall;
  std::vector<Eigen::Vector2d> path;
  if (kind == 0) {
    // A C-shaped arc through the two attachment points and the reach.
    path = SampleCurve(
        [&](double t) {
          const double a = M_PI * (0.5 - t);
          const double x0 = 0.5 * (x_top + x_bot);
          return Eigen::Vector2d(x0 + (reach + 0.5 * wall) * std::cos(a) * 1.0,
                                 0.5 * (y_top + y_bot) + 0.5 * (y_top - y_bot) * std::sin(a));
        },
        24);
    path.front() = {x_top, y_top};
    path.back() = {x_bot, y_bot};
  } else {
    const double corner = kind == 1 ? d.Uniform("handle_corner_m", 0.002, 0.008) : 0.5 * (y_top - y_bot);
    const double x_out = std::max(x_top, x_bot) + reach;
    // Out, down (rounded corners; D: one big round bottom), back in.
    path.push_back({x_top, y_top});
    Append(&path, SampleCurve(
                      [&](double t) {
                        const double a = 0.5 * M_PI * t;
                        return Eigen::Vector2d(x_out - corner + corner * std::sin(a),
                                               y_top - corner + corner * std::cos(a));
                      },
                      8));
    Append(&path, SampleCurve(
                      [&](double t) {
                        const double a = 0.5 * M_PI * t;
                        const double r = kind == 2 ? std::min(corner, 0.6 * reach) : corner;
                        return Eigen::Vector2d(x_out - r + r * std::cos(a), y_bot + r - r * std::sin(a));
                      },
                      8));
    path.push_back({x_bot, y_bot});
  }
  Sdf handle = Subtract(PlanarTube(path, half_width, half_z, std::min(half_width, half_z) * 0.8), cavity);
  s->sdf = Union({body, handle});
  const double r_max = radius * 1.3 + 0.01;
  s->bounds = Eigen::AlignedBox3d(Eigen::Vector3d(-r_max, -0.01, -r_max),
                                  Eigen::Vector3d(r_max + reach + 0.03, height + 0.015, r_max));
}

// ---------------------------------------------------------------- laptops
void MakeLaptop(Draw& d, const std::string& variant, ProceduralShape* s) {
  const double width = d.Uniform("width_m", variant == "compact" ? 0.25 : 0.3, variant == "compact" ? 0.31 : 0.4);
  const double depth = width * d.Uniform("depth_ratio", 0.6, 0.74);
  const double base_thickness = d.Uniform("base_thickness_m", 0.01, 0.026);
  const double screen_thickness = d.Uniform("screen_thickness_m", 0.005, 0.011);
  const double screen_height = depth * d.Uniform("screen_to_depth", 0.88, 1.0);
  const double angle = d.Uniform("opening_angle_deg", 70.0, 150.0) * kDegreesToRadians;
  const double rounding = d.Uniform("corner_radius_m", 0.002, 0.012);
  const double recess = d.Uniform("keyboard_recess_m", 0.0, 0.0015);
  // Base: x in [-depth/2, depth/2], y in [0, base_thickness], z across the width.
  Sdf base = RoundedBox(Eigen::Vector3d(0.0, 0.5 * base_thickness, 0.0),
                        Eigen::Vector3d(0.5 * depth, 0.5 * base_thickness, 0.5 * width),
                        std::min(rounding, 0.49 * base_thickness));
  if (recess > 0.0002) {
    base = Subtract(base, RoundedBox(Eigen::Vector3d(0.08 * depth, base_thickness, 0.0),
                                     Eigen::Vector3d(0.22 * depth, recess, 0.42 * width), 0.0));
  }
  // Screen: rotated about the hinge line (x = -depth/2, y = base_thickness, along z).
  const Eigen::Vector3d hinge(-0.5 * depth, base_thickness, 0.0);
  const Eigen::Vector3d up(std::cos(angle), std::sin(angle), 0.0);     // along the screen
  const Eigen::Vector3d back(-std::sin(angle), std::cos(angle), 0.0);  // towards the lid's outside
  Eigen::Matrix3d rotation;                                            // box frame (thickness, height, width) -> model
  rotation << -back, up, Eigen::Vector3d::UnitZ();
  const Eigen::Vector3d centre = hinge + 0.5 * screen_height * up + 0.5 * screen_thickness * back;
  Sdf screen =
      OrientedRoundedBox(centre, rotation, Eigen::Vector3d(0.5 * screen_thickness, 0.5 * screen_height, 0.5 * width),
                         std::min(rounding, 0.49 * screen_thickness));
  s->sdf = SmoothUnion(base, screen, 0.003);
  const double r = depth + screen_height + 0.05;
  s->bounds =
      Eigen::AlignedBox3d(Eigen::Vector3d(-r, -r, -0.5 * width - 0.02), Eigen::Vector3d(r, r, 0.5 * width + 0.02));
}

// ---------------------------------------------------------------- cameras
void MakeCamera(Draw& d, const std::string& variant, ProceduralShape* s) {
  const bool dslr = variant == "dslr";
  const double width = d.Uniform("body_width_m", dslr ? 0.12 : 0.085, dslr ? 0.15 : 0.12);
  const double height = d.Uniform("body_height_m", dslr ? 0.075 : 0.05, dslr ? 0.1 : 0.08);
  const double depth = d.Uniform("body_depth_m", dslr ? 0.05 : 0.02, dslr ? 0.075 : 0.05);
  const double rounding = d.Uniform("corner_radius_m", 0.003, std::min(0.012, 0.45 * depth));
  // A DSLR body without its lens keeps only the mount ring.
  const bool body_only = dslr && d.Chance("body_only", 0.2);
  const double lens_radius = body_only ? d.Uniform("lens_radius_m", 0.022, 0.03)
                                       : d.Uniform("lens_radius_m", dslr ? 0.027 : 0.012, dslr ? 0.042 : 0.024);
  const double lens_length = body_only ? d.Uniform("lens_length_m", 0.004, 0.012)
                                       : d.Uniform("lens_length_m", dslr ? 0.035 : 0.002, dslr ? 0.13 : 0.03);
  const double lens_offset_z = d.Uniform("lens_offset_z_m", -0.2 * width, dslr ? 0.0 : 0.2 * width);
  const double lens_y = height * d.Uniform("lens_height_ratio", dslr ? 0.38 : 0.4, dslr ? 0.5 : 0.6);
  const double grip_depth = d.Uniform("grip_depth_m", dslr ? 0.015 : 0.003, dslr ? 0.035 : 0.01);
  const double grip_width = d.Uniform("grip_width_m", 0.02, 0.04);
  std::vector<Sdf> parts;
  parts.push_back(RoundedBox(Eigen::Vector3d(0.0, 0.5 * height, 0.0),
                             Eigen::Vector3d(0.5 * depth, 0.5 * height, 0.5 * width), rounding));
  // Grip on the +z side, protruding forwards (+x).
  parts.push_back(RoundedBox(
      Eigen::Vector3d(0.5 * depth + 0.5 * grip_depth - rounding, 0.47 * height, 0.5 * width - 0.5 * grip_width),
      Eigen::Vector3d(0.5 * grip_depth + rounding, 0.46 * height, 0.5 * grip_width),
      std::min(0.5 * grip_width, 0.5 * grip_depth + rounding) * 0.9));
  if (dslr) {
    const double hump_height = d.Uniform("viewfinder_height_m", 0.012, 0.028);
    const double hump_width = d.Uniform("viewfinder_width_m", 0.035, 0.06);
    parts.push_back(RoundedBox(Eigen::Vector3d(-0.05 * depth, height + 0.5 * hump_height - 0.004, lens_offset_z),
                               Eigen::Vector3d(0.4 * depth, 0.5 * hump_height + 0.004, 0.5 * hump_width), 0.004));
  } else {
    d.Record("viewfinder_height_m", 0.0);
    d.Record("viewfinder_width_m", 0.0);
  }
  // Lens: segments of varying radius along +x.
  const int segments = body_only ? 1 : dslr ? 2 + d.Pick(2) : 1 + d.Pick(2);
  d.Record("lens_segments", segments);
  double x = 0.5 * depth - 0.002;
  for (int k = 0; k < segments; ++k) {
    const double length = lens_length / segments;
    // Rings of slightly varying radius; the front one is the widest.
    const double r = lens_radius * (k == segments - 1 ? 1.0 : d.Uniform("lens_ring_radius_ratio", 0.82, 1.0));
    parts.push_back(Cylinder(Eigen::Vector3d(x, lens_y, lens_offset_z), Eigen::Vector3d::UnitX(), r, length + 0.001));
    x += length;
  }
  s->sdf = Union(std::move(parts));
  const double r = 0.5 * depth + lens_length + grip_depth + 0.03;
  s->bounds = Eigen::AlignedBox3d(Eigen::Vector3d(-r, -0.02, -0.5 * width - 0.02),
                                  Eigen::Vector3d(r, height + 0.05, 0.5 * width + 0.02));
}

}  // namespace

std::vector<std::string> ShapeVariants(Category category) {
  switch (category) {
    case Category::kBottle:
      return {"wine", "beer", "water", "soda", "sauce", "shampoo"};
    case Category::kBowl:
      return {"round", "conical", "flat", "deep", "straight"};
    case Category::kCamera:
      return {"dslr", "compact"};
    case Category::kCan:
      return {"short", "regular", "tall"};
    case Category::kLaptop:
      return {"regular", "compact"};
    case Category::kMug:
      return {"straight", "tapered", "barrel"};
  }
  return {};
}

ProceduralShape GenerateShape(Category category, uint64_t seed, const std::string& variant_name) {
  ProceduralShape shape;
  shape.category = category;
  shape.seed = seed;
  const std::vector<std::string> variants = ShapeVariants(category);
  // Mix the category into the stream so equal seeds differ across categories.
  Draw draw(seed * 0x9E3779B97F4A7C15ull + static_cast<uint64_t>(Id(category)), &shape);
  if (variant_name.empty()) {
    shape.variant = variants[draw.Pick(static_cast<int>(variants.size()))];
  } else {
    if (std::find(variants.begin(), variants.end(), variant_name) == variants.end()) {
      throw std::invalid_argument("unknown " + std::string(Name(category)) + " variant '" + variant_name + "'");
    }
    shape.variant = variant_name;
  }
  switch (category) {
    case Category::kBottle:
      MakeBottle(draw, shape.variant, &shape);
      break;
    case Category::kBowl:
      MakeBowl(draw, shape.variant, &shape);
      break;
    case Category::kCamera:
      MakeCamera(draw, shape.variant, &shape);
      break;
    case Category::kCan:
      MakeCan(draw, shape.variant, &shape);
      break;
    case Category::kLaptop:
      MakeLaptop(draw, shape.variant, &shape);
      break;
    case Category::kMug:
      MakeMug(draw, shape.variant, &shape);
      break;
  }
  return shape;
}

void ShapeMeshOptions::Check() const {
  if (resolution < 32) throw std::invalid_argument("ShapeMeshOptions.resolution must be >= 32");
}

CanonicalShape MeshShape(const ProceduralShape& shape, const ShapeMeshOptions& options) {
  options.Check();
  const Sdf& sdf = shape.sdf;
  const BatchSdf batch = [&sdf](const Eigen::Matrix3Xd& points, Eigen::VectorXd* distances) {
    distances->resize(points.cols());
#pragma omp parallel for schedule(static)
    for (Eigen::Index i = 0; i < points.cols(); ++i) (*distances)(i) = sdf(points.col(i));
  };
  // Pass 1: a coarse grid over the family's generous bounds finds the
  // solid's actual extent. Pass 2 meshes that extent at full resolution.
  SdfGridOptions coarse_options;
  coarse_options.resolution = 64;
  coarse_options.coarse_factor = 1;
  const SdfGridResult coarse = SampleSdfGrid(batch, shape.bounds, coarse_options);
  Eigen::AlignedBox3d solid;
  for (int k = 0; k < coarse.grid.size.z(); ++k)
    for (int j = 0; j < coarse.grid.size.y(); ++j)
      for (int i = 0; i < coarse.grid.size.x(); ++i) {
        if (coarse.grid.at(i, j, k) < coarse.grid.spacing) solid.extend(coarse.grid.Point(i, j, k));
      }
  if (solid.isEmpty()) throw std::runtime_error("MeshShape: the " + std::string(Name(shape.category)) + " is empty");
  solid.min() -= Eigen::Vector3d::Constant(coarse.grid.spacing);
  solid.max() += Eigen::Vector3d::Constant(coarse.grid.spacing);
  SdfGridOptions grid_options;
  grid_options.resolution = options.resolution;
  grid_options.coarse_factor = 4;
  grid_options.band_scale = 1.5;
  const SdfGridResult grid = SampleSdfGrid(batch, solid, grid_options);
  TriangleMesh mesh = ExtractIsosurface(grid.grid, 0.0);
  if (mesh.Empty()) throw std::runtime_error("MeshShape: the " + std::string(Name(shape.category)) + " is empty");
  if (options.max_faces > 0) mesh = SimplifyMesh(mesh, options.max_faces);
  CanonicalShape out;
  out.normalization = ComputeNocsNormalization(mesh.vertices);
  out.mesh = mesh.Transformed(out.normalization.nocs_from_model());
  const Sim3d model_from_nocs = out.normalization.nocs_from_model().Inverse();
  const double diagonal = out.normalization.box_diagonal;
  out.sdf_nocs = [sdf, model_from_nocs, diagonal](const Eigen::Vector3d& p) {
    return sdf(model_from_nocs * p) / diagonal;
  };
  return out;
}

}  // namespace gcasp
