#include "gcasp/core/category.h"

#include <stdexcept>

#include <glog/logging.h>

namespace gcasp {

const std::array<CategoryInfo, kNumCategories>& AllCategories() {
  static const std::array<CategoryInfo, kNumCategories> kTable = {{
      {Category::kBottle, 1, "bottle", "02876657", Symmetry::kContinuousY},
      {Category::kBowl, 2, "bowl", "02880940", Symmetry::kContinuousY},
      {Category::kCamera, 3, "camera", "02942699", Symmetry::kNone},
      {Category::kCan, 4, "can", "02946921", Symmetry::kContinuousY},
      {Category::kLaptop, 5, "laptop", "03642806", Symmetry::kNone},
      {Category::kMug, 6, "mug", "03797390", Symmetry::kContinuousYUnlessHandleVisible},
  }};
  return kTable;
}

const CategoryInfo& Info(Category category) {
  const int index = static_cast<int>(category) - 1;
  CHECK(index >= 0 && index < kNumCategories) << "invalid category value " << static_cast<int>(category);
  return AllCategories()[index];
}

std::optional<Category> CategoryFromId(int id) {
  if (id < 1 || id > kNumCategories) return std::nullopt;
  return static_cast<Category>(id);
}

std::optional<Category> CategoryFromName(std::string_view name) {
  for (const CategoryInfo& info : AllCategories()) {
    if (info.name == name) return info.category;
  }
  return std::nullopt;
}

std::optional<Category> CategoryFromSynset(std::string_view synset) {
  for (const CategoryInfo& info : AllCategories()) {
    if (info.shapenet_synset == synset) return info.category;
  }
  return std::nullopt;
}

Category ParseCategory(std::string_view name) {
  if (auto category = CategoryFromName(name)) return *category;
  std::string valid;
  for (const CategoryInfo& info : AllCategories()) {
    if (!valid.empty()) valid += ", ";
    valid += info.name;
  }
  throw std::invalid_argument("unknown category '" + std::string(name) + "' (valid: " + valid + ")");
}

bool IsSymmetricAboutY(Category category, bool handle_visible) {
  switch (Info(category).symmetry) {
    case Symmetry::kNone:
      return false;
    case Symmetry::kContinuousY:
      return true;
    case Symmetry::kContinuousYUnlessHandleVisible:
      return !handle_visible;
  }
  LOG(FATAL) << "unhandled symmetry";
  return false;
}

}  // namespace gcasp
