#include "gcasp/core/output_path.h"

#include <algorithm>
#include <array>
#include <cctype>
#include <string_view>

namespace gcasp {
namespace {

// The files and folders a run writes itself, in the output folder and in
// each frame's folder (reconstruct.h, reconstruct_report.h, render_qa.h,
// fuse.h).
constexpr std::array<std::string_view, 15> kReservedNames = {
    "summary.json", "predictions.json",   "index.html",   "report",    "run.json",
    "objects",      "result.json",        "scene.glb",    "scene.ply", "scene.glb.js",
    "overlay.png",  "depth_residual.png", "capture.json", "fused",     "scene.json"};

void AppendHex(unsigned char c, std::string& out) {
  static const char* kHex = "0123456789ABCDEF";
  out += '%';
  out += kHex[c >> 4];
  out += kHex[c & 15];
}

bool IsSafeByte(unsigned char c) {
  return std::isalnum(c) || c == '-' || c == '_' || c == '.' || c == '+' || c == ',' || c == '=' || c == '@';
}

bool IsReserved(const std::string& part) {
  std::string lower = part;
  std::transform(lower.begin(), lower.end(), lower.begin(), [](unsigned char c) { return std::tolower(c); });
  return std::find(kReservedNames.begin(), kReservedNames.end(), lower) != kReservedNames.end();
}

std::string EncodePart(const std::string& part) {
  if (part.empty()) return "%";
  std::string out;
  for (size_t i = 0; i < part.size(); ++i) {
    const auto c = static_cast<unsigned char>(part[i]);
    const bool escape = !IsSafeByte(c) || (i == 0 && (c == '.' || IsReserved(part)));
    if (escape) {
      AppendHex(c, out);
    } else {
      out += static_cast<char>(c);
    }
  }
  return out;
}

}  // namespace

std::filesystem::path FrameOutputPath(const std::string& frame_name) {
  std::filesystem::path path;
  size_t start = 0;
  while (true) {
    const size_t slash = frame_name.find('/', start);
    path /= EncodePart(frame_name.substr(start, slash == std::string::npos ? std::string::npos : slash - start));
    if (slash == std::string::npos) break;
    start = slash + 1;
  }
  return path;
}

std::string UrlEncodePath(const std::string& path) {
  std::string out;
  for (const char ch : path) {
    const auto c = static_cast<unsigned char>(ch);
    if (std::isalnum(c) || c == '-' || c == '_' || c == '.' || c == '~' || c == '/') {
      out += ch;
    } else {
      AppendHex(c, out);
    }
  }
  return out;
}

}  // namespace gcasp
