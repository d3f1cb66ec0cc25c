// Mesh files: reading anything assimp reads (OBJ, PLY, glTF/GLB, STL, OFF,
// ...), writing binary PLY (meshes and point clouds) by hand: assimp's
// binary PLY writer corrupts vertex colours (its issue #3827) and PCL's
// brings VTK. Readers: PCL, assimp, MeshLab, Open3D.
#pragma once

#include <Eigen/Core>
#include <cstdint>
#include <filesystem>

#include "gcasp/mesh/triangle_mesh.h"

namespace gcasp {

// All meshes of the file, node transforms applied, triangulated, identical
// vertices joined, merged into one. Throws std::runtime_error naming the
// file (missing, unreadable, or without triangles).
TriangleMesh ReadMesh(const std::filesystem::path& path);

// Binary little-endian PLY with vertex colours when the mesh has them;
// written atomically. Throws std::runtime_error naming the file.
void WriteMeshPly(const std::filesystem::path& path, const TriangleMesh& mesh);

// 3xN `points` with optional 3xN RGB `colors` (empty: none) as a binary
// PLY point cloud, written atomically. Throws std::runtime_error naming
// the file; std::invalid_argument when colors has another count.
void WritePointCloudPly(const std::filesystem::path& path, const Eigen::Matrix3Xd& points,
                        const Eigen::Matrix<uint8_t, 3, Eigen::Dynamic>& colors = {});

// Wavefront OBJ (positions and faces only, 6 decimals), written atomically;
// the format NOCS keeps its obj_models in.
void WriteMeshObj(const std::filesystem::path& path, const TriangleMesh& mesh);

}  // namespace gcasp
