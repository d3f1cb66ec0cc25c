// The camera's motion through a capture, from its RGB-D frames alone,
// chained from the first frame, whose camera is the world. Each step
// between two frames starts from corners of the first image tracked into
// the second (pyramidal Lucas-Kanade, OpenCV: precise for small turns) or
// ORB features matched between them (for turns too large to track),
// lifted to 3D by their depth, with a rigid motion by RANSAC
// (geometry/similarity.h); then dense projective point-to-plane ICP on the
// two depth images (KinectFusion's: each pixel's point moved by the motion
// and projected into the other frame meets that frame's point and normal
// there, normals from the bilaterally filtered depth) with a shrinking
// match distance. Without a start the step before is one. A step without
// a start, that explains too little of the depth or moves more than a
// hand-held camera between two frames leaves the frame unplaced, with the
// reason, and the next one is measured from the last frame placed.
//
// Tried on the data engine's sequences and not kept: OpenCV's
// rgbd::RgbdICPOdometry (it settled 0.5-2.3 degrees from the true motion
// even when started at it); ORB or SIFT matches alone as the start (too
// few on the synthetic table's soft texture: 1-3 degrees off, outside
// ICP's basin).
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "gcasp/core/frame.h"
#include "gcasp/core/sim3.h"

namespace gcasp {

struct CameraMotionOptions {
  // Depth used, metres (the sensor's range); 0 < min < max.
  double min_depth_m = 0.15;
  double max_depth_m = 3.0;
  // The start: up to num_corners corners (Shi-Tomasi) of the first image
  // (>= 10) tracked into the second by pyramidal Lucas-Kanade over
  // track_pyramid_levels levels (>= 0), kept where tracking back lands
  // within max_track_error_px (> 0); and as many ORB features of both
  // matched by their descriptors, kept under Lowe's match_ratio (in
  // (0, 1]). Each set lifted to 3D, a rigid motion by RANSAC with the
  // inlier distance start_inlier_m (metres, > 0) and at least
  // min_start_inliers inliers (>= 3); the set with more inliers starts ICP.
  int num_corners = 1500;
  int track_pyramid_levels = 4;
  double max_track_error_px = 0.5;
  double match_ratio = 0.8;
  double start_inlier_m = 0.005;
  int min_start_inliers = 15;
  // A pixel whose depth differs from a neighbour's by more than this has
  // no normal, takes no part in ICP and lifts no track (a silhouette,
  // whose 3D point differs between views); metres, > 0.
  double depth_jump_m = 0.02;
  // ICP: Gauss-Newton steps (>= 1), every icp_stride_px-th pixel of the
  // first frame in each direction (>= 1), the match distance shrinking
  // from icp_start_distance_m to icp_end_distance_m over the steps (metres,
  // start >= end > 0), the largest angle between matched normals
  // (degrees, in (0, 90]).
  int icp_iterations = 40;
  int icp_stride_px = 2;
  double icp_start_distance_m = 0.05;
  double icp_end_distance_m = 0.01;
  double icp_max_normal_angle_deg = 30.0;
  // A step whose ICP matches less than this share of the first frame's
  // sampled points within icp_end_distance_m has failed; in (0, 1].
  double min_matched_share = 0.3;
  // A step that moves the camera farther or turns it more than this is
  // taken for a failure; > 0.
  double max_step_translation_m = 0.5;
  double max_step_rotation_deg = 45.0;

  // Throws std::invalid_argument naming the field.
  void Check() const;
};

// The motion from frame `from` to frame `to` (to's camera from from's:
// p_to = to_from_from * p_from): ICP from the tracks' or matches' motion,
// or from `fallback` without enough of either; nullopt with
// `reason` when it fails (see the first comment). Throws
// std::invalid_argument for frames of other sizes or intrinsics, or without
// colour.
std::optional<Sim3d> EstimateCameraStep(const RgbdFrame& from, const RgbdFrame& to, const CameraMotionOptions& options,
                                        const std::optional<Sim3d>& fallback, std::string* reason);

struct CameraPath {
  // Per frame, in order: its camera's pose in the first frame's camera
  // (the world), or nullopt where it could not be placed.
  std::vector<std::optional<Sim3d>> world_from_camera;
  // Per frame not placed: its name and why.
  std::vector<std::string> problems;
  double seconds = 0.0;
};

// The camera path of a capture's frames (in capture order). The first
// frame is the world; an empty list gives an empty path.
CameraPath EstimateCameraPath(const std::vector<const RgbdFrame*>& frames, const CameraMotionOptions& options = {});

}  // namespace gcasp
