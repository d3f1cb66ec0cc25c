// A JSON file read with errors that name it. Header-only, as json_number.h: the modules that read JSON link
// nlohmann_json themselves (core does not).
#pragma once

#include <filesystem>
#include <nlohmann/json.hpp>
#include <stdexcept>
#include <string>

#include "gcasp/core/file_util.h"

namespace gcasp {

// The JSON value of the file at `path`. Throws std::runtime_error "<path>: invalid JSON: <the parser's message>"
// (a number beyond a double's range included), or ReadTextFile's error naming the file where it cannot be read.
inline nlohmann::json ParseJsonFile(const std::filesystem::path& path, const std::string& text);

inline nlohmann::json ReadJsonFile(const std::filesystem::path& path) { return ParseJsonFile(path, ReadTextFile(path)); }

// The JSON value of `text`, the contents of the file at `path` (for a reader that keeps the text too). Throws as
// ReadJsonFile does.
inline nlohmann::json ParseJsonFile(const std::filesystem::path& path, const std::string& text) {
  try {
    return nlohmann::json::parse(text);
  } catch (const nlohmann::json::exception& e) {  // parse_error, or out_of_range for a number beyond a double
    throw std::runtime_error(path.string() + ": invalid JSON: " + e.what());
  }
}

}  // namespace gcasp
