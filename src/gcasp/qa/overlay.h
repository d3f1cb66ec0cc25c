// The picture for looking at a frame's objects: shaded meshes blended over
// the colour image, with each object's 3D box, axes and label.
#pragma once

#include <vector>

#include <opencv2/core/mat.hpp>

#include "gcasp/core/camera.h"
#include "gcasp/core/frame.h"
#include "gcasp/render/renderer.h"

namespace gcasp {

struct OverlayOptions {
  // Opacity of the shaded meshes over the image, in [0, 1].
  double mesh_opacity = 0.6;
  // Draw each object's oriented 3D box (its nocs_size, in its category's colour).
  bool draw_boxes = true;
  // Draw the object's axes (x red, y green, z blue) from its centre.
  bool draw_axes = true;
  // Write "<instance id> <category>" beside each box.
  bool draw_labels = true;
  // Axis length in the NOCS frame (the box diagonal is 1); > 0.
  double axis_length = 0.35;
  // Segments are clipped at this depth in front of the camera, metres; > 0.
  double near_m = 0.01;

  // Throws std::invalid_argument naming the field.
  void Check() const;
};

// `color_rgb`: CV_8UC3 RGB of the intrinsics' size, or empty (black
// background). `rendered`: the render of `objects` at `intrinsics` (its
// color and ids are used). Returns CV_8UC3 RGB.
cv::Mat RenderOverlay(const cv::Mat& color_rgb, const RenderedImages& rendered, const std::vector<ObjectPose>& objects,
                      const Intrinsics& intrinsics, const OverlayOptions& options = {});

// Projects the segment a-b (camera frame) clipped to z >= near_m; false when
// it lies wholly behind.
bool ProjectSegment(const Intrinsics& intrinsics, Eigen::Vector3d a, Eigen::Vector3d b, double near_m,
                    Eigen::Vector2d* pa, Eigen::Vector2d* pb);

}  // namespace gcasp
