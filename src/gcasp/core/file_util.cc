#include "gcasp/core/file_util.h"

#include <unistd.h>

#include <atomic>
#include <fstream>
#include <memory>
#include <sstream>
#include <stdexcept>

#include <openssl/evp.h>
#include <opencv2/imgcodecs.hpp>

namespace gcasp {
namespace fs = std::filesystem;

void WriteAtomically(const fs::path& path,
                     const std::function<void(const fs::path&)>& write) {
  static std::atomic<int> counter{0};
  if (path.has_parent_path()) fs::create_directories(path.parent_path());
  const fs::path temporary =
      path.parent_path() / ("." + path.stem().string() + ".tmp" +
                            std::to_string(::getpid()) + "-" +
                            std::to_string(counter++) + path.extension().string());
  try {
    write(temporary);
    if (!fs::exists(temporary)) {
      throw std::runtime_error("writing " + path.string() + " produced no file");
    }
    fs::rename(temporary, path);
  } catch (...) {
    std::error_code ignored;
    fs::remove(temporary, ignored);
    throw;
  }
}

void WriteTextAtomically(const fs::path& path, std::string_view contents) {
  WriteAtomically(path, [&](const fs::path& temporary) {
    std::ofstream out(temporary, std::ios::binary);
    if (!out) throw std::runtime_error("cannot open " + temporary.string() + " for writing");
    out.write(contents.data(), static_cast<std::streamsize>(contents.size()));
    out.close();
    if (!out) throw std::runtime_error("error writing " + path.string());
  });
}

void WriteImageAtomically(const fs::path& path, const cv::Mat& image, const std::vector<int>& params) {
  WriteAtomically(path, [&](const fs::path& temporary) {
    if (!cv::imwrite(temporary.string(), image, params)) {
      throw std::runtime_error("OpenCV could not write image " + path.string());
    }
  });
}

std::string ReadTextFile(const fs::path& path) {
  if (fs::is_directory(path)) throw std::runtime_error(path.string() + ": is a folder, not a file");
  std::ifstream in(path, std::ios::binary);
  if (!in) throw std::runtime_error(path.string() + ": cannot open file");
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
