// Joint refinement of an estimated object's shape and pose against the
// observed depth: the latent z, rotation, translation and scale that make
// g_f's surface pass through the object's observed points, with no surface
// in front of the observed depth, z kept on the training latents'
// distribution and the pose near the estimate where the points leave them
// free.
//
// Cost (Levenberg-Marquardt over rotation, translation, log scale and z's
// coordinates along the principal directions of the training latents, in
// units of their standard deviations):
//  - data: for each observed point, its signed distance to the surface in
//    metres, scale * g_f(z, object_from_camera * p); Huber-weighted, and
//    truncated at max_distance_m (points that far are background inside an
//    imperfect mask: they cost the same whatever the shape);
//  - free space: samples of the object's NOCS cube, and of the rays of
//    observed points just in front of them, that project onto an
//    observed pixel and lie more than free_space_margin_m in front of its
//    depth must be outside the shape; one inside costs its depth below
//    the surface, scale * -g_f, Huber-weighted like a point. This keeps the
//    shape inside the silhouette and behind the visible surface;
//  - contact, with a support plane (refine/support_plane.h): the surface
//    passes through the plane's point below the object's origin (where an
//    object standing or lying on the plane touches it): scale * g_f there
//    (g_f at the nearest point of the shapes' cube, plus the distance to
//    it, where that point lies outside), weighted support_weight times a
//    point and truncated like one. An object resting on the plane neither
//    floats above its hidden contact nor sinks into the table; one far
//    above it feels no pull;
//  - priors: 0.5 * latent_prior_weight * huber_m^2 * |b|^2, b = z's
//    coordinates in the training latents' Gaussian (mean 0, unit
//    variance); the estimate's pose as a measurement,
//    0.5 * huber_m^2 * (|t - t0|^2 / translation_prior_m^2 +
//    log(s / s0)^2 / log_scale_prior^2). A shape seen from one side may
//    grow on its hidden side (into the table, say) and take the box's
//    centre with it; these keep such moves costly where the points leave
//    them free.
// The shape model is evaluated with its derivatives (ShapeModel::
// SdfWithDerivatives) once per LM step on max_points points and the
// free-space samples inside the shape (g_f alone sorts the others out).
// Symmetric categories keep their free yaw (LM's damping holds the
// unobservable direction). No mesh is needed: decode the mesh of the
// refined z afterwards.
#pragma once

#include <Eigen/Core>
#include <cstdint>
#include <vector>

#include "gcasp/core/frame.h"
#include "gcasp/core/sim3.h"
#include "gcasp/refine/depth_refine.h"
#include "gcasp/refine/support_plane.h"
#include "gcasp/shape/shape_model.h"

namespace gcasp {

// The training latents' Gaussian in principal coordinates:
// z = mean + basis * diag(stddev) * b.
struct LatentPrior {
  LatentCode mean;
  Eigen::MatrixXf basis;   // L x K, orthonormal columns, largest variance first
  Eigen::VectorXf stddev;  // K
};

// The prior of `model` along all its principal directions with variance
// (fewer training shapes than dimensions leave some without).
LatentPrior MakeLatentPrior(const ShapeModel& model);

struct ShapeRefineOptions {
  // Levenberg-Marquardt steps; >= 1.
  int max_iterations = 5;
  // Stop when a step lowers the cost by less than this share of it; >= 0.
  double relative_tolerance = 1e-3;
  // Observed points used, a fixed draw (0: all); >= 0.
  int max_points = 300;
  // Huber threshold of a point's distance, metres; > 0.
  double huber_m = 0.005;
  // Points farther from the surface cost as much as at this distance and
  // pull no more, metres; > huber_m.
  double max_distance_m = 0.03;
  // Free space: samples of the object's NOCS cube (with the ray samples
  // below; none without a frame), their weight each relative to an
  // observed point's (0: off), and the margin in front of the observed
  // depth they may come, metres.
  int free_space_samples = 150;
  double free_space_weight = 1.0;
  double free_space_margin_m = 0.01;
  // Half the side of the cube the free-space samples fill, NOCS units
  // (shapes lie within +-0.5); > 0.
  double free_space_extent = 0.55;
  // More free-space samples on the rays of observed points, between the
  // margin and free_space_ray_depth_m in front of them (where a surface
  // the points do not show would hide them: the cube's samples are too
  // sparse to catch a thin one); >= 0 each.
  int free_space_ray_samples = 150;
  double free_space_ray_depth_m = 0.05;
  // What is refined: z, and rotation, translation and scale. At least one.
  bool refine_latent = true;
  bool refine_pose = true;
  // z moves along this many of the prior's leading directions (0: all).
  int latent_components = 16;
  // Weight of the prior on z's whitened coordinates; >= 0.
  double latent_prior_weight = 3.0;
  // The estimate's translation and log scale as measurements with these
  // standard deviations (metres; 0: no prior); >= 0.
  double translation_prior_m = 0.01;
  double log_scale_prior = 0.05;
  // Weight of the contact with the support plane, relative to an observed
  // point's (0: off; also off without a plane); >= 0.
  double support_weight = 10.0;
  // The contact is used only when the estimate rests on a face of its box:
  // one of its axes within this angle of the plane's normal (a tilted
  // object touches the plane on an edge, not below its origin); in [0, 90].
  double support_max_tilt_deg = 15.0;
  // Seeds the draws of points and free-space samples.
  uint64_t seed = 0;

  // Throws std::invalid_argument naming the field.
  void Check() const;
};

struct ShapeRefineResult {
  LatentCode z;
  Sim3d camera_from_object;
  // As the pose refinement's (hypothesis 0 here: a caller refining from
  // several starts numbers them; the costs include the prior; free-space
  // violations are samples inside the shape).
  DepthRefineSummary summary;
};

// Refines `z` and `camera_from_object` (the NOCS frame of `model`'s shape to
// the camera) against `points_in_camera` (the object's observed points, not
// dust), when `frame` is given its depth (free space), and when
// `support_plane` is given the contact with it. Throws
// std::invalid_argument for bad options or a prior of another latent size;
// with no points the estimate comes back unchanged ("no_points").
ShapeRefineResult RefineShapeToDepth(const ShapeModel& model, const LatentPrior& prior, const LatentCode& z,
                                     const Sim3d& camera_from_object, const Eigen::Matrix3Xd& points_in_camera,
                                     const RgbdFrame* frame, const SupportPlane* support_plane,
                                     const ShapeRefineOptions& options = {});

// One view of an object for RefineShapeToViews: its observed points (not
// dust) in its camera's frame, the frame whose depth gives the view's free
// space (may be null: points alone), and where that camera is.
struct ShapeRefineView {
  Eigen::Matrix3Xd points_in_camera;
  const RgbdFrame* frame = nullptr;
  Sim3d world_from_camera;
};

struct ShapeViewsRefineResult {
  LatentCode z;
  Sim3d world_from_object;
  // As RefineShapeToDepth's; num_points and the free-space violations
  // count all views together.
  DepthRefineSummary summary;
};

// RefineShapeToDepth over several views of one static object: one z and
// one world_from_object against every view's points (max_points each) and
// free space (each view's samples judged against its own depth), and the
// contact with `support_plane_in_world` (a plane in the world's frame: its
// normal_in_camera and offset_m say the world's). The priors hold the pose
// near `world_from_object`. With one view at the world's origin it is
// RefineShapeToDepth, bit for bit. Throws as RefineShapeToDepth does, and
// std::invalid_argument for no views; with no points at all the start
// comes back unchanged ("no_points").
ShapeViewsRefineResult RefineShapeToViews(const ShapeModel& model, const LatentPrior& prior, const LatentCode& z,
                                          const Sim3d& world_from_object, const std::vector<ShapeRefineView>& views,
                                          const SupportPlane* support_plane_in_world,
                                          const ShapeRefineOptions& options = {});

// `plane` (in frame a) in frame b, given b_from_a (rigid).
SupportPlane TransformSupportPlane(const SupportPlane& plane, const Sim3d& b_from_a);

}  // namespace gcasp
