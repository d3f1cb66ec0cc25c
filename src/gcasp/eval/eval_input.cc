#include "gcasp/eval/eval_input.h"

#include <cmath>
#include <cstdio>
#include <sstream>
#include <stdexcept>

#include <Eigen/LU>
#include <nlohmann/json.hpp>

#include "gcasp/core/file_util.h"
#include "gcasp/core/json_file.h"

namespace gcasp {
namespace {

using nlohmann::json;

class FieldError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

const json& Field(const json& frame, const char* name) {
  const auto it = frame.find(name);
  if (it == frame.end()) throw FieldError(std::string("missing field '") + name + "'");
  if (!it->is_array()) throw FieldError(std::string("field '") + name + "' is not an array");
  return *it;
}

double Number(const json& value, const std::string& where) {
  if (!value.is_number()) throw FieldError(where + " is not a number");
  const double v = value.get<double>();
  if (!std::isfinite(v)) throw FieldError(where + " is not finite");
  return v;
}

std::vector<Category> ReadClassIds(const json& frame, const char* name) {
  std::vector<Category> categories;
  const json& ids = Field(frame, name);
  for (size_t i = 0; i < ids.size(); ++i) {
    const std::string where = std::string(name) + "[" + std::to_string(i) + "]";
    if (!ids[i].is_number_integer()) throw FieldError(where + " is not an integer");
    const int64_t id = ids[i].get<int64_t>();
    const auto category = id >= 1 && id <= kNumCategories ? CategoryFromId(static_cast<int>(id)) : std::nullopt;
    if (!category) {
      throw FieldError(where + " = " + ids[i].dump() + " is not a class id (1..6)");
    }
    categories.push_back(*category);
  }
  return categories;
}

std::vector<Eigen::Matrix4d> ReadMatrices(const json& frame, const char* name) {
  std::vector<Eigen::Matrix4d> matrices;
  const json& list = Field(frame, name);
  for (size_t k = 0; k < list.size(); ++k) {
    const std::string where = std::string(name) + "[" + std::to_string(k) + "]";
    const json& m = list[k];
    if (!m.is_array() || m.size() != 4) throw FieldError(where + " is not a 4x4 matrix");
    Eigen::Matrix4d matrix;
    for (int r = 0; r < 4; ++r) {
      if (!m[r].is_array() || m[r].size() != 4) throw FieldError(where + " is not a 4x4 matrix");
      for (int c = 0; c < 4; ++c) {
        matrix(r, c) = Number(m[r][c], where + "[" + std::to_string(r) + "][" + std::to_string(c) + "]");
      }
    }
    if (matrix.row(3) != Eigen::RowVector4d(0, 0, 0, 1)) {
      throw FieldError(where + " has bottom row other than [0 0 0 1]");
    }
    if (!(matrix.topLeftCorner<3, 3>().determinant() > 0.0)) {
      throw FieldError(where + " has det(sR) <= 0");
    }
    matrices.push_back(matrix);
  }
  return matrices;
}

std::vector<Eigen::Vector3d> ReadSizes(const json& frame, const char* name) {
  std::vector<Eigen::Vector3d> sizes;
  const json& list = Field(frame, name);
  for (size_t k = 0; k < list.size(); ++k) {
    const std::string where = std::string(name) + "[" + std::to_string(k) + "]";
    if (!list[k].is_array() || list[k].size() != 3) throw FieldError(where + " is not 3 numbers");
    Eigen::Vector3d size;
    for (int i = 0; i < 3; ++i) {
      size(i) = Number(list[k][i], where);
      if (size(i) < 0.0) throw FieldError(where + " has a negative extent");
    }
    sizes.push_back(size);
  }
  return sizes;
}

EvalFrame ReadFrame(const json& f) {
  if (!f.is_object()) throw FieldError("is not an object");
  EvalFrame frame;
  if (f.contains("name")) {
    if (!f["name"].is_string()) throw FieldError("name is not a string");
    frame.name = f["name"].get<std::string>();
  }
  frame.gt_categories = ReadClassIds(f, "gt_class_ids");
  frame.gt_camera_from_object = ReadMatrices(f, "gt_RTs");
  frame.gt_sizes = ReadSizes(f, "gt_scales");
  if (f.contains("gt_handle_visibility")) {
    for (const json& v : Field(f, "gt_handle_visibility")) {
      if (!v.is_number() && !v.is_boolean()) throw FieldError("gt_handle_visibility holds a non-number");
      frame.gt_handle_visible.push_back(v.is_boolean() ? v.get<bool>() : v.get<double>() != 0.0);
    }
  } else {
    frame.gt_handle_visible.assign(frame.gt_categories.size(), true);
  }
  frame.pred_categories = ReadClassIds(f, "pred_class_ids");
  frame.pred_camera_from_object = ReadMatrices(f, "pred_RTs");
  frame.pred_sizes = ReadSizes(f, "pred_scales");
  const json& scores = Field(f, "pred_scores");
  for (size_t i = 0; i < scores.size(); ++i) {
    frame.pred_scores.push_back(Number(scores[i], "pred_scores[" + std::to_string(i) + "]"));
  }
  try {
    frame.Check();
  } catch (const std::invalid_argument& e) {
    throw FieldError(e.what());
  }
  return frame;
}

json MatrixToJson(const Eigen::Matrix4d& m) {
  json rows = json::array();
  for (int r = 0; r < 4; ++r) rows.push_back({m(r, 0), m(r, 1), m(r, 2), m(r, 3)});
  return rows;
}

json StandardToJson(const StandardMetrics& m) {
  return {{"IoU25", m.iou25},      {"IoU50", m.iou50},        {"IoU75", m.iou75},       {"5deg2cm", m.deg5_cm2},
          {"5deg5cm", m.deg5_cm5}, {"10deg2cm", m.deg10_cm2}, {"10deg5cm", m.deg10_cm5}};
}

}  // namespace

std::vector<EvalFrame> ReadEvalFrames(const std::filesystem::path& path) {
  json root = ReadJsonFile(path);
  const json* frames = &root;
  if (root.is_object()) {
    if (!root.contains("frames")) throw std::runtime_error(path.string() + ": no 'frames' array");
    frames = &root["frames"];
  }
  if (!frames->is_array()) throw std::runtime_error(path.string() + ": 'frames' is not an array");
  std::vector<EvalFrame> result;
  for (size_t i = 0; i < frames->size(); ++i) {
    try {
      result.push_back(ReadFrame((*frames)[i]));
    } catch (const FieldError& e) {
      throw std::runtime_error(path.string() + ": frame " + std::to_string(i) + ": " + e.what());
    } catch (const json::exception& e) {
      throw std::runtime_error(path.string() + ": frame " + std::to_string(i) + ": " + e.what());
    }
  }
  return result;
}

void WriteEvalFrames(const std::filesystem::path& path, const std::vector<EvalFrame>& frames) {
  json out = json::array();
  for (const EvalFrame& frame : frames) {
    json f;
    if (!frame.name.empty()) f["name"] = frame.name;
    f["gt_class_ids"] = json::array();
    f["gt_RTs"] = json::array();
    f["gt_scales"] = json::array();
    f["gt_handle_visibility"] = json::array();
    for (size_t j = 0; j < frame.gt_categories.size(); ++j) {
      f["gt_class_ids"].push_back(Id(frame.gt_categories[j]));
      f["gt_RTs"].push_back(MatrixToJson(frame.gt_camera_from_object[j]));
      const Eigen::Vector3d& s = frame.gt_sizes[j];
      f["gt_scales"].push_back({s.x(), s.y(), s.z()});
      f["gt_handle_visibility"].push_back(frame.gt_handle_visible[j] ? 1 : 0);
    }
    f["pred_class_ids"] = json::array();
    f["pred_RTs"] = json::array();
    f["pred_scales"] = json::array();
    f["pred_scores"] = json::array();
    for (size_t i = 0; i < frame.pred_categories.size(); ++i) {
      f["pred_class_ids"].push_back(Id(frame.pred_categories[i]));
      f["pred_RTs"].push_back(MatrixToJson(frame.pred_camera_from_object[i]));
      const Eigen::Vector3d& s = frame.pred_sizes[i];
      f["pred_scales"].push_back({s.x(), s.y(), s.z()});
      f["pred_scores"].push_back(frame.pred_scores[i]);
    }
    out.push_back(std::move(f));
  }
  WriteTextAtomically(path, json{{"frames", out}}.dump(1) + "\n");
}

std::string MapResultToJson(const MapResult& result) {
  json out;
  for (const CategoryInfo& info : AllCategories()) {
    out[std::string(info.name)] = StandardToJson(GetStandardMetrics(result, info.category));
  }
  out["mean"] = StandardToJson(GetStandardMetrics(result, std::nullopt));
  return out.dump(2) + "\n";
}

std::string MapResultToTable(const MapResult& result) {
  std::ostringstream table;
  char line[256];
  std::snprintf(line, sizeof(line), "%-8s %5s %5s %7s %7s %7s %7s %7s %8s %8s\n", "class", "#gt", "#pred", "IoU25",
                "IoU50", "IoU75", "5°2cm", "5°5cm", "10°2cm", "10°5cm");
  table << line;
  // A category without ground truth has no AP (NaN): "n/a", not "-nan".
  auto cell = [](double ap, int width) {
    char text[32];
    if (std::isnan(ap)) {
      std::snprintf(text, sizeof(text), " %*s", width, "n/a");
    } else {
      std::snprintf(text, sizeof(text), " %*.1f", width, 100 * ap);
    }
    return std::string(text);
  };
  auto row = [&](const std::string& name, std::optional<Category> category, int gt, int pred) {
    const StandardMetrics m = GetStandardMetrics(result, category);
    std::snprintf(line, sizeof(line), "%-8s %5d %5d", name.c_str(), gt, pred);
    table << line << cell(m.iou25, 7) << cell(m.iou50, 7) << cell(m.iou75, 7) << cell(m.deg5_cm2, 6)
          << cell(m.deg5_cm5, 6) << cell(m.deg10_cm2, 7) << cell(m.deg10_cm5, 7) << "\n";
  };
  int total_gt = 0, total_pred = 0;
  for (const CategoryInfo& info : AllCategories()) {
    row(std::string(info.name), info.category, result.num_gt[info.id - 1], result.num_pred[info.id - 1]);
    total_gt += result.num_gt[info.id - 1];
    total_pred += result.num_pred[info.id - 1];
  }
  row("mean", std::nullopt, total_gt, total_pred);
  return table.str();
}

}  // namespace gcasp
