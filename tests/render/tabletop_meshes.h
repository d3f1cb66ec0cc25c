// The analytic SDF tabletop (support/sdf_scene.h) as meshes: each object's
// SDF meshed by ExtractIsosurface, brought into its NOCS frame, and posed in
// a camera — a Scene with known shapes and poses whose sphere-traced
// rendering (SdfScene::Render) is an "observed" frame with exact depth.
#pragma once

#include "gcasp/core/camera.h"
#include "gcasp/core/sim3.h"
#include "gcasp/scene/scene.h"
#include "support/sdf_scene.h"

namespace gcasp::testing {

// The example tabletop's objects meshed at `spacing_m` (cached per spacing).
// Each object: mesh in its NOCS frame, and world_from_object (NOCS frame to
// table frame) in `world_from_nocs`.
struct TabletopMeshes {
  SdfScene sdf;
  std::vector<TriangleMesh> meshes_in_nocs;
  std::vector<Sim3d> world_from_nocs;
  std::vector<Eigen::Vector3d> nocs_sizes;
};
const TabletopMeshes& ExampleTabletopMeshes(double spacing_m = 0.003);

// The tabletop seen from camera_from_world as a Scene (ground-truth poses).
Scene TabletopScene(const Intrinsics& intrinsics, const Sim3d& camera_from_world, double spacing_m = 0.003);

// A small camera for fast GL tests: 160x120, fx = fy = 150 (about NOCS's
// field of view at a quarter of its size).
Intrinsics SmallIntrinsics();
// The view used by golden images and agreement tests.
Sim3d TabletopView();

}  // namespace gcasp::testing
