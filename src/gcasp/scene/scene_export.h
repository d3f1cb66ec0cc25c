// Exports of a Scene: glTF 2.0 binary (.glb) for viewers (Blender, three.js,
// any glTF viewer) and coloured PLY for point-cloud/mesh tools.
#pragma once

#include <filesystem>
#include <vector>

#include "gcasp/scene/scene.h"

namespace gcasp {

struct GlbExportOptions {
  // Clipping planes of the exported glTF camera, metres; 0 < znear_m < zfar_m.
  double znear_m = 0.01;
  double zfar_m = 20.0;

  // Throws std::invalid_argument naming the field.
  void Check() const;
};

// Writes `scene` as .glb (atomically), geometry through assimp:
//   node "camera_frame" (root): its children are in the OpenCV camera frame
//     (x right, y down, z forward, metres); its rotation (180 degrees about
//     x) turns them into glTF's y-up, -z-forward view, so that viewers show
//     the scene as the camera saw it. extras: frame name, convention.
//   one node per object, named Scene::ObjectName (e.g. "1_laptop"), its
//     transform camera_from_object (mesh in the NOCS frame), one material
//     per category (named after it, CategoryColor); extras: instance_id,
//     category, category_id, score, model, mesh_source, nocs_size, size_m,
//     scale, rotation (3x3 row-major), translation_m, camera_from_object
//     (4x4 row-major).
//   node "camera": a perspective glTF camera at the origin looking along
//     the optical axis (yfov, aspectRatio from fx, fy); extras: width,
//     height, fx, fy, cx, cy (the principal point glTF cannot express).
//   nodes "camera_1", "camera_2", ...: Scene::more_cameras, each a glTF
//     camera placed by its scene_from_camera; extras: frame,
//     scene_from_camera (4x4 row-major).
// Throws std::runtime_error naming the file when writing fails, and
// std::invalid_argument for an invalid scene (Scene::Check).
void WriteSceneGlb(const std::filesystem::path& path, const Scene& scene, const GlbExportOptions& options = {});

struct ScenePlyFiles {
  std::filesystem::path merged;
  // One per object, in scene order.
  std::vector<std::filesystem::path> objects;
};

// Writes binary PLY meshes with vertex colours, in the camera frame
// (metres): all objects merged into `merged_path`, and each object into
// `objects_dir`/<ObjectName>.ply. Atomically; throws naming the file.
ScenePlyFiles WriteScenePly(const std::filesystem::path& merged_path, const std::filesystem::path& objects_dir,
                            const Scene& scene);

}  // namespace gcasp
