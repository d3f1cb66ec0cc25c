#include "gcasp/core/file_util.h"

#include <fcntl.h>
#include <unistd.h>

#include <atomic>
#include <cctype>
#include <cerrno>
#include <cstring>
#include <fstream>
#include <memory>
#include <sstream>
#include <stdexcept>

#include <openssl/evp.h>
#include <opencv2/imgcodecs.hpp>

namespace gcasp {
namespace fs = std::filesystem;

void ThrowWriteError(const fs::path& path, int error_number) {
  throw FileWriteError("cannot write " + path.string() + ": " +
                       (error_number != 0 ? std::strerror(error_number) : "I/O error"));
}

FileSink::FileSink(const fs::path& path, const fs::path& reported_path) : reported_path_(reported_path) {
  fd_ = ::open(path.c_str(), O_WRONLY | O_CREAT | O_TRUNC | O_CLOEXEC, 0644);
  if (fd_ < 0) ThrowWriteError(reported_path_, errno);
  buffer_.reserve(kBufferSize);
}

FileSink::~FileSink() {
  if (fd_ >= 0) ::close(fd_);
}

void FileSink::Write(const void* data, size_t size) {
  if (fd_ < 0) throw std::logic_error("FileSink::Write after Close: " + reported_path_.string());
  if (buffer_.size() + size > kBufferSize) Flush();
  if (size >= kBufferSize) {
    WriteAll(static_cast<const char*>(data), size);
  } else {
    buffer_.append(static_cast<const char*>(data), size);
  }
}

void FileSink::Flush() {
  WriteAll(buffer_.data(), buffer_.size());
  buffer_.clear();
}

void FileSink::WriteAll(const char* data, size_t size) {
  size_t done = 0;
  while (done < size) {
    const ssize_t n = ::write(fd_, data + done, size - done);
    if (n < 0 && errno == EINTR) continue;
    // write(2) returning 0 for a non-empty buffer means no room was left.
    if (n <= 0) ThrowWriteError(reported_path_, n < 0 ? errno : ENOSPC);
    done += static_cast<size_t>(n);
  }
}

void FileSink::Close() {
  Flush();
  const int fd = fd_;
  fd_ = -1;
  if (::close(fd) != 0) ThrowWriteError(reported_path_, errno);
}

void WriteAtomically(const fs::path& path, const std::function<void(const fs::path&)>& write) {
  static std::atomic<int> counter{0};
  if (path.has_parent_path()) {
    std::error_code error;
    fs::create_directories(path.parent_path(), error);
    if (error) ThrowWriteError(path, error.value());
  }
  // Appended piece by piece: GCC 12 warns (-Wrestrict, falsely) on "." + std::string.
  std::string name = ".";
  name += path.stem().string();
  name += ".tmp" + std::to_string(::getpid()) + "-" + std::to_string(counter++);
  name += path.extension().string();
  const fs::path temporary = path.parent_path() / name;
  try {
    write(temporary);
    if (!fs::exists(temporary)) {
      throw std::runtime_error("writing " + path.string() + " produced no file");
    }
    std::error_code error;
    fs::rename(temporary, path, error);
    if (error) ThrowWriteError(path, error.value());
  } catch (...) {
    std::error_code ignored;
    fs::remove(temporary, ignored);
    throw;
  }
}

int RemoveStaleTemporaries(const fs::path& dir, const std::string& stem_prefix) {
  std::error_code error;
  if (!fs::is_directory(dir, error)) return 0;
  int removed = 0;
  for (const fs::directory_entry& entry : fs::directory_iterator(dir)) {
    const std::string name = entry.path().filename().string();
    if (name.size() < 2 || name[0] != '.' || name.compare(1, stem_prefix.size(), stem_prefix) != 0) continue;
    const size_t tmp = name.rfind(".tmp");
    if (tmp == std::string::npos || tmp + 4 >= name.size() ||
        !std::isdigit(static_cast<unsigned char>(name[tmp + 4])) || !entry.is_regular_file(error)) {
      continue;
    }
    if (fs::remove(entry.path(), error)) ++removed;
  }
  return removed;
}

void WriteTextAtomically(const fs::path& path, std::string_view contents) {
  WriteAtomically(path, [&](const fs::path& temporary) {
    FileSink out(temporary, path);
    out.Write(contents);
    out.Close();
  });
}

void WriteImageAtomically(const fs::path& path, const cv::Mat& image, const std::vector<int>& params) {
  std::vector<uchar> bytes;
  bool encoded = false;
  try {
    encoded = cv::imencode(path.extension().string(), image, bytes, params);
  } catch (const cv::Exception& e) {
    throw std::runtime_error("OpenCV could not encode image " + path.string() + ": " + e.what());
  }
  if (!encoded) throw std::runtime_error("OpenCV could not encode image " + path.string());
  WriteTextAtomically(path, std::string_view(reinterpret_cast<const char*>(bytes.data()), bytes.size()));
}

std::string ReadTextFile(const fs::path& path) {
  if (fs::is_directory(path)) throw std::runtime_error(path.string() + ": is a folder, not a file");
  std::ifstream in(path, std::ios::binary);
  if (!in) throw std::runtime_error(path.string() + ": cannot open file (" + std::strerror(errno) + ")");
  std::ostringstream buffer;
  buffer << in.rdbuf();
  if (in.bad()) throw std::runtime_error(path.string() + ": read error");
  return buffer.str();
}

std::string Sha256OfFile(const std::filesystem::path& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw std::runtime_error(path.string() + ": cannot open for reading");
  std::unique_ptr<EVP_MD_CTX, decltype(&EVP_MD_CTX_free)> ctx(EVP_MD_CTX_new(), &EVP_MD_CTX_free);
  if (!ctx || EVP_DigestInit_ex(ctx.get(), EVP_sha256(), nullptr) != 1) {
    throw std::runtime_error("Sha256OfFile: OpenSSL could not start SHA-256");
  }
  std::vector<char> buffer(1 << 20);
  while (in) {
    in.read(buffer.data(), static_cast<std::streamsize>(buffer.size()));
    if (in.gcount() > 0) EVP_DigestUpdate(ctx.get(), buffer.data(), static_cast<size_t>(in.gcount()));
  }
  if (in.bad()) throw std::runtime_error(path.string() + ": read error");
  unsigned char digest[EVP_MAX_MD_SIZE];
  unsigned int length = 0;
  EVP_DigestFinal_ex(ctx.get(), digest, &length);
  static const char* kHex = "0123456789abcdef";
  std::string hex;
  for (unsigned int i = 0; i < length; ++i) {
    hex += kHex[digest[i] >> 4];
    hex += kHex[digest[i] & 15];
  }
  return hex;
}

}  // namespace gcasp
