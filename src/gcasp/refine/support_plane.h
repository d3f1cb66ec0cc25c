// The plane an object stands on, found in the observed depth around it.
//
// Tabletop captures show the table around every object; where the object
// meets it, the depth sees neither side (the contact is hidden below the
// object), so a refinement from the object's points alone may leave the
// shape floating above the table or sunk into it. The plane is the dominant
// plane (RANSAC, PCL's sample consensus) of the valid depth in a window
// about the object's mask, away from every instance's mask; it is kept
// when it has support enough and the object's points lie on the camera's
// side of it. Whether the object rests on it is not decided here: the joint
// refinement's contact term (refine/shape_refine.h) is truncated like its
// points, so an object far above the plane (on a stack, in a hand) feels
// no pull.
#pragma once

#include <Eigen/Core>
#include <cstdint>
#include <optional>
#include <string>

#include "gcasp/core/frame.h"

namespace gcasp {

struct SupportPlane {
  // Unit normal in the camera frame, pointing to the camera's side.
  Eigen::Vector3d normal_in_camera = Eigen::Vector3d::UnitZ();
  // Height of the camera centre above the plane, metres; > 0.
  double offset_m = 0.0;
  // The depth points within the inlier distance, and their RMS distance.
  int num_inliers = 0;
  double inlier_rmse_m = 0.0;

  // Signed height of a camera-frame point above the plane, metres.
  double Height(const Eigen::Vector3d& point_in_camera) const {
    return normal_in_camera.dot(point_in_camera) + offset_m;
  }
};

struct SupportPlaneOptions {
  // The window: the mask's bounding box grown about its centre to this
  // multiple of its width and height; >= 1.
  double window_scale = 3.0;
  // Pixels closer than this to any instance's mask are left out (the masks
  // of real detectors miss the object's rim); >= 0.
  int mask_clearance_px = 4;
  // Every stride-th pixel of the window in each direction; >= 1.
  int stride_px = 2;
  // Fewer depth points than this in the window: no plane; >= 3.
  int min_points = 200;
  // RANSAC's inlier distance, metres (the sensor's noise at a metre); > 0.
  double inlier_distance_m = 0.006;
  // RANSAC's hypotheses; >= 1.
  int max_iterations = 200;
  // The plane must hold this share of the window's points; in (0, 1].
  double min_inlier_share = 0.3;
  // At most this share of the object's points may lie more than the
  // inlier distance behind the plane; in [0, 1].
  double max_share_behind = 0.1;

  // Throws std::invalid_argument naming the field.
  void Check() const;
};

struct SupportPlaneOrReason {
  std::optional<SupportPlane> plane;
  // Why there is none ("" with a plane).
  std::string reason;
};

// The support plane of instance `instance_id` of `frame`. Throws
// std::invalid_argument for bad options or an instance with no pixels; an
// expected "no plane" (too little depth around the object, no dominant
// plane, the object behind it) comes back as a reason.
SupportPlaneOrReason FindSupportPlane(const RgbdFrame& frame, int32_t instance_id,
                                      const SupportPlaneOptions& options = {});

}  // namespace gcasp
