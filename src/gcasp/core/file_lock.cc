#include "gcasp/core/file_lock.h"

#include <fcntl.h>
#include <sys/file.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <stdexcept>
#include <string>

#include "gcasp/core/file_util.h"

namespace gcasp {
namespace fs = std::filesystem;

namespace {

// Opens (creating) the lock file and takes flock(2) with `operation`;
// returns -1 when the lock is held elsewhere (LOCK_NB only).
int OpenAndLock(const fs::path& path, int operation) {
  std::error_code error;
  if (path.has_parent_path()) fs::create_directories(path.parent_path(), error);
  if (error) ThrowWriteError(path, error.value());
  const int fd = ::open(path.c_str(), O_RDWR | O_CREAT | O_CLOEXEC, 0644);
  if (fd < 0) ThrowWriteError(path, errno);
  while (::flock(fd, operation) != 0) {
    const int e = errno;
    if (e == EINTR) continue;
    ::close(fd);
    if (e == EWOULDBLOCK) return -1;
    throw std::runtime_error("cannot lock " + path.string() + ": " + std::strerror(e));
  }
  return fd;
}

}  // namespace

std::optional<FileLock> FileLock::TryLock(const fs::path& path) {
  const int fd = OpenAndLock(path, LOCK_EX | LOCK_NB);
  if (fd < 0) return std::nullopt;
  return FileLock(fd, path);
}

FileLock FileLock::Lock(const fs::path& path) { return FileLock(OpenAndLock(path, LOCK_EX), path); }

FileLock::FileLock(FileLock&& other) noexcept : fd_(other.fd_), path_(std::move(other.path_)) { other.fd_ = -1; }

FileLock& FileLock::operator=(FileLock&& other) noexcept {
  if (this != &other) {
    if (fd_ >= 0) ::close(fd_);
    fd_ = other.fd_;
    path_ = std::move(other.path_);
    other.fd_ = -1;
  }
  return *this;
}

// Closing the descriptor releases the flock.
FileLock::~FileLock() {
  if (fd_ >= 0) ::close(fd_);
}

}  // namespace gcasp
