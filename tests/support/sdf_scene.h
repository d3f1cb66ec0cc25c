// A small analytic tabletop scene for tests and the bundled example capture:
// objects given by exact signed-distance functions, posed on a table plane,
// rendered by sphere tracing. Every rendered depth pixel has a known answer
// (|SDF| of its back-projected point is ~0), which is what tests check
// readers, back-projection and alignment against.
#pragma once

#include <filesystem>
#include <functional>
#include <string>
#include <vector>

#include <Eigen/Core>
#include <opencv2/core/mat.hpp>

#include "gcasp/core/camera.h"
#include "gcasp/core/category.h"
#include "gcasp/core/frame.h"
#include "gcasp/core/sim3.h"
#include "gcasp/synth/sdf_primitives.h"

namespace gcasp::testing {

// Signed distance (metres) of a point given in the object's frame.
using gcasp::Sdf;

// Primitive SDFs in their own frame (y up, resting on y = 0 unless noted).
Sdf CappedCylinderSdf(double radius, double height);  // base at y = 0
Sdf BottleSdf(double body_radius, double body_height, double neck_radius, double neck_height);
Sdf BowlSdf(double radius, double thickness);  // open hemispherical shell, rim at y = radius
Sdf MugSdf(double radius, double height, double wall, double handle_radius, double handle_thickness);

struct SceneObject {
  int instance_id = 1;
  Category category = Category::kCan;
  Sdf sdf;
  // Object frame to world (table) frame; the table is the plane y = 0.
  Sim3d world_from_object;
  Eigen::Vector3d color = Eigen::Vector3d(0.8, 0.2, 0.2);  // RGB in [0, 1]
};

struct RenderedFrame {
  cv::Mat depth_m;       // CV_32FC1, 0 = no hit
  cv::Mat instance_ids;  // CV_32SC1, -1 = table/background
  cv::Mat color;         // CV_8UC3 RGB
};

class SdfScene {
 public:
  void Add(SceneObject object) { objects_.push_back(std::move(object)); }
  const std::vector<SceneObject>& objects() const { return objects_; }

  // Renders from camera_from_world (metres). The table is drawn within
  // |x|, |z| < table_half_extent; a floor floor_below_m under it where that
  // is > 0.
  RenderedFrame Render(const Intrinsics& intrinsics, const Sim3d& camera_from_world, double table_half_extent = 0.6,
                       double floor_below_m = 0.0) const;

  // Signed distance of a world point to object k's surface.
  double ObjectDistance(size_t k, const Eigen::Vector3d& point_in_world) const;

 private:
  std::vector<SceneObject> objects_;
};

// A camera looking at the world origin from `distance` metres at
// `elevation_deg` above the table, rotated by `azimuth_deg` about y.
Sim3d LookAtTable(double distance, double elevation_deg, double azimuth_deg);

// The example tabletop: a can, a bottle, a bowl and a mug.
SdfScene ExampleTabletop();

// Two cans of radius 0.035 m standing in contact side by side along x
// (instances 1 and 2), of the given colours.
SdfScene TwoCansInContact(const Eigen::Vector3d& color_1 = {0.8, 0.2, 0.2},
                          const Eigen::Vector3d& color_2 = {0.8, 0.2, 0.2});

// The scene rendered as a frame named "test" (NOCS Real intrinsics) with
// every object of the scene as an annotated instance.
RgbdFrame RenderTestFrame(const SdfScene& scene, const Sim3d& camera_from_world);

// Writes a capture folder (capture.json, color/, depth/ (uint16 mm),
// mask/ (uint8, 0 = background)) with `num_frames` views around the table.
void WriteExampleCapture(const std::filesystem::path& dir, const SdfScene& scene, const Intrinsics& intrinsics,
                         int num_frames);

}  // namespace gcasp::testing
