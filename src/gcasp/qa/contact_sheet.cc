#include "gcasp/qa/contact_sheet.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include <opencv2/imgproc.hpp>

#include "gcasp/core/camera.h"
#include "gcasp/mesh/mesh_io.h"
#include "gcasp/raycast/ray_caster.h"

namespace gcasp {

void ThumbnailOptions::Check() const {
  if (size < 16) throw std::invalid_argument("ThumbnailOptions.size must be >= 16");
}

ThumbnailView MakeThumbnailView(const ThumbnailOptions& options) {
  options.Check();
  const double el = options.elevation_deg * M_PI / 180.0, az = options.azimuth_deg * M_PI / 180.0;
  const double distance = 2.2;
  const Eigen::Vector3d eye =
      distance * Eigen::Vector3d(std::cos(el) * std::cos(az), std::sin(el), std::cos(el) * std::sin(az));
  // Field of view so that the unit-diagonal box fills the image.
  const double focal = options.size * distance / 1.15;
  return {.intrinsics = {.width = options.size,
                         .height = options.size,
                         .fx = focal,
                         .fy = focal,
                         .cx = 0.5 * (options.size - 1),
                         .cy = 0.5 * (options.size - 1)},
          .camera_from_world = CameraLookAt(eye, Eigen::Vector3d::Zero())};
}

cv::Mat RenderThumbnail(const TriangleMesh& mesh_nocs, const ThumbnailOptions& options) {
  const ThumbnailView view = MakeThumbnailView(options);
  const Intrinsics& intrinsics = view.intrinsics;
  const Sim3d& camera_from_world = view.camera_from_world;
  RayCaster caster;
  caster.AddMesh(mesh_nocs, 0);
  caster.Commit();
  const DepthImages images = caster.Render(intrinsics, camera_from_world);
  cv::Mat bgr(options.size, options.size, CV_8UC3, cv::Scalar(255, 255, 255));
  const Eigen::Vector3d light = Eigen::Vector3d(-0.4, -0.7, -0.6).normalized();  // camera frame
  for (int v = 0; v < options.size; ++v) {
    for (int u = 0; u < options.size; ++u) {
      if (images.ids.at<int32_t>(v, u) < 0) continue;
      const cv::Vec3f n = images.normals_in_camera.at<cv::Vec3f>(v, u);
      const Eigen::Vector3d normal(n[0], n[1], n[2]);
      const double shade = 0.25 + 0.75 * std::abs(normal.dot(light));
      const Eigen::Vector3d rgb = 255.0 * shade * options.color;
      bgr.at<cv::Vec3b>(v, u) = cv::Vec3b(cv::saturate_cast<uint8_t>(rgb.z()), cv::saturate_cast<uint8_t>(rgb.y()),
                                          cv::saturate_cast<uint8_t>(rgb.x()));
    }
  }
  // Axes of the NOCS frame from the origin, 0.3 long.
  const Eigen::Vector2d o = intrinsics.Project(camera_from_world.translation);
  const cv::Scalar colors[3] = {cv::Scalar(0, 0, 220), cv::Scalar(0, 170, 0), cv::Scalar(220, 0, 0)};
  for (int a = 0; a < 3; ++a) {
    const Eigen::Vector2d e = intrinsics.Project(camera_from_world * Eigen::Vector3d(0.3 * Eigen::Vector3d::Unit(a)));
    cv::line(bgr, cv::Point2d(o.x(), o.y()), cv::Point2d(e.x(), e.y()), colors[a], 1, cv::LINE_AA);
  }
  return bgr;
}

cv::Mat MakeContactSheet(const std::vector<cv::Mat>& tiles, const std::vector<std::string>& labels, int columns) {
  if (tiles.empty()) throw std::invalid_argument("MakeContactSheet: no tiles");
  if (columns < 1) throw std::invalid_argument("MakeContactSheet: columns must be >= 1");
  const int w = tiles[0].cols, h = tiles[0].rows, label_height = 16;
  const int rows = (static_cast<int>(tiles.size()) + columns - 1) / columns;
  cv::Mat sheet(rows * (h + label_height), columns * w, CV_8UC3, cv::Scalar(255, 255, 255));
  for (size_t i = 0; i < tiles.size(); ++i) {
    if (tiles[i].size() != tiles[0].size() || tiles[i].type() != CV_8UC3) {
      throw std::invalid_argument("MakeContactSheet: tiles differ in size or type");
    }
    const int r = static_cast<int>(i) / columns, c = static_cast<int>(i) % columns;
    tiles[i].copyTo(sheet(cv::Rect(c * w, r * (h + label_height), w, h)));
    if (i < labels.size()) {
      cv::putText(sheet, labels[i], cv::Point(c * w + 3, r * (h + label_height) + h + 12), cv::FONT_HERSHEY_SIMPLEX,
                  0.38, cv::Scalar(40, 40, 40), 1, cv::LINE_AA);
    }
  }
  return sheet;
}

cv::Mat MakeShapeLibrarySheet(const std::filesystem::path& library_dir, Category category, int max_shapes, int columns,
                              const ThumbnailOptions& options) {
  const std::filesystem::path dir = library_dir / std::string(Info(category).shapenet_synset);
  if (!std::filesystem::is_directory(dir)) {
    throw std::runtime_error(dir.string() + ": no shapes of category " + std::string(Name(category)));
  }
  std::vector<std::filesystem::path> models;
  for (const auto& entry : std::filesystem::directory_iterator(dir)) {
    if (std::filesystem::exists(entry.path() / "model.obj")) models.push_back(entry.path());
  }
  std::sort(models.begin(), models.end());
  if (static_cast<int>(models.size()) > max_shapes) models.resize(max_shapes);
  std::vector<cv::Mat> tiles;
  std::vector<std::string> labels;
  for (const auto& model : models) {
    tiles.push_back(RenderThumbnail(ReadMesh(model / "model.obj"), options));
    labels.push_back(model.filename().string());
  }
  if (tiles.empty()) throw std::runtime_error(dir.string() + ": no model.obj found");
  return MakeContactSheet(tiles, labels, columns);
}

}  // namespace gcasp
