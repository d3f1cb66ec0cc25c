#include "gcasp/io/dataset.h"

#include <stdexcept>

#include "gcasp/core/file_util.h"
#include "gcasp/io/capture.h"
#include "gcasp/io/nocs_dataset.h"

namespace gcasp {

std::string FilesFingerprint(const std::vector<std::filesystem::path>& files) {
  std::string text;
  for (const std::filesystem::path& file : files) {
    std::string hash = "missing";
    std::error_code error;
    if (std::filesystem::is_regular_file(file, error)) {
      try {
        hash = Sha256OfFile(file);
      } catch (const std::runtime_error&) {
        hash = "unreadable";
      }
    }
    text += file.filename().string() + " " + hash + "\n";
  }
  return text;
}

std::unique_ptr<Dataset> OpenDataset(const std::filesystem::path& root, const NocsReadOptions& nocs) {
  if (!std::filesystem::is_directory(root)) {
    throw std::runtime_error(root.string() + ": not a folder");
  }
  if (std::filesystem::exists(root / CaptureDataset::kIndexFile)) {
    return std::make_unique<CaptureDataset>(root);
  }
  if (std::filesystem::is_directory(root / "CAMERA") || std::filesystem::is_directory(root / "Real")) {
    return std::make_unique<NocsDataset>(root, nocs);
  }
  throw std::runtime_error(root.string() + ": neither a capture folder (no " + CaptureDataset::kIndexFile +
                           ") nor a NOCS-layout root (no CAMERA/ or Real/)");
}

}  // namespace gcasp
