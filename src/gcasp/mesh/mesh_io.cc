#include "gcasp/mesh/mesh_io.h"

#include <algorithm>
#include <bit>
#include <cctype>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <sstream>
#include <stdexcept>
#include <string>

#include <assimp/Importer.hpp>
#include <assimp/postprocess.h>
#include <assimp/scene.h>

#include "gcasp/core/file_util.h"

// Debian's assimp is built with ASSIMP_BUILD_DEBUG: a failed internal assertion (ai_assert) calls
// Assimp::aiAssertViolation, which aborts the process, and malformed files reach some (tests/mesh: a PLY that
// makes TriangulateProcess assert). Its handler cannot be replaced (setAiAssertHandler is not exported), so this
// definition interposes it: the assertion throws, and Importer::ReadFile, which catches every exception of the
// import and its post-processing, returns no scene with this message as the error. Linked into every program
// that reads meshes (ReadMesh is in this file).
namespace Assimp {
void aiAssertViolation(const char* expression, const char* file, int line) {
  throw std::runtime_error(std::string("assimp's internal check failed: ") + expression + " (" + file + ":" +
                           std::to_string(line) + ")");
}
}  // namespace Assimp

namespace gcasp {

static_assert(std::endian::native == std::endian::little, "PLY writer assumes little-endian");

namespace {

// assimp 5.2's PLY reader never returns when no header line starts with the token end_header (it loops at the
// end of the file), so a PLY file's header is checked first. A file is PLY by its magic ("ply") or extension.
void CheckPlyHeader(const std::filesystem::path& path) {
  std::ifstream in(path, std::ios::binary);
  std::string line;
  if (!std::getline(in, line)) return;  // empty or unreadable: assimp says so
  std::string extension = path.extension().string();
  for (char& c : extension) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  if (line.compare(0, 3, "ply") != 0 && extension != ".ply") return;
  while (std::getline(in, line)) {
    std::istringstream tokens(line);
    std::string first;
    if (tokens >> first && first == "end_header") return;
  }
  throw std::runtime_error(path.string() + ": PLY header has no end_header line");
}

}  // namespace

TriangleMesh ReadMesh(const std::filesystem::path& path) {
  if (!std::filesystem::exists(path)) throw std::runtime_error(path.string() + ": file not found");
  CheckPlyHeader(path);
  Assimp::Importer importer;
  const aiScene* scene = importer.ReadFile(
      path.string(), aiProcess_ValidateDataStructure | aiProcess_Triangulate | aiProcess_JoinIdenticalVertices |
                         aiProcess_PreTransformVertices | aiProcess_SortByPType);
  if (scene == nullptr) {
    throw std::runtime_error(path.string() + ": cannot read mesh: " + importer.GetErrorString());
  }
  TriangleMesh merged;
  bool all_colored = true;
  for (unsigned m = 0; m < scene->mNumMeshes; ++m) {
    const aiMesh* mesh = scene->mMeshes[m];
    if (!(mesh->mPrimitiveTypes & aiPrimitiveType_TRIANGLE)) continue;
    TriangleMesh part;
    part.vertices.resize(3, mesh->mNumVertices);
    for (unsigned v = 0; v < mesh->mNumVertices; ++v) {
      part.vertices.col(v) << mesh->mVertices[v].x, mesh->mVertices[v].y, mesh->mVertices[v].z;
    }
    int num_triangles = 0;
    for (unsigned f = 0; f < mesh->mNumFaces; ++f) num_triangles += mesh->mFaces[f].mNumIndices == 3;
    part.faces.resize(3, num_triangles);
    int k = 0;
    for (unsigned f = 0; f < mesh->mNumFaces; ++f) {
      const aiFace& face = mesh->mFaces[f];
      if (face.mNumIndices != 3) continue;
      part.faces.col(k++) << static_cast<int>(face.mIndices[0]), static_cast<int>(face.mIndices[1]),
          static_cast<int>(face.mIndices[2]);
    }
    if (mesh->HasVertexColors(0)) {
      part.vertex_colors.resize(3, mesh->mNumVertices);
      for (unsigned v = 0; v < mesh->mNumVertices; ++v) {
        const aiColor4D& c = mesh->mColors[0][v];
        if (!std::isfinite(c.r) || !std::isfinite(c.g) || !std::isfinite(c.b)) {
          throw std::runtime_error(path.string() + ": vertex " + std::to_string(v) + " of mesh " + std::to_string(m) +
                                   " has a non-finite colour");
        }
        part.vertex_colors.col(v) << static_cast<uint8_t>(std::clamp(c.r, 0.0f, 1.0f) * 255.0f + 0.5f),
            static_cast<uint8_t>(std::clamp(c.g, 0.0f, 1.0f) * 255.0f + 0.5f),
            static_cast<uint8_t>(std::clamp(c.b, 0.0f, 1.0f) * 255.0f + 0.5f);
      }
    } else {
      all_colored = false;
    }
    merged.Append(part);
  }
  if (!all_colored) merged.vertex_colors.resize(3, 0);
  if (merged.Empty()) throw std::runtime_error(path.string() + ": mesh file has no triangles");
  try {
    merged.Check();
  } catch (const std::invalid_argument& e) {
    throw std::runtime_error(path.string() + ": " + e.what());
  }
  return merged;
}

void WriteMeshPly(const std::filesystem::path& path, const TriangleMesh& mesh) {
  mesh.Check();
  const bool colors = mesh.vertex_colors.cols() == mesh.vertices.cols() && mesh.vertices.cols() > 0;
  std::string header = "ply\nformat binary_little_endian 1.0\ncomment written by gcasp\n";
  header += "element vertex " + std::to_string(mesh.NumVertices()) + "\n";
  header += "property float x\nproperty float y\nproperty float z\n";
  if (colors) header += "property uchar red\nproperty uchar green\nproperty uchar blue\n";
  header += "element face " + std::to_string(mesh.NumFaces()) + "\n";
  header += "property list uchar int vertex_indices\nend_header\n";
  WriteAtomically(path, [&](const std::filesystem::path& temporary) {
    FileSink out(temporary, path);
    out.Write(header);
    for (int v = 0; v < mesh.NumVertices(); ++v) {
      const float xyz[3] = {static_cast<float>(mesh.vertices(0, v)), static_cast<float>(mesh.vertices(1, v)),
                            static_cast<float>(mesh.vertices(2, v))};
      out.Write(xyz, sizeof(xyz));
      if (colors) out.Write(mesh.vertex_colors.col(v).data(), 3);
    }
    for (int f = 0; f < mesh.NumFaces(); ++f) {
      const uint8_t three = 3;
      out.Write(&three, 1);
      const int32_t idx[3] = {mesh.faces(0, f), mesh.faces(1, f), mesh.faces(2, f)};
      out.Write(idx, sizeof(idx));
    }
    out.Close();
  });
}

void WriteMeshObj(const std::filesystem::path& path, const TriangleMesh& mesh) {
  mesh.Check();
  std::string text = "# written by gcasp\n";
  text.reserve(static_cast<size_t>(mesh.NumVertices()) * 36 + static_cast<size_t>(mesh.NumFaces()) * 24);
  char line[96];
  for (int v = 0; v < mesh.NumVertices(); ++v) {
    std::snprintf(line, sizeof(line), "v %.6f %.6f %.6f\n", mesh.vertices(0, v), mesh.vertices(1, v),
                  mesh.vertices(2, v));
    text += line;
  }
  for (int f = 0; f < mesh.NumFaces(); ++f) {
    std::snprintf(line, sizeof(line), "f %d %d %d\n", mesh.faces(0, f) + 1, mesh.faces(1, f) + 1, mesh.faces(2, f) + 1);
    text += line;
  }
  WriteTextAtomically(path, text);
}

}  // namespace gcasp
