// Off-screen rendering of posed triangle meshes at a pinhole camera's
// intrinsics, on the CPU or whatever OSMesa drives (Mesa's llvmpipe):
// metric depth, shaded colour, geometric normals and per-object ids, pixel
// for pixel aligned with the camera's images (see projection.h).
//
// An OpenGL 3.3 core-profile context of its own (OSMesa); GLSL shaders are
// compiled into the binary (shaders/*.vert, *.frag). OpenGL and OSMesa
// headers stay in renderer.cc.
#pragma once

#include <memory>
#include <vector>

#include <Eigen/Core>
#include <opencv2/core/mat.hpp>

#include "gcasp/core/camera.h"
#include "gcasp/core/sim3.h"
#include "gcasp/mesh/triangle_mesh.h"

namespace gcasp {

// One mesh to draw.
struct RenderObject {
  // The mesh in its own frame (e.g. the object's NOCS frame). Non-empty.
  TriangleMesh mesh;
  // Places the mesh in the camera frame (OpenCV convention, metres).
  Sim3d camera_from_mesh;
  // Written to RenderedImages::ids where this mesh is front-most; >= 0.
  int id = 0;
  // RGB in [0, 1], used when the mesh has no vertex colours.
  Eigen::Vector3d color = Eigen::Vector3d(0.7, 0.7, 0.7);
};

struct RenderOptions {
  // Near clipping distance along the optical axis, metres; > 0.
  double near_m = 0.01;
  // Far clipping distance, metres; > near_m.
  double far_m = 20.0;
  // Direction towards a distant light in the camera frame (normalised
  // here); non-zero. Default: from above and left of the camera.
  Eigen::Vector3d light_direction_in_camera = Eigen::Vector3d(-0.3, -0.6, -1.0);
  // Share of the light that is ambient, in [0, 1].
  double ambient = 0.35;
  // Read back the shaded colour / the normals (depth and ids always are).
  bool read_color = true;
  bool read_normals = true;

  // Throws std::invalid_argument naming the field.
  void Check() const;
};

struct RenderedImages {
  // CV_32FC1 metres along the optical axis (camera z), 0 where nothing.
  cv::Mat depth_m;
  // CV_32SC1 RenderObject::id of the front-most surface, -1 where nothing.
  cv::Mat ids;
  // CV_8UC3 RGB shaded colour, black where nothing (empty unless read_color).
  cv::Mat color;
  // CV_32FC3 unit geometric normal in the camera frame as oriented in the
  // mesh (like RayCaster), 0 where nothing (empty unless read_normals).
  cv::Mat normals_in_camera;
};

// Not thread-safe: use one renderer per thread. Each owns a GL context.
class Renderer {
 public:
  // Creates the OSMesa context and compiles the shaders. Throws
  // std::runtime_error when no OpenGL 3.3 core context can be created.
  Renderer();
  ~Renderer();
  Renderer(const Renderer&) = delete;
  Renderer& operator=(const Renderer&) = delete;

  // Uploads the objects' meshes (replacing any earlier scene). Throws
  // std::invalid_argument for an empty or invalid mesh or a negative id.
  void SetScene(const std::vector<RenderObject>& objects);
  // Moves object `index` of the last SetScene without uploading again.
  void SetPose(size_t index, const Sim3d& camera_from_mesh);

  // Draws the scene at `intrinsics` and reads the images back.
  RenderedImages Render(const Intrinsics& intrinsics, const RenderOptions& options = {});

  // "OpenGL <version> (<renderer>)", e.g. "... (llvmpipe ...)".
  std::string Describe() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace gcasp
