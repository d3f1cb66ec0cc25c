// Pictures of meshes for looking at them: shaded thumbnails (ray cast) and
// contact sheets of many thumbnails with labels.
#pragma once

#include <filesystem>
#include <string>
#include <vector>

#include <Eigen/Core>
#include <opencv2/core/mat.hpp>

#include "gcasp/core/camera.h"
#include "gcasp/core/category.h"
#include "gcasp/core/sim3.h"
#include "gcasp/mesh/triangle_mesh.h"

namespace gcasp {

struct ThumbnailOptions {
  // Square image side in pixels; >= 16.
  int size = 192;
  // Viewing direction: elevation above the xz plane and azimuth from +x
  // towards +z, degrees. The default sees the front (+x), side and top.
  double elevation_deg = 25.0;
  double azimuth_deg = 40.0;
  // Surface colour (RGB 0..1).
  Eigen::Vector3d color = Eigen::Vector3d(0.75, 0.78, 0.85);

  void Check() const;
};

// The thumbnails' camera: looking at the origin from the options'
// direction, the unit-diagonal box filling the image.
struct ThumbnailView {
  Intrinsics intrinsics;
  Sim3d camera_from_world;
};
ThumbnailView MakeThumbnailView(const ThumbnailOptions& options);

// A shaded picture (BGR, CV_8UC3) of a mesh in the NOCS frame (fits a ball
// of radius 0.5 at the origin), with the frame's axes as short lines
// (x red, y green, z blue).
cv::Mat RenderThumbnail(const TriangleMesh& mesh_nocs, const ThumbnailOptions& options = {});

// Tiles images (all of one size) in a grid with `columns` columns, a label
// under each.
cv::Mat MakeContactSheet(const std::vector<cv::Mat>& tiles, const std::vector<std::string>& labels, int columns);

// A contact sheet of the shapes of one category in a shape library
// (<library_dir>/<synset>/<model_id>/model.obj, see synth/shape_library.h):
// the first `max_shapes` by name, labelled with their model ids.
cv::Mat MakeShapeLibrarySheet(const std::filesystem::path& library_dir, Category category, int max_shapes = 48,
                              int columns = 8, const ThumbnailOptions& options = {});

}  // namespace gcasp
