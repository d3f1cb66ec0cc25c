// A JSON file read with errors that name it. Header-only, as json_number.h: the modules that read JSON link
// nlohmann_json themselves (core does not).
#pragma once

#include <algorithm>
#include <filesystem>
#include <nlohmann/json.hpp>
#include <stdexcept>
#include <string>
#include <vector>

#include "gcasp/core/file_util.h"

namespace gcasp {

// The JSON value of the file at `path`. Throws std::runtime_error "<path>: invalid JSON: <the parser's message>"
// (a number beyond a double's range included), or ReadTextFile's error naming the file where it cannot be read.
inline nlohmann::json ParseJsonFile(const std::filesystem::path& path, const std::string& text);

inline nlohmann::json ReadJsonFile(const std::filesystem::path& path) {
  return ParseJsonFile(path, ReadTextFile(path));
}

// The JSON value of `text`, the contents of the file at `path` (for a reader that keeps the text too). Throws as
// ReadJsonFile does.
inline nlohmann::json ParseJsonFile(const std::filesystem::path& path, const std::string& text) {
  try {
    return nlohmann::json::parse(text);
  } catch (const nlohmann::json::exception& e) {  // parse_error, or out_of_range for a number beyond a double
    throw std::runtime_error(path.string() + ": invalid JSON: " + e.what());
  }
}

// The number of single-byte edits (insert, delete, replace, swap of two neighbours) that turn `a` into `b` (the
// optimal string alignment distance: "scroe" is one edit from "score").
inline size_t EditDistance(const std::string& a, const std::string& b) {
  std::vector<std::vector<size_t>> d(a.size() + 1, std::vector<size_t>(b.size() + 1));
  for (size_t i = 0; i <= a.size(); ++i) d[i][0] = i;
  for (size_t j = 0; j <= b.size(); ++j) d[0][j] = j;
  for (size_t i = 1; i <= a.size(); ++i) {
    for (size_t j = 1; j <= b.size(); ++j) {
      d[i][j] = std::min({d[i - 1][j] + 1, d[i][j - 1] + 1, d[i - 1][j - 1] + (a[i - 1] == b[j - 1] ? 0 : 1)});
      if (i > 1 && j > 1 && a[i - 1] == b[j - 2] && a[i - 2] == b[j - 1])
        d[i][j] = std::min(d[i][j], d[i - 2][j - 2] + 1);
    }
  }
  return d[a.size()][b.size()];
}

// One message per key of `object` that is not in `known`: "<where>: unknown key '<key>' (did you mean '<nearest>'?);
// it is ignored", the hint when a known key is within a third of its length in edits (or is a prefix or extension
// of it, as "depth_scale" of "depth_scale_m"). `where` names the file and the object ("capture.json frames[2]").
inline std::vector<std::string> UnknownKeyProblems(const nlohmann::json& object, const std::vector<std::string>& known,
                                                   const std::string& where) {
  std::vector<std::string> problems;
  if (!object.is_object()) return problems;
  for (const auto& [key, value] : object.items()) {
    if (std::find(known.begin(), known.end(), key) != known.end()) continue;
    std::string nearest;
    size_t best = key.size() / 3 + 1;
    for (const std::string& k : known) {
      const bool affix = key.size() >= 4 && (k.rfind(key, 0) == 0 || key.rfind(k, 0) == 0);
      const size_t d = affix ? 0 : EditDistance(key, k);
      if (d < best) best = d, nearest = k;
    }
    problems.push_back(where + ": unknown key '" + key + "'" +
                       (nearest.empty() ? "" : " (did you mean '" + nearest + "'?)") + "; it is ignored");
  }
  return problems;
}

}  // namespace gcasp
