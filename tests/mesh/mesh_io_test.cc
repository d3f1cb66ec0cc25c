#include "gcasp/mesh/mesh_io.h"

#include <algorithm>
#include <array>
#include <cstring>
#include <fstream>
#include <iterator>
#include <set>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "gcasp/mesh/mesh_check.h"
#include "mesh/mesh_fixtures.h"
#include "support/test_data.h"

namespace gcasp {
namespace {

namespace fs = std::filesystem;
using testing::BoxMesh;
using testing::IcoSphere;
using testing::UnitCube;

std::string ReadBytes(const fs::path& path) {
  std::ifstream in(path, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

void WriteBytes(const fs::path& path, const std::string& bytes) {
  std::ofstream out(path, std::ios::binary);
  out << bytes;
}

// A cube placed off the axes, with distinct colours per vertex.
TriangleMesh ColouredBox() {
  TriangleMesh mesh = BoxMesh(Eigen::Vector3d(-0.123456, 0.5, 1.25), Eigen::Vector3d(0.75, 1.987654, 2.0));
  mesh.vertex_colors.resize(3, mesh.NumVertices());
  for (int v = 0; v < mesh.NumVertices(); ++v) mesh.vertex_colors.col(v) << 255 - 30 * v, 17 * v + 1, (v * 97) % 256;
  return mesh;
}

// For each vertex of `read`, the index of the vertex of `original` at the
// same position (within `tolerance`), or -1.
std::vector<int> MatchVertices(const TriangleMesh& read, const TriangleMesh& original, double tolerance) {
  std::vector<int> match(read.NumVertices(), -1);
  for (int v = 0; v < read.NumVertices(); ++v) {
    for (int w = 0; w < original.NumVertices(); ++w) {
      if ((read.vertices.col(v) - original.vertices.col(w)).cwiseAbs().maxCoeff() <= tolerance) {
        match[v] = w;
        break;
      }
    }
  }
  return match;
}

// Faces as sets of original vertex indices, each rotated so that the
// smallest index is first (keeps the orientation, ignores the start).
std::multiset<std::array<int, 3>> CanonicalFaces(const Eigen::Matrix3Xi& faces, const std::vector<int>* map) {
  std::multiset<std::array<int, 3>> out;
  for (Eigen::Index f = 0; f < faces.cols(); ++f) {
    std::array<int, 3> face;
    for (int k = 0; k < 3; ++k) face[k] = map ? (*map)[faces(k, f)] : faces(k, f);
    std::rotate(face.begin(), std::min_element(face.begin(), face.end()), face.end());
    out.insert(face);
  }
  return out;
}

// The round trip keeps every position (to the format's precision) and every
// face with its orientation; assimp may join or reorder vertices.
void ExpectSameMesh(const TriangleMesh& read, const TriangleMesh& original, double tolerance) {
  ASSERT_EQ(read.NumFaces(), original.NumFaces());
  const std::vector<int> match = MatchVertices(read, original, tolerance);
  for (int v = 0; v < read.NumVertices(); ++v) {
    ASSERT_GE(match[v], 0) << "read vertex " << v << " (" << read.vertices.col(v).transpose()
                           << ") matches no original vertex within " << tolerance;
  }
  EXPECT_EQ(CanonicalFaces(read.faces, &match), CanonicalFaces(original.faces, nullptr));
  EXPECT_NEAR(read.SignedVolume(), original.SignedVolume(), 1e-5 * std::abs(original.SignedVolume()));
}

// Writes the file of the mesh fuzzer's corpus (tests/fuzz/corpus/mesh) `name` as `path`, without its first byte
// (the fuzzer's choice of extension).
void WriteCorpusInput(const std::string& name, const fs::path& path) {
  std::ifstream in(fs::path(GCASP_SOURCE_DIR) / "tests/fuzz/corpus/mesh" / name, std::ios::binary);
  const std::string bytes{std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
  WriteBytes(path, bytes.substr(1));
}

template <typename F>
std::string ThrownMessage(F&& f) {
  try {
    f();
  } catch (const std::runtime_error& e) {
    return e.what();
  }
  return "<no std::runtime_error thrown>";
}

class MeshIo : public ::testing::Test {
 protected:
  void SetUp() override { dir_ = gcasp::testing::MakeTempDir("mesh_io"); }
  void TearDown() override { fs::remove_all(dir_); }
  fs::path dir_;
};

TEST_F(MeshIo, ObjRoundTrip) {
  const TriangleMesh original = ColouredBox();
  const fs::path path = dir_ / "box.obj";
  WriteMeshObj(path, original);
  const TriangleMesh read = ReadMesh(path);
  // 6 decimals: every coordinate within half a unit of the 6th decimal.
  ExpectSameMesh(read, original, 5e-7 + 1e-12);
  EXPECT_EQ(read.NumVertices(), 8);         // assimp joins the per-corner copies
  EXPECT_EQ(read.vertex_colors.cols(), 0);  // OBJ holds no colours
  EXPECT_TRUE(CheckMesh(read).Watertight());
}

TEST_F(MeshIo, ObjTextFormat) {
  TriangleMesh mesh;
  mesh.vertices.resize(3, 3);
  mesh.vertices << 0.1234564, 1.0, 0.0,  //
      -2.5, 0.0, 1.0,                    //
      1e-7, 0.0, 0.0;
  mesh.faces.resize(3, 1);
  mesh.faces << 0, 1, 2;
  const fs::path path = dir_ / "tri.obj";
  WriteMeshObj(path, mesh);
  EXPECT_EQ(ReadBytes(path),
            "# written by gcasp\nv 0.123456 -2.500000 0.000000\nv 1.000000 0.000000 0.000000\n"
            "v 0.000000 1.000000 0.000000\nf 1 2 3\n");
}

TEST_F(MeshIo, APointCloudPlyHoldsItsPointsAndColoursAndNoFaces) {
  Eigen::Matrix3Xd points(3, 2);
  points << 0.5, -1.0, 0.25, 2.0, 0.0, 1e-3;
  Eigen::Matrix<uint8_t, 3, Eigen::Dynamic> colors(3, 2);
  colors << 255, 0, 10, 20, 30, 40;
  const fs::path path = dir_ / "cloud.ply";
  WritePointCloudPly(path, points, colors);
  const std::string header =
      "ply\nformat binary_little_endian 1.0\ncomment written by gcasp\nelement vertex 2\n"
      "property float x\nproperty float y\nproperty float z\n"
      "property uchar red\nproperty uchar green\nproperty uchar blue\nend_header\n";
  const std::string bytes = ReadBytes(path);
  ASSERT_EQ(bytes.size(), header.size() + 2 * 15);
  EXPECT_EQ(bytes.substr(0, header.size()), header);
  float xyz[3];
  std::memcpy(xyz, bytes.data() + header.size() + 15, sizeof(xyz));
  EXPECT_EQ(Eigen::Vector3f(xyz[0], xyz[1], xyz[2]), points.col(1).cast<float>());
  EXPECT_EQ(static_cast<uint8_t>(bytes[header.size() + 15 + 12]), 0);
  EXPECT_EQ(static_cast<uint8_t>(bytes[header.size() + 15 + 14]), 40);
  WritePointCloudPly(path, points);
  EXPECT_EQ(fs::file_size(path), ReadBytes(path).find("end_header\n") + 11 + 2 * 12);
  EXPECT_THROW(WritePointCloudPly(path, points, colors.leftCols(1)), std::invalid_argument);
}

TEST_F(MeshIo, PlyRoundTripKeepsColoursAndPositions) {
  const TriangleMesh original = ColouredBox();
  const fs::path path = dir_ / "box.ply";
  WriteMeshPly(path, original);
  const TriangleMesh read = ReadMesh(path);
  // float32 on disk: relative rounding 2^-24 of coordinates below 2.
  ExpectSameMesh(read, original, 2.0 * std::ldexp(1.0, -24));
  ASSERT_EQ(read.vertex_colors.cols(), read.NumVertices());
  const std::vector<int> match = MatchVertices(read, original, 1e-6);
  for (int v = 0; v < read.NumVertices(); ++v) {
    EXPECT_EQ(read.vertex_colors.col(v), original.vertex_colors.col(match[v])) << "vertex " << v;
  }
}

TEST_F(MeshIo, PlyBytesAreTheDocumentedBinaryLayout) {
  const TriangleMesh original = ColouredBox();
  const fs::path path = dir_ / "box.ply";
  WriteMeshPly(path, original);
  const std::string bytes = ReadBytes(path);
  const std::string header =
      "ply\nformat binary_little_endian 1.0\ncomment written by gcasp\nelement vertex 8\n"
      "property float x\nproperty float y\nproperty float z\n"
      "property uchar red\nproperty uchar green\nproperty uchar blue\n"
      "element face 12\nproperty list uchar int vertex_indices\nend_header\n";
  ASSERT_EQ(bytes.substr(0, header.size()), header);
  ASSERT_EQ(bytes.size(), header.size() + 8 * (12 + 3) + 12 * (1 + 12));
  const char* p = bytes.data() + header.size();
  for (int v = 0; v < 8; ++v) {
    float xyz[3];
    std::memcpy(xyz, p, 12);
    p += 12;
    for (int a = 0; a < 3; ++a) EXPECT_EQ(xyz[a], static_cast<float>(original.vertices(a, v)));
    for (int c = 0; c < 3; ++c) EXPECT_EQ(static_cast<uint8_t>(*p++), original.vertex_colors(c, v));
  }
  for (int f = 0; f < 12; ++f) {
    EXPECT_EQ(static_cast<uint8_t>(*p++), 3);
    int32_t idx[3];
    std::memcpy(idx, p, 12);
    p += 12;
    for (int k = 0; k < 3; ++k) EXPECT_EQ(idx[k], original.faces(k, f));
  }
}

TEST_F(MeshIo, PlyWithoutColours) {
  const TriangleMesh original = IcoSphere(0.4, 2, Eigen::Vector3d(0.1, -0.2, 0.3));
  const fs::path path = dir_ / "sphere.ply";
  WriteMeshPly(path, original);
  const std::string bytes = ReadBytes(path);
  EXPECT_EQ(bytes.find("red"), std::string::npos);
  EXPECT_NE(bytes.find("element vertex 162\n"), std::string::npos);
  EXPECT_NE(bytes.find("element face 320\n"), std::string::npos);
  const TriangleMesh read = ReadMesh(path);
  EXPECT_EQ(read.vertex_colors.cols(), 0);
  ExpectSameMesh(read, original, std::ldexp(1.0, -24));
  EXPECT_EQ(read.NumVertices(), 162);
}

TEST_F(MeshIo, WritesAtomicallyAndCreatesFolders) {
  const fs::path path = dir_ / "a" / "b" / "box.ply";
  WriteMeshPly(path, UnitCube());
  WriteMeshObj(dir_ / "a" / "b" / "box.obj", UnitCube());
  std::vector<std::string> names;
  for (const auto& entry : fs::directory_iterator(dir_ / "a" / "b")) names.push_back(entry.path().filename());
  std::sort(names.begin(), names.end());
  EXPECT_EQ(names, (std::vector<std::string>{"box.obj", "box.ply"}));  // no temporaries left
}

TEST_F(MeshIo, WritingAnInvalidMeshThrows) {
  TriangleMesh mesh = UnitCube();
  mesh.faces(1, 1) = 8;
  EXPECT_THROW(WriteMeshPly(dir_ / "bad.ply", mesh), std::invalid_argument);
  EXPECT_THROW(WriteMeshObj(dir_ / "bad.obj", mesh), std::invalid_argument);
  EXPECT_FALSE(fs::exists(dir_ / "bad.ply"));
  EXPECT_FALSE(fs::exists(dir_ / "bad.obj"));
}

TEST_F(MeshIo, ReadTriangulatesAndMergesObjects) {
  // Two objects: a unit quad (z = 0) and a triangle (z = 1); 1-based indices.
  const fs::path path = dir_ / "two.obj";
  WriteBytes(path,
             "o quad\nv 0 0 0\nv 1 0 0\nv 1 1 0\nv 0 1 0\nf 1 2 3 4\n"
             "o tri\nv 0 0 1\nv 2 0 1\nv 0 2 1\nf 5 6 7\n");
  const TriangleMesh mesh = ReadMesh(path);
  EXPECT_EQ(mesh.NumFaces(), 3);
  EXPECT_EQ(mesh.NumVertices(), 7);
  EXPECT_NEAR(mesh.SurfaceArea(), 1.0 + 2.0, 1e-12);
  // All three faces face +z, as written.
  const Eigen::Matrix3Xd normals = mesh.FaceNormals();
  for (int f = 0; f < 3; ++f) EXPECT_NEAR(normals(2, f), 1.0, 1e-12);
}

TEST_F(MeshIo, MissingFileThrowsNamingIt) {
  const fs::path path = dir_ / "does_not_exist.obj";
  const std::string message = ThrownMessage([&] { ReadMesh(path); });
  EXPECT_NE(message.find(path.string()), std::string::npos) << message;
}

TEST_F(MeshIo, GarbageFilesThrowNamingThem) {
  const fs::path ply = dir_ / "garbage.ply";
  static const char kGarbage[] = "\x01\x02garbage\xff\xfe not a mesh";
  WriteBytes(ply, std::string(kGarbage, sizeof(kGarbage) - 1));
  std::string message = ThrownMessage([&] { ReadMesh(ply); });
  EXPECT_NE(message.find(ply.string()), std::string::npos) << message;

  const fs::path obj = dir_ / "garbage.obj";
  WriteBytes(obj, "this is not\na mesh file\n");
  message = ThrownMessage([&] { ReadMesh(obj); });
  EXPECT_NE(message.find(obj.string()), std::string::npos) << message;

  // Vertices only, no faces.
  const fs::path points = dir_ / "points.obj";
  WriteBytes(points, "v 0 0 0\nv 1 0 0\nv 0 1 0\n");
  message = ThrownMessage([&] { ReadMesh(points); });
  EXPECT_NE(message.find(points.string()), std::string::npos) << message;

  // An OBJ with a face index out of range.
  const fs::path bad_obj = dir_ / "bad_index.obj";
  WriteBytes(bad_obj, "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 9\n");
  message = ThrownMessage([&] { ReadMesh(bad_obj); });
  EXPECT_NE(message.find(bad_obj.string()), std::string::npos) << message;

  const fs::path empty = dir_ / "empty.ply";
  WriteBytes(empty, "");
  message = ThrownMessage([&] { ReadMesh(empty); });
  EXPECT_NE(message.find(empty.string()), std::string::npos) << message;
}

// BUG (src/gcasp/mesh/mesh_io.cc:22-24): ReadMesh does not pass
// aiProcess_ValidateDataStructure to assimp, whose PLY loader accepts face
// indices out of range; aiProcess_JoinIdenticalVertices then reads past the
// vertex array (valgrind: "Invalid read of size 4 ... 16 bytes after a block
// of size 12" inside libassimp) and ReadMesh returns a corrupted mesh (here
// 2 vertices and the degenerate face 0 1 0) instead of throwing. With
// aiProcess_ValidateDataStructure assimp fails with "Validation failed:
// aiMesh::mFaces[0]::mIndices[2] is out of range". The OBJ loader checks
// indices itself (see GarbageFilesThrowNamingThem).
TEST_F(MeshIo, PlyWithFaceIndexOutOfRangeThrowsNamingIt) {
  const fs::path bad_index = dir_ / "bad_index.ply";
  WriteBytes(bad_index,
             "ply\nformat ascii 1.0\nelement vertex 3\nproperty float x\nproperty float y\nproperty float z\n"
             "element face 1\nproperty list uchar int vertex_indices\nend_header\n0 0 0\n1 0 0\n0 1 0\n3 0 1 7\n");
  const std::string message = ThrownMessage([&] { ReadMesh(bad_index); });
  EXPECT_NE(message.find(bad_index.string()), std::string::npos) << message;
}

TEST_F(MeshIo, WriteToAnUnwritablePathThrowsNamingIt) {
  // A regular file where a folder is needed.
  WriteBytes(dir_ / "file", "x");
  const fs::path path = dir_ / "file" / "box.ply";
  const std::string message = ThrownMessage([&] { WriteMeshPly(path, UnitCube()); });
  EXPECT_NE(message.find((dir_ / "file").string()), std::string::npos) << message;
}

// Found with tests/fuzz/mesh_fuzzer (UBSan, on a hand-written input): a PLY vertex colour of nan was cast to uint8_t
// (undefined behaviour; UBSan aborts).
TEST_F(MeshIo, NonFiniteVertexColourThrowsNamingIt) {
  const fs::path path = dir_ / "nan_colour.ply";
  WriteBytes(path,
             "ply\nformat ascii 1.0\nelement vertex 3\nproperty float x\nproperty float y\nproperty float z\n"
             "property float red\nproperty float green\nproperty float blue\nelement face 1\n"
             "property list uchar int vertex_indices\nend_header\n0 0 0 nan 0 0\n1 0 0 0 1 0\n0 1 0 0 0 1\n3 0 1 2\n");
  const std::string message = ThrownMessage([&] { ReadMesh(path); });
  EXPECT_NE(message.find(path.string() + ": vertex 0 of mesh 0 has a non-finite colour"), std::string::npos) << message;
}

// Found by tests/fuzz/mesh_fuzzer (its own find, timeout-60730ad4...): assimp 5.2's PLY reader never returns
// when the header has no line starting with the token end_header ("end_headerq3o0 0 255 0 0", no end_header at
// all, "comment end_header"): ReadMesh hung.
TEST_F(MeshIo, PlyHeaderWithoutEndHeaderThrowsNamingIt) {
  const std::string header =
      "ply\nformat ascii 1.0\nelement vertex 3\nproperty float x\nproperty float y\nproperty float z\n"
      "element face 1\nproperty list uchar int vertex_indices\n";
  const std::string body = "0 0 0\n1 0 0\n0 1 0\n3 0 1 2\n";
  int k = 0;
  for (const std::string& bad : {"end_headerx\n", "", "comment end_header\n"}) {
    const fs::path path = dir_ / ("no_end_header_" + std::to_string(k++) + ".ply");
    WriteBytes(path, header + bad + body);
    const std::string message = ThrownMessage([&] { ReadMesh(path); });
    EXPECT_NE(message.find(path.string() + ": PLY header has no end_header line"), std::string::npos) << message;
  }
  // Trailing blanks after end_header are fine.
  const fs::path good = dir_ / "end_header_blanks.ply";
  WriteBytes(good, header + "end_header \r\n" + body);
  EXPECT_EQ(ReadMesh(good).NumFaces(), 1);
}

// Found by tests/fuzz/mesh_fuzzer (its own find, crash-f96da034...): a PLY whose header repeats properties makes
// assimp's TriangulateProcess fail an internal assertion, and Debian's assimp (built with ASSIMP_BUILD_DEBUG)
// aborts the process. The interposed aiAssertViolation (mesh_io.cc) made that an error; the header check now
// refuses this header before assimp reads it (the handler stays, for the other formats).
TEST_F(MeshIo, PlyThatTripsAnAssimpAssertionThrowsNamingIt) {
  const fs::path path = dir_ / "assimp_assertion.ply";
  static const char kBytes[] =
      "ply\nformat ascii 1.0\nelement vertex 3\nproperty float x\nproperty flo\nproperty float x\n"
      "property float y\nproperty float z\nproperty uchar red\nproperty uchar green\nproperty uchar blue\n"
      "element face 1\nproperty list uchar at y\nproperty float z\nproperty uchar red\n"
      "property uchar green\nproperty uchar blue\nelement face 1\nproperty list uchar int vertex_indices\n"
      "end_header\n0 0 0 255 0 0\n1 \n0 1 0 0 0 2\000\000\000\00055\n3 0 1 2\n";
  WriteBytes(path, std::string(kBytes, sizeof(kBytes) - 1));
  const std::string message = ThrownMessage([&] { ReadMesh(path); });
  EXPECT_EQ(message, path.string() + ": PLY header line 5: 'property flo' is not a property of a known type");
}
// Found by tests/fuzz/mesh_fuzzer in its 30-minute run (crash-cac013ed..., kept in its corpus): an ASCII PLY whose
// header holds bytes that are no PLY keyword ("property float z\x01yy", then binary junk) makes assimp 5.2 build a
// scene that its post-processing reads out of bounds (SIGBUS). The header is now checked line by line against
// the PLY grammar before assimp sees the file.
TEST_F(MeshIo, PlyHeaderOutsideThePlyGrammarThrowsNamingTheLine) {
  const fs::path path = dir_ / "bus_error.ply";
  WriteCorpusInput("regression-ply-bus-error-in-assimp", path);
  EXPECT_EQ(ThrownMessage([&] { ReadMesh(path); }),
            path.string() + ": PLY header line 6: byte 0x01 is not printable ASCII");
  const std::string start = "ply\nformat ascii 1.0\n";
  const std::string tail = "end_header\n0 0 0\n1 0 0\n0 1 0\n3 0 1 2\n";
  const std::string vertex = "element vertex 3\nproperty float x\nproperty float y\nproperty float z\n";
  const std::string face = "element face 1\nproperty list uchar int vertex_indices\n";
  const std::vector<std::pair<std::string, std::string>> bad = {
      {"ply\nformat ascii 2.0\n" + vertex + face + tail, "line 2: 'format ascii 2.0' is not a PLY 1.0 format"},
      {start + "property float x\n" + vertex + face + tail, "line 3: a property before any element"},
      {start + "element vertex 3\nproperty float x\nproperty float x\nproperty float y\nproperty float z\n" + face +
           tail,
       "line 5: property 'x' repeated"},
      {start + "element vertex -3\n" + face + tail, "line 3: 'element vertex -3' is not an element with a count"},
      {start + vertex + "element face 1\nproperty list uchar quad vertex_indices\n" + tail,
       "line 8: 'property list uchar quad vertex_indices' is not a property of a known type"},
      {start + "bogus\n" + vertex + face + tail, "line 3: 'bogus' is not a PLY header line"},
  };
  for (size_t k = 0; k < bad.size(); ++k) {
    const fs::path file = dir_ / ("bad_header_" + std::to_string(k) + ".ply");
    WriteBytes(file, bad[k].first);
    EXPECT_EQ(ThrownMessage([&] { ReadMesh(file); }), file.string() + ": PLY header " + bad[k].second);
  }
  // Comments, obj_info, CR line ends and the spec's other type names are fine.
  const fs::path good = dir_ / "good_header.ply";
  WriteBytes(good,
             "ply\r\nformat ascii 1.0\r\ncomment made by hand\nobj_info x\nelement vertex 3\n"
             "property float32 x\nproperty float32 y\nproperty double z\nelement face 1\n"
             "property list uint8 int32 vertex_indices\n" +
                 tail);
  EXPECT_EQ(ReadMesh(good).NumFaces(), 1);
}

// Found by tests/fuzz/mesh_fuzzer in the same run, once the header was checked (oom-dc757a35..., kept in its
// corpus): an ASCII PLY with a valid header and binary bytes in its body made assimp allocate 4.4 GB.
TEST_F(MeshIo, AsciiPlyWithBinaryBytesInItsBodyThrowsNamingTheOffset) {
  const fs::path path = dir_ / "ascii_body.ply";
  WriteCorpusInput("regression-ply-ascii-body-4gb-allocation", path);
  EXPECT_EQ(ThrownMessage([&] { ReadMesh(path); }),
            path.string() + ": ASCII PLY holds byte 0xff at offset 36 of its body");
}

}  // namespace
}  // namespace gcasp
