// PLY writing, by hand: binary little-endian with uchar colours. (assimp's
// binary PLY writer corrupts vertex colours, its issue #3827, and PCL's
// brings VTK.) Readers: PCL, assimp, MeshLab, Open3D.
#pragma once

#include <cstdint>
#include <filesystem>
#include <vector>

#include <Eigen/Core>

namespace gcasp {

// Writes 3xN `points` with optional 3xN RGB `colors` (empty = none) as a
// binary PLY point cloud, atomically. Throws std::runtime_error naming the
// file; std::invalid_argument if colors has a different count.
void WritePointCloudPly(const std::filesystem::path& path, const Eigen::Matrix3Xd& points,
                        const Eigen::Matrix<uint8_t, 3, Eigen::Dynamic>& colors = {});

}  // namespace gcasp
