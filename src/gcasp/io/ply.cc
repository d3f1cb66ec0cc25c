#include "gcasp/io/ply.h"

#include <bit>
#include <fstream>
#include <stdexcept>
#include <string>

#include "gcasp/core/file_util.h"

namespace gcasp {

static_assert(std::endian::native == std::endian::little, "PLY writer assumes little-endian");

void WritePointCloudPly(const std::filesystem::path& path, const Eigen::Matrix3Xd& points,
                        const Eigen::Matrix<uint8_t, 3, Eigen::Dynamic>& colors) {
  const bool has_colors = colors.cols() > 0;
  if (has_colors && colors.cols() != points.cols()) {
    throw std::invalid_argument("WritePointCloudPly: " + std::to_string(colors.cols()) +
                                " colours for " + std::to_string(points.cols()) + " points");
  }
  std::string header = "ply\nformat binary_little_endian 1.0\ncomment written by gcasp\n";
  header += "element vertex " + std::to_string(points.cols()) + "\n";
  header += "property float x\nproperty float y\nproperty float z\n";
  if (has_colors) header += "property uchar red\nproperty uchar green\nproperty uchar blue\n";
  header += "end_header\n";
  WriteAtomically(path, [&](const std::filesystem::path& temporary) {
    FileSink out(temporary, path);
    out.Write(header);
    for (Eigen::Index i = 0; i < points.cols(); ++i) {
      const float xyz[3] = {static_cast<float>(points(0, i)), static_cast<float>(points(1, i)),
                            static_cast<float>(points(2, i))};
      out.Write(xyz, sizeof(xyz));
      if (has_colors) out.Write(colors.col(i).data(), 3);
    }
    out.Close();
  });
}

}  // namespace gcasp
