// Ray casting against triangle meshes (Embree 3): first hits, depth and id
// images at a camera's intrinsics and crossing counts (inside tests by ray
// parity). Closest points: closest_point_tree.h.
#pragma once

#include <limits>
#include <memory>
#include <optional>

#include <Eigen/Core>
#include <opencv2/core/mat.hpp>

#include "gcasp/core/camera.h"
#include "gcasp/core/sim3.h"
#include "gcasp/mesh/triangle_mesh.h"

namespace gcasp {

struct RayHit {
  // Distance along the (unit) ray direction.
  double t = 0.0;
  // The id given to AddMesh, and the triangle index within that mesh.
  int id = -1;
  int primitive = -1;
  // Unit geometric normal of the triangle as oriented in the mesh.
  Eigen::Vector3d normal = Eigen::Vector3d::Zero();
};

struct DepthImages {
  // CV_32FC1 metres along the optical axis, 0 where no hit.
  cv::Mat depth_m;
  // CV_32SC1 mesh id of the hit, -1 where no hit.
  cv::Mat ids;
  // CV_32FC3 hit point in the world frame (0 where no hit).
  cv::Mat points_in_world;
  // CV_32FC3 unit geometric normal in the camera frame (0 where no hit).
  cv::Mat normals_in_camera;
};

// A mesh prepared once for ray casting (its own acceleration structure), to
// be placed any number of times into RayCasters by AddInstance: building a
// frame's scene then costs a top-level structure only.
class RayCastShape {
 public:
  explicit RayCastShape(const TriangleMesh& mesh);
  ~RayCastShape();
  RayCastShape(const RayCastShape&) = delete;
  RayCastShape& operator=(const RayCastShape&) = delete;
  const TriangleMesh& mesh() const;

  struct Impl;
  const Impl& impl() const { return *impl_; }

 private:
  std::unique_ptr<Impl> impl_;
};

class RayCaster {
 public:
  RayCaster();
  ~RayCaster();
  RayCaster(const RayCaster&) = delete;
  RayCaster& operator=(const RayCaster&) = delete;

  // Adds a mesh given in the world frame under `id` (ids need not be unique).
  // The mesh is copied. Invalidates the committed state.
  void AddMesh(const TriangleMesh& mesh_in_world, int id);
  // Places `shape` by world_from_shape (a similarity) under `id`.
  void AddInstance(std::shared_ptr<const RayCastShape> shape, const Sim3d& world_from_shape, int id);
  // Builds the acceleration structure; required before queries.
  void Commit();

  std::optional<RayHit> Intersect(const Eigen::Vector3d& origin, const Eigen::Vector3d& direction, double t_near = 0.0,
                                  double t_far = std::numeric_limits<double>::infinity()) const;
  // Number of surface crossings along the whole ray (for parity tests).
  int CountCrossings(const Eigen::Vector3d& origin, const Eigen::Vector3d& direction) const;
  // Casts one ray per pixel centre of a camera at camera_from_world (a rigid
  // transform; scale must be 1). Parallel over rows (OpenMP).
  DepthImages Render(const Intrinsics& intrinsics, const Sim3d& camera_from_world) const;
  // The same with the pixels' rays given: `unit_rays` is
  // intrinsics.UnitRays(), computed once for several renders (aborts when
  // it has not one column per pixel).
  DepthImages Render(const Intrinsics& intrinsics, const Sim3d& camera_from_world,
                     const Eigen::Matrix3Xd& unit_rays) const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace gcasp
