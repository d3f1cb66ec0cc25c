// Advisory locks on lock files (flock(2)), one per unit of work: a frame of
// `gcasp reconstruct` or `gcasp synth scenes`, a training checkpoint. So
// processes that share an output folder (Slurm shards, or two runs started
// by mistake) never write the same frame at once, while each still does the
// frames nobody else holds. The kernel releases a lock when its process
// ends, kill -9 included, so a crashed run never leaves a frame locked. A
// lock file stays in place (removing it would race with a process about to
// take it); it is empty.
#pragma once

#include <filesystem>
#include <optional>

namespace gcasp {

class FileLock {
 public:
  // Takes the lock on `path` when no other holder has it, without waiting;
  // nullopt when one does. Creates the file and its folder. Throws
  // std::runtime_error naming the file when it cannot be created or locked.
  static std::optional<FileLock> TryLock(const std::filesystem::path& path);
  // Takes the lock on `path`, waiting for another holder to release it.
  static FileLock Lock(const std::filesystem::path& path);

  FileLock(FileLock&& other) noexcept;
  FileLock& operator=(FileLock&& other) noexcept;
  FileLock(const FileLock&) = delete;
  FileLock& operator=(const FileLock&) = delete;
  // Releases the lock.
  ~FileLock();

  const std::filesystem::path& path() const { return path_; }

 private:
  FileLock(int fd, std::filesystem::path path) : fd_(fd), path_(std::move(path)) {}

  int fd_ = -1;
  std::filesystem::path path_;
};

}  // namespace gcasp
