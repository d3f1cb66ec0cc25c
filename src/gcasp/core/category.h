// The one table of object categories: the six NOCS classes with their ids,
// names, ShapeNet synsets and symmetries. Everything else refers to it.
#pragma once

#include <array>
#include <optional>
#include <string>
#include <string_view>

namespace gcasp {

// Ids are those of the NOCS dataset (meta.txt, ground truth, evaluation).
enum class Category : int {
  kBottle = 1,
  kBowl = 2,
  kCamera = 3,
  kCan = 4,
  kLaptop = 5,
  kMug = 6,
};

enum class Symmetry {
  // No rotational symmetry.
  kNone,
  // Continuous rotational symmetry about the object's y (up) axis.
  kContinuousY,
  // Symmetric about y only when the distinguishing part (a mug's handle) is
  // not visible in the observation.
  kContinuousYUnlessHandleVisible,
};

struct CategoryInfo {
  Category category;
  int id;
  std::string_view name;
  std::string_view shapenet_synset;
  Symmetry symmetry;
};

inline constexpr int kNumCategories = 6;

// The table, ordered by id.
const std::array<CategoryInfo, kNumCategories>& AllCategories();

const CategoryInfo& Info(Category category);
inline std::string_view Name(Category category) { return Info(category).name; }
inline int Id(Category category) { return static_cast<int>(category); }

// Lookups that return nothing for an unknown key.
std::optional<Category> CategoryFromId(int id);
std::optional<Category> CategoryFromName(std::string_view name);
std::optional<Category> CategoryFromSynset(std::string_view synset);

// Like CategoryFromName, but throws std::invalid_argument listing the valid
// names. For parsing user input.
Category ParseCategory(std::string_view name);

// Whether a pose of this category is only defined up to a rotation about y,
// given whether the handle (mugs) is visible.
bool IsSymmetricAboutY(Category category, bool handle_visible);

}  // namespace gcasp
