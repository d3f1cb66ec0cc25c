#include "gcasp/shape/training_checkpoint.h"

#include <cerrno>
#include <fstream>
#include <optional>
#include <stdexcept>

#include "gcasp/core/file_util.h"

namespace gcasp {
namespace fs = std::filesystem;

void SaveArchiveAtomically(const fs::path& path, torch::serialize::OutputArchive& archive) {
  WriteAtomically(path, [&](const fs::path& temporary) {
    FileSink out(temporary, path);
    archive.save_to([&out](const void* data, size_t size) -> size_t {
      out.Write(data, size);
      return size;
    });
    out.Close();
  });
}

FileLock LockTrainingCheckpoint(const fs::path& checkpoint) {
  const fs::path lock_path = checkpoint.string() + ".lock";
  std::optional<FileLock> lock = FileLock::TryLock(lock_path);
  if (!lock) {
    throw std::runtime_error(lock_path.string() + " is held: another process is training with the checkpoint " +
                             checkpoint.string() + "; wait for it to end or pass another --checkpoint");
  }
  RemoveStaleTemporaries(checkpoint.parent_path().empty() ? fs::path(".") : checkpoint.parent_path(),
                         checkpoint.stem().string() + ".tmp");
  return std::move(*lock);
}

void SaveTrainingCheckpoint(const fs::path& path, const CheckpointTensors& tensors, torch::optim::Optimizer& optimizer,
                            int64_t options_key, const std::string& counter_name, int64_t counter, double seconds) {
  torch::serialize::OutputArchive archive;
  for (const auto& [name, tensor] : tensors) archive.write("model." + name, tensor.detach());
  torch::serialize::OutputArchive optimizer_archive;
  optimizer.save(optimizer_archive);
  archive.write("optimizer", optimizer_archive);
  archive.write("options_key", torch::tensor({options_key}, torch::kInt64));
  archive.write(counter_name, torch::tensor({counter}, torch::kInt64));
  archive.write("seconds", torch::tensor({seconds}, torch::kFloat64));
  SaveArchiveAtomically(path, archive);
}

std::pair<int64_t, double> LoadTrainingCheckpoint(const fs::path& path, const CheckpointTensors& tensors,
                                                  torch::optim::Optimizer& optimizer, int64_t options_key,
                                                  const std::string& counter_name) {
  torch::serialize::InputArchive archive;
  try {
    archive.load_from(path.string());
  } catch (const c10::Error& e) {
    throw std::runtime_error(path.string() + ": not a training checkpoint: " + e.what_without_backtrace());
  }
  torch::Tensor stored_key, counter, seconds;
  if (!archive.try_read("options_key", stored_key) || !archive.try_read(counter_name, counter) ||
      !archive.try_read("seconds", seconds)) {
    throw std::runtime_error(path.string() + ": not a training checkpoint of this kind (no " + counter_name + ")");
  }
  if (stored_key.item<int64_t>() != options_key) {
    throw std::runtime_error(path.string() +
                             ": checkpoint of other training options or data; remove it or pass the options it was "
                             "made with");
  }
  torch::NoGradGuard no_grad;
  for (const auto& [name, tensor] : tensors) {
    torch::Tensor stored;
    if (!archive.try_read("model." + name, stored) || stored.sizes() != tensor.sizes()) {
      throw std::runtime_error(path.string() + ": tensor '" + name + "' missing or of another shape");
    }
    tensor.copy_(stored);
  }
  torch::serialize::InputArchive optimizer_archive;
  archive.read("optimizer", optimizer_archive);
  optimizer.load(optimizer_archive);
  return {counter.item<int64_t>(), seconds.item<double>()};
}

int64_t TrainingOptionsKey(std::string_view options_json) {
  uint64_t hash = 1469598103934665603ull;  // FNV-1a
  for (const unsigned char c : options_json) hash = (hash ^ c) * 1099511628211ull;
  return static_cast<int64_t>(hash >> 1);
}

void AppendTrainingLog(const std::filesystem::path& path, std::string_view line) {
  if (path.has_parent_path()) std::filesystem::create_directories(path.parent_path());
  std::ofstream out(path, std::ios::app);
  out << line << "\n";
  out.close();
  if (!out) ThrowWriteError(path, errno);
}

}  // namespace gcasp
