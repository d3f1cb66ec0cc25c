// Mesh import (mesh/mesh_io.h: ReadMesh, assimp): the first byte picks the extension (assimp chooses the
// importer by it), the rest is the file.
#include <array>
#include <cstdint>

#include "fuzz_util.h"
#include "gcasp/mesh/mesh_io.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  if (size < 1) return 0;
  static constexpr std::array<const char*, 6> kExtensions = {".obj", ".ply", ".gltf", ".glb", ".off", ".stl"};
  const std::filesystem::path path =
      gcasp::fuzz::ScratchDir() / (std::string("mesh") + kExtensions[data[0] % kExtensions.size()]);
  gcasp::fuzz::WriteFile(path, gcasp::fuzz::AsText(data + 1, size - 1));
  try {
    const gcasp::TriangleMesh mesh = gcasp::ReadMesh(path);
  } catch (const std::runtime_error& e) {
    gcasp::fuzz::CheckNamesFile(e, path);
  }
  std::filesystem::remove(path);
  return 0;
}
