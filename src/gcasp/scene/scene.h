// A frame's objects as posed meshes in the camera frame: what gets exported
// (glTF, PLY) and rendered. Meshes are kept in the objects' NOCS frames and
// placed by their poses.
#pragma once

#include <array>
#include <cstdint>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "gcasp/core/camera.h"
#include "gcasp/core/category.h"
#include "gcasp/core/frame.h"
#include "gcasp/core/sim3.h"
#include "gcasp/mesh/triangle_mesh.h"

namespace gcasp {

struct SceneObject {
  // Category, pose (camera_from_object maps the NOCS frame to the camera
  // frame), NOCS size, score, instance id and model name.
  ObjectPose pose;
  // The shape in the object's NOCS frame (box centred at the origin,
  // diagonal ~1). Non-empty.
  TriangleMesh mesh_in_object;
  // Where the shape came from: a mesh file, or "box" for BoxMesh(nocs_size).
  std::string mesh_source;
};

// A further camera of a scene (a fused capture's other frames), placed in
// the scene's frame.
struct SceneCamera {
  // The frame it took, e.g. "CAMERA/val/00000/0003".
  std::string name;
  Intrinsics intrinsics;
  // Rigid: the camera's frame (OpenCV axes) in the scene's.
  Sim3d scene_from_camera;
};

struct Scene {
  // The frame's name, e.g. "CAMERA/val/00000/0000".
  std::string frame_name;
  // The camera; objects are in its frame (OpenCV: x right, y down, z forward).
  Intrinsics intrinsics;
  std::vector<SceneObject> objects;
  // Other cameras in the same frame (exported as camera nodes; the scene's
  // own camera is at the origin).
  std::vector<SceneCamera> more_cameras;

  // Throws std::invalid_argument naming the object for an empty or invalid
  // mesh or a non-positive pose scale, and for invalid intrinsics.
  void Check() const;
  // "<instance_id>_<category>" (e.g. "1_laptop"), or "object<k>_<category>"
  // when the instance id is negative or repeated; unique within the scene.
  std::string ObjectName(size_t k) const;
  // Object k's mesh in the camera frame, every vertex coloured: the mesh's
  // own colours if it has them, else CategoryColor.
  TriangleMesh ObjectInCamera(size_t k) const;
  // All objects in the camera frame, coloured, in one mesh.
  TriangleMesh MergedInCamera() const;
};

// The colour that stands for a category in every picture and export (RGB).
std::array<uint8_t, 3> CategoryColor(Category category);
inline Eigen::Vector3d CategoryColor01(Category category) {
  const auto c = CategoryColor(category);
  return Eigen::Vector3d(c[0], c[1], c[2]) / 255.0;
}

}  // namespace gcasp
