// File helpers. Every result file is written under a temporary name in its
// destination folder and renamed when complete, so an interrupted run never
// leaves a truncated file under the final name.
#pragma once

#include <cstddef>
#include <filesystem>
#include <functional>
#include <stdexcept>
#include <string>
#include <string_view>
#include <vector>

#include <opencv2/core/mat.hpp>

namespace gcasp {

// A result file could not be written (a full disk, no permission, an I/O
// error). what() names the file and the reason, e.g. "cannot write
// OUT/frame/result.json: No space left on device". Commands stop on it
// instead of going on with the next frame, which would fail the same way.
class FileWriteError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// Throws FileWriteError "cannot write <path>: <strerror(error_number)>".
[[noreturn]] void ThrowWriteError(const std::filesystem::path& path, int error_number);

// A file written through write(2) with a buffer, for the writers of
// WriteAtomically: unlike std::ofstream it keeps the errno of the first
// failed write or close, so that the error says why. Errors name
// `reported_path` (the final name, not the temporary one).
class FileSink {
 public:
  // Creates (truncates) `path`. Throws FileWriteError.
  FileSink(const std::filesystem::path& path, const std::filesystem::path& reported_path);
  ~FileSink();
  FileSink(const FileSink&) = delete;
  FileSink& operator=(const FileSink&) = delete;

  // Appends bytes. Throws FileWriteError.
  void Write(const void* data, size_t size);
  void Write(std::string_view bytes) { Write(bytes.data(), bytes.size()); }
  // Writes what is buffered and closes the file. Throws FileWriteError; a
  // sink destroyed without Close() closes the file and reports nothing.
  void Close();

 private:
  static constexpr size_t kBufferSize = size_t{1} << 20;
  void Flush();
  void WriteAll(const char* data, size_t size);

  int fd_ = -1;
  std::filesystem::path reported_path_;
  std::string buffer_;
};

// Calls `write(temporary_path)` and renames the temporary file to `path`.
// The temporary path keeps `path`'s extension (writers that pick the format
// by extension work). Creates missing parent folders. If `write` throws or
// leaves no file, the temporary is removed and the exception propagates.
void WriteAtomically(const std::filesystem::path& path, const std::function<void(const std::filesystem::path&)>& write);

// Removes the temporaries that WriteAtomically leaves in `dir` (not its
// subfolders) when its process is killed while writing: the files named
// ".<stem>.tmp<pid>-<n><extension>" whose stem starts with `stem_prefix`.
// Call it only while holding the lock of the unit of work that writes these
// files (file_lock.h), so that no live writer's temporary goes. Returns how
// many were removed; a missing `dir` has none.
int RemoveStaleTemporaries(const std::filesystem::path& dir, const std::string& stem_prefix = "");

// Writes `contents` to `path` atomically. Throws FileWriteError naming the
// file and the reason on failure.
void WriteTextAtomically(const std::filesystem::path& path, std::string_view contents);

// Writes an image with OpenCV (format from the extension, cv::imwrite
// `params` such as {cv::IMWRITE_PNG_COMPRESSION, 1}) atomically: encoded in
// memory (cv::imwrite does not report a short write), then written as above.
void WriteImageAtomically(const std::filesystem::path& path, const cv::Mat& image, const std::vector<int>& params = {});

// Reads a whole file. Throws std::runtime_error naming the file.
std::string ReadTextFile(const std::filesystem::path& path);

// The SHA-256 of a file's bytes as 64 lower-case hex digits (OpenSSL).
// Throws std::runtime_error naming the file when it cannot be read.
std::string Sha256OfFile(const std::filesystem::path& path);

}  // namespace gcasp
