// Refinement of an estimated object against the observed depth: the pose
// and scale that make the decoded shape explain the object's points, with
// no surface in front of the observed depth.
//
// Cost (Levenberg-Marquardt over rotation, translation and log scale, the
// shape's mesh fixed): for each observed point the point-to-plane distance
// to the posed mesh (closest point and pseudo-normal, raycast/), Huber-
// weighted and truncated at max_distance_m (points that far are background
// inside an imperfect mask or flying pixels: they cost the same whatever the
// pose, so hypotheses stay comparable); plus, with the frame's depth, the
// free-space term: surface samples of the posed mesh that project onto an
// observed pixel and lie more than free_space_margin_m in front of its depth
// are pulled back (the observed depth is the first surface along the ray).
// Objects without a symmetry axis (camera, laptop, mug) are also refined from
// the estimate turned by 90°, 180° and 270° about the object's y (the
// network's front/back confusions); the lowest final cost wins.
#pragma once

#include <Eigen/Core>
#include <cstdint>
#include <limits>
#include <string>

#include "gcasp/core/category.h"
#include "gcasp/core/frame.h"
#include "gcasp/core/sim3.h"
#include "gcasp/mesh/triangle_mesh.h"

namespace gcasp {

struct DepthRefineOptions {
  // Levenberg-Marquardt steps per hypothesis; >= 1.
  int max_iterations = 10;
  // Stop when a step lowers the cost by less than this share of it; >= 0.
  double relative_tolerance = 1e-3;
  // Observed points used, a fixed draw (0: all); >= 0.
  int max_points = 500;
  // Huber threshold of a point's distance, metres; > 0.
  double huber_m = 0.005;
  // Points farther from the posed surface cost as much as at this distance
  // and pull no more, metres; > huber_m.
  double max_distance_m = 0.03;
  // Free space: surface samples of the mesh, their weight each relative to
  // an observed point's (0: off; also off without a frame), and the margin
  // in front of the observed depth they may come, metres.
  int free_space_samples = 300;
  double free_space_weight = 1.0;
  double free_space_margin_m = 0.01;
  // Which of rotation and scale are refined besides the translation.
  bool refine_rotation = true;
  bool refine_scale = true;
  // Also start from the turns about y of objects without a symmetry axis.
  bool try_turns = true;
  // A turned hypothesis replaces the estimate only when its cost is below
  // this share of the estimate's refined cost; in (0, 1].
  double turn_cost_ratio = 0.8;
  // Seeds the draws of points and surface samples.
  uint64_t seed = 0;

  // Throws std::invalid_argument naming the field.
  void Check() const;
};

struct DepthRefineSummary {
  // Of the kept hypothesis: 0 the estimate, k its turn by k * 90° about y
  // (a caller that refines from starts of its own numbers them its way).
  int hypothesis = 0;
  int iterations = 0;
  // The estimate's cost as given, and the kept hypothesis' final cost
  // (sum over points of the truncated Huber cost, plus free space; m²).
  double initial_cost = 0.0, final_cost = 0.0;
  // "converged" (relative_tolerance), "max_iterations", "no_improvement"
  // (no step lowered the cost), or "no_points".
  std::string stop_reason;
  int num_points = 0;
  // Points within huber_m of the refined surface, and their RMS distance.
  int num_inliers = 0;
  double inlier_rmse_m = 0.0;
  // Samples in front of the observed depth, before and after.
  int initial_free_space_violations = 0, final_free_space_violations = 0;
  // Joint refinement only (refine/shape_refine.h): how far z moved, in the
  // training latents' standard deviations.
  double latent_change = 0.0;
  // Joint refinement with a support plane: the signed distance of the
  // surface at the plane's point below the object's origin, metres, before
  // and after (> 0: the shape floats above it); NaN without a plane.
  double initial_support_gap_m = std::numeric_limits<double>::quiet_NaN();
  double final_support_gap_m = std::numeric_limits<double>::quiet_NaN();
  // Wall time (in the pipeline, the support plane's search included).
  double seconds = 0.0;
};

struct DepthRefineResult {
  Sim3d camera_from_object;
  DepthRefineSummary summary;
};

// Refines `camera_from_object` (the NOCS frame of `mesh_in_object` to the
// camera) against `points_in_camera` (the object's observed points) and,
// when `frame` is given, its depth (free space). Throws
// std::invalid_argument for bad options or an invalid mesh; with no points
// the estimate comes back unchanged ("no_points").
DepthRefineResult RefinePoseToDepth(const TriangleMesh& mesh_in_object, const Sim3d& camera_from_object,
                                    Category category, const Eigen::Matrix3Xd& points_in_camera, const RgbdFrame* frame,
                                    const DepthRefineOptions& options = {});

}  // namespace gcasp
