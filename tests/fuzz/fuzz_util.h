// Shared by the libFuzzer targets: a scratch folder per process, writing the input to a file there, and the
// project's rule for bad input checked on every exception: std::runtime_error whose message names the file.
// Any other exception escapes the target, and libFuzzer reports it as a crash (uncaught exception -> abort).
#pragma once

#include <glog/logging.h>

#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <stdexcept>
#include <string>
#include <string_view>

namespace gcasp::fuzz {

// A fresh folder under $TMPDIR for this process, removed at exit where libFuzzer lets atexit handlers run (it
// does not after -max_total_time: scripts/run_fuzzers.sh and ctest point TMPDIR into the build folder).
inline const std::filesystem::path& ScratchDir() {
  static const std::filesystem::path dir = [] {
    std::string pattern = (std::filesystem::temp_directory_path() / "gcasp-fuzz-XXXXXX").string();
    if (mkdtemp(pattern.data()) == nullptr) {
      std::perror("mkdtemp");
      std::abort();
    }
    // Warnings about single bad instances would flood the fuzzer's output.
    FLAGS_minloglevel = google::GLOG_ERROR;
    std::atexit([] { std::filesystem::remove_all(ScratchDir()); });
    return std::filesystem::path(pattern);
  }();
  return dir;
}

inline void WriteFile(const std::filesystem::path& path, std::string_view bytes) {
  std::filesystem::create_directories(path.parent_path());
  std::ofstream out(path, std::ios::binary | std::ios::trunc);
  out.write(bytes.data(), static_cast<std::streamsize>(bytes.size()));
  if (!out) {
    std::perror(path.c_str());
    std::abort();
  }
}

inline std::string_view AsText(const uint8_t* data, size_t size) { return {reinterpret_cast<const char*>(data), size}; }

// Bad input must give a std::runtime_error naming `expected` (a file or the folder of the files read).
inline void CheckNamesFile(const std::runtime_error& e, const std::filesystem::path& expected) {
  if (std::string_view(e.what()).find(expected.string()) == std::string_view::npos) {
    std::fprintf(stderr, "exception does not name %s: %s\n", expected.c_str(), e.what());
    std::abort();
  }
}

}  // namespace gcasp::fuzz
