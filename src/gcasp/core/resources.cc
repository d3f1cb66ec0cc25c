#include "gcasp/core/resources.h"

#include <cstdlib>
#include <system_error>

namespace gcasp {
namespace fs = std::filesystem;

fs::path AssetsDir() {
  if (const char* env = std::getenv("GCASP_ASSETS"); env && *env) return fs::path(env);
  std::error_code error;
  const fs::path exe = fs::read_symlink("/proc/self/exe", error);
  if (!error) {
    const fs::path bin = exe.parent_path();
    for (const fs::path& candidate : {bin / ".." / ".." / "assets", bin / ".." / "share" / "gcasp" / "assets"}) {
      if (fs::is_directory(candidate / "models", error)) return candidate.lexically_normal();
    }
  }
  return "assets";
}

fs::path DefaultShapeModelsRoot() { return AssetsDir() / "models" / "shape"; }
fs::path DefaultSegmentationModelDir() { return AssetsDir() / "models" / "segment"; }
fs::path DefaultClassifierModelDir() { return AssetsDir() / "models" / "classify"; }

}  // namespace gcasp
