#include "gcasp/qa/coverage_sheet.h"

#include <cstdio>
#include <stdexcept>
#include <string>
#include <vector>

namespace gcasp {
namespace {

// A small octahedron at every point, so that the ray caster can draw a cloud.
TriangleMesh PointsAsMesh(const Eigen::Matrix3Xd& points, double radius) {
  TriangleMesh mesh;
  const Eigen::Index n = points.cols();
  mesh.vertices.resize(3, 6 * n);
  mesh.faces.resize(3, 8 * n);
  for (Eigen::Index i = 0; i < n; ++i) {
    for (int a = 0; a < 3; ++a) {
      mesh.vertices.col(6 * i + 2 * a) = points.col(i) + radius * Eigen::Vector3d::Unit(a);
      mesh.vertices.col(6 * i + 2 * a + 1) = points.col(i) - radius * Eigen::Vector3d::Unit(a);
    }
    int f = 0;
    for (int sx = 0; sx < 2; ++sx)
      for (int sy = 0; sy < 2; ++sy)
        for (int sz = 0; sz < 2; ++sz) {
          const int x = static_cast<int>(6 * i) + sx, y = static_cast<int>(6 * i) + 2 + sy,
                    z = static_cast<int>(6 * i) + 4 + sz;
          // Outward when the number of negative axes is even.
          if ((sx + sy + sz) % 2 == 0)
            mesh.faces.col(8 * i + f) << x, y, z;
          else
            mesh.faces.col(8 * i + f) << x, z, y;
          ++f;
        }
  }
  return mesh;
}

std::string Shorten(const std::string& s, size_t n) { return s.size() <= n ? s : s.substr(0, n - 2) + ".."; }

}  // namespace

cv::Mat MakeCoverageSheet(const CoverageResult& result, int pairs_per_row, const ThumbnailOptions& options) {
  if (result.matches.empty()) throw std::invalid_argument("MakeCoverageSheet: no matches");
  if (pairs_per_row < 1) throw std::invalid_argument("MakeCoverageSheet: pairs_per_row must be >= 1");
  ThumbnailOptions real_options = options;
  real_options.color = Eigen::Vector3d(0.9, 0.62, 0.4);
  std::vector<cv::Mat> tiles;
  std::vector<std::string> labels;
  const size_t chars = static_cast<size_t>(options.size / 7);
  for (const CoverageMatch& m : result.matches) {
    const TriangleMesh real = m.real_nocs.Empty() ? PointsAsMesh(m.real_points_nocs, 0.008) : m.real_nocs;
    tiles.push_back(RenderThumbnail(real, real_options));
    char cd[32];
    std::snprintf(cd, sizeof(cd), "%.2f ", m.chamfer * 1e3);
    std::string name = m.name.substr(m.name.find('/') + 1);
    labels.push_back(Shorten(cd + name, chars));
    tiles.push_back(RenderThumbnail(m.nearest_mesh, options));
    labels.push_back(Shorten(m.model_id, chars));
  }
  return MakeContactSheet(tiles, labels, 2 * pairs_per_row);
}

}  // namespace gcasp
