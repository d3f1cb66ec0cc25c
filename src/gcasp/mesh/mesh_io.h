// Mesh files: reading anything assimp reads (OBJ, PLY, glTF/GLB, STL, OFF,
// ...), writing binary PLY by hand (assimp's binary PLY writer corrupts
// vertex colours, its issue #3827).
#pragma once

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

// Wavefront OBJ (positions and faces only, 6 decimals), written atomically;
// the format NOCS keeps its obj_models in.
void WriteMeshObj(const std::filesystem::path& path, const TriangleMesh& mesh);

}  // namespace gcasp
