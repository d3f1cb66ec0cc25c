#include "gcasp/io/dataset.h"

#include <stdexcept>

#include "gcasp/io/capture.h"
#include "gcasp/io/nocs_dataset.h"

namespace gcasp {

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
  throw std::runtime_error(root.string() + ": neither a capture folder (no " +
                           CaptureDataset::kIndexFile +
                           ") nor a NOCS-layout root (no CAMERA/ or Real/)");
}

}  // namespace gcasp
