#include "gcasp/mesh/mesh_io.h"

#include <algorithm>
#include <bit>
#include <cctype>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <fstream>
#include <iterator>
#include <set>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

#include <assimp/postprocess.h>
#include <assimp/scene.h>
#include <assimp/Importer.hpp>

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

// Printable ASCII, as PLY's text is.
bool IsPrintable(char c) { return c >= 0x20 && c <= 0x7e; }

std::string HexByte(char c) {
  char hex[8];
  std::snprintf(hex, sizeof(hex), "0x%02x", static_cast<unsigned>(static_cast<unsigned char>(c)));
  return hex;
}

// One header line (without its end) against the PLY 1.0 grammar: comment, obj_info, element <name> <count>,
// property <type> <name>, property list <type> <type> <name>. Throws naming the line; `properties` holds the
// current element's property names (reset by each element).
void CheckPlyHeaderLine(const std::string& line, int number, std::set<std::string>* properties,
                        const std::filesystem::path& path) {
  auto fail = [&](const std::string& what) {
    throw std::runtime_error(path.string() + ": PLY header line " + std::to_string(number) + ": " + what);
  };
  const auto bad = std::find_if_not(line.begin(), line.end(), IsPrintable);
  if (bad != line.end()) fail("byte " + HexByte(*bad) + " is not printable ASCII");
  static const std::set<std::string> kTypes = {"char",  "uchar",  "short",   "ushort", "int",   "uint",
                                               "float", "double", "int8",    "uint8",  "int16", "uint16",
                                               "int32", "uint32", "float32", "float64"};
  std::istringstream in(line);
  std::vector<std::string> t;
  for (std::string token; in >> token;) t.push_back(token);
  const std::string quoted = "'" + line + "'";
  if (t.empty() || t[0] == "comment" || t[0] == "obj_info") return;
  if (t[0] == "element") {
    const bool count = t.size() == 3 && !t[2].empty() &&
                       std::all_of(t[2].begin(), t[2].end(), [](char c) { return std::isdigit(c) != 0; });
    if (!count) fail(quoted + " is not an element with a count");
    properties->clear();
    properties->insert("");  // an element has begun
    return;
  }
  if (t[0] == "property") {
    const bool scalar = t.size() == 3 && kTypes.count(t[1]);
    const bool list = t.size() == 5 && t[1] == "list" && kTypes.count(t[2]) && kTypes.count(t[3]);
    if (!scalar && !list) fail(quoted + " is not a property of a known type");
    if (properties->empty()) fail("a property before any element");
    if (!properties->insert(t.back()).second) fail("property '" + t.back() + "' repeated");
    return;
  }
  fail(quoted + " is not a PLY header line");
}

// assimp 5.2's PLY reader never returns when no header line starts with the token end_header (it loops at the
// end of the file), and builds scenes that its post-processing reads out of bounds from headers outside the
// grammar (tests/mesh), so a PLY file's header is checked first: an end_header line, then every line before it.
// A file is PLY by its magic ("ply") or extension.
void CheckPlyHeader(const std::filesystem::path& path) {
  std::ifstream in(path, std::ios::binary);
  std::string line;
  if (!std::getline(in, line)) return;  // empty or unreadable: assimp says so
  std::string extension = path.extension().string();
  for (char& c : extension) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  if (line.compare(0, 3, "ply") != 0 && extension != ".ply") return;
  std::vector<std::string> header = {line};
  bool ended = false;
  while (!ended && std::getline(in, line)) {
    std::istringstream tokens(line);
    std::string first;
    ended = tokens >> first && first == "end_header";
    if (!ended) header.push_back(line);
  }
  if (!ended) throw std::runtime_error(path.string() + ": PLY header has no end_header line");
  auto chomp = [](std::string text) {
    if (!text.empty() && text.back() == '\r') text.pop_back();
    return text;
  };
  if (chomp(header[0]) != "ply") {
    throw std::runtime_error(path.string() + ": PLY header line 1: '" + chomp(header[0]) + "' is not 'ply'");
  }
  const std::string format = header.size() > 1 ? chomp(header[1]) : "";
  if (format != "format ascii 1.0" && format != "format binary_little_endian 1.0" &&
      format != "format binary_big_endian 1.0") {
    throw std::runtime_error(path.string() + ": PLY header line 2: '" + format + "' is not a PLY 1.0 format");
  }
  std::set<std::string> properties;
  for (size_t i = 2; i < header.size(); ++i) {
    CheckPlyHeaderLine(chomp(header[i]), static_cast<int>(i + 1), &properties, path);
  }
  // An ASCII body is text: assimp's ASCII reader allocated 4 GB from a body with binary bytes in it (tests/mesh).
  if (format == "format ascii 1.0") {
    // Read as it streams, not copied: the body may be large.
    int64_t offset = 0;
    for (std::istreambuf_iterator<char> it(in), end; it != end; ++it, ++offset) {
      const char c = *it;
      if (!IsPrintable(c) && c != '\n' && c != '\r' && c != '\t') {
        throw std::runtime_error(path.string() + ": ASCII PLY holds byte " + HexByte(c) + " at offset " +
                                 std::to_string(offset) + " of its body");
      }
    }
  }
}

}  // namespace

TriangleMesh ReadMesh(const std::filesystem::path& path) {
  if (!std::filesystem::exists(path)) throw std::runtime_error(path.string() + ": file not found");
  CheckPlyHeader(path);
  Assimp::Importer importer;
  const aiScene* scene = importer.ReadFile(path.string(), aiProcess_ValidateDataStructure | aiProcess_Triangulate |
                                                              aiProcess_JoinIdenticalVertices |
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

namespace {

// The one PLY writer: vertices with optional uchar colours (colors empty or
// as many as vertices) and, when faces has columns, triangles.
void WritePly(const std::filesystem::path& path, const Eigen::Matrix3Xd& vertices,
              const Eigen::Matrix<uint8_t, 3, Eigen::Dynamic>& colors, const Eigen::Matrix3Xi& faces) {
  const bool has_colors = colors.cols() > 0;
  std::string header = "ply\nformat binary_little_endian 1.0\ncomment written by gcasp\n";
  header += "element vertex " + std::to_string(vertices.cols()) + "\n";
  header += "property float x\nproperty float y\nproperty float z\n";
  if (has_colors) header += "property uchar red\nproperty uchar green\nproperty uchar blue\n";
  if (faces.cols() > 0) {
    header += "element face " + std::to_string(faces.cols()) + "\n";
    header += "property list uchar int vertex_indices\n";
  }
  header += "end_header\n";
  WriteAtomically(path, [&](const std::filesystem::path& temporary) {
    FileSink out(temporary, path);
    out.Write(header);
    for (Eigen::Index v = 0; v < vertices.cols(); ++v) {
      const float xyz[3] = {static_cast<float>(vertices(0, v)), static_cast<float>(vertices(1, v)),
                            static_cast<float>(vertices(2, v))};
      out.Write(xyz, sizeof(xyz));
      if (has_colors) out.Write(colors.col(v).data(), 3);
    }
    for (Eigen::Index f = 0; f < faces.cols(); ++f) {
      const uint8_t three = 3;
      out.Write(&three, 1);
      const int32_t idx[3] = {faces(0, f), faces(1, f), faces(2, f)};
      out.Write(idx, sizeof(idx));
    }
    out.Close();
  });
}

}  // namespace

void WriteMeshPly(const std::filesystem::path& path, const TriangleMesh& mesh) {
  mesh.Check();
  const bool colors = mesh.vertex_colors.cols() == mesh.vertices.cols() && mesh.vertices.cols() > 0;
  WritePly(path, mesh.vertices, colors ? mesh.vertex_colors : Eigen::Matrix<uint8_t, 3, Eigen::Dynamic>(), mesh.faces);
}

void WritePointCloudPly(const std::filesystem::path& path, const Eigen::Matrix3Xd& points,
                        const Eigen::Matrix<uint8_t, 3, Eigen::Dynamic>& colors) {
  if (colors.cols() > 0 && colors.cols() != points.cols()) {
    throw std::invalid_argument("WritePointCloudPly: " + std::to_string(colors.cols()) + " colours for " +
                                std::to_string(points.cols()) + " points");
  }
  WritePly(path, points, colors, Eigen::Matrix3Xi());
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
