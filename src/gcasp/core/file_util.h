// File helpers. Every result file is written under a temporary name in its
// destination folder and renamed when complete, so an interrupted run never
// leaves a truncated file under the final name.
#pragma once

#include <filesystem>
#include <functional>
#include <string>
#include <string_view>
#include <vector>

#include <opencv2/core/mat.hpp>

namespace gcasp {

// Calls `write(temporary_path)` and renames the temporary file to `path`.
// The temporary path keeps `path`'s extension (writers that pick the format
// by extension work). Creates missing parent folders. If `write` throws or
// leaves no file, the temporary is removed and the exception propagates.
void WriteAtomically(const std::filesystem::path& path,
                     const std::function<void(const std::filesystem::path&)>& write);

// Writes `contents` to `path` atomically. Throws std::runtime_error naming
// the file on failure.
void WriteTextAtomically(const std::filesystem::path& path, std::string_view contents);

// Writes an image with OpenCV (format from the extension, cv::imwrite
// `params` such as {cv::IMWRITE_PNG_COMPRESSION, 1}) atomically.
void WriteImageAtomically(const std::filesystem::path& path, const cv::Mat& image,
                          const std::vector<int>& params = {});

// Reads a whole file. Throws std::runtime_error naming the file.
std::string ReadTextFile(const std::filesystem::path& path);

// The SHA-256 of a file's bytes as 64 lower-case hex digits (OpenSSL).
// Throws std::runtime_error naming the file when it cannot be read.
std::string Sha256OfFile(const std::filesystem::path& path);

}  // namespace gcasp
