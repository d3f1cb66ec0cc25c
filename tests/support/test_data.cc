#include "support/test_data.h"

#include <cstdlib>
#include <random>

namespace gcasp::testing {

std::optional<std::filesystem::path> SharedDir() {
  if (const char* env = std::getenv("GCASP_SHARED_DIR"); env != nullptr && *env != '\0') {
    if (std::filesystem::is_directory(env)) return std::filesystem::path(env);
    return std::nullopt;
  }
  for (const char* candidate : {"../shared", "../../shared"}) {
    if (std::filesystem::is_directory(candidate)) return std::filesystem::canonical(candidate);
  }
  return std::nullopt;
}

std::filesystem::path MakeTempDir(const std::string& name) {
  const auto dir =
      std::filesystem::temp_directory_path() / ("gcasp_test_" + name + "_" + std::to_string(std::random_device{}()));
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);
  return dir;
}

}  // namespace gcasp::testing
