#include "gcasp/core/category.h"

#include <stdexcept>
#include <string>

#include <gtest/gtest.h>

namespace gcasp {
namespace {

struct ExpectedCategory {
  Category category;
  int id;
  const char* name;
  const char* synset;
  Symmetry symmetry;
};

// The NOCS class ids and the ShapeNet synsets of the NOCS models.
constexpr ExpectedCategory kExpected[] = {
    {Category::kBottle, 1, "bottle", "02876657", Symmetry::kContinuousY},
    {Category::kBowl, 2, "bowl", "02880940", Symmetry::kContinuousY},
    {Category::kCamera, 3, "camera", "02942699", Symmetry::kNone},
    {Category::kCan, 4, "can", "02946921", Symmetry::kContinuousY},
    {Category::kLaptop, 5, "laptop", "03642806", Symmetry::kNone},
    {Category::kMug, 6, "mug", "03797390", Symmetry::kContinuousYUnlessHandleVisible},
};

TEST(CategoryTest, TableHoldsTheSixNocsClassesOrderedById) {
  ASSERT_EQ(kNumCategories, 6);
  const auto& table = AllCategories();
  ASSERT_EQ(table.size(), 6u);
  for (int i = 0; i < kNumCategories; ++i) {
    SCOPED_TRACE(kExpected[i].name);
    EXPECT_EQ(table[i].category, kExpected[i].category);
    EXPECT_EQ(table[i].id, kExpected[i].id);
    EXPECT_EQ(table[i].id, i + 1);
    EXPECT_EQ(table[i].name, kExpected[i].name);
    EXPECT_EQ(table[i].shapenet_synset, kExpected[i].synset);
    EXPECT_EQ(table[i].symmetry, kExpected[i].symmetry);
  }
}

TEST(CategoryTest, InfoNameAndIdAgreeWithTheTable) {
  for (const ExpectedCategory& e : kExpected) {
    SCOPED_TRACE(e.name);
    EXPECT_EQ(Info(e.category).category, e.category);
    EXPECT_EQ(Info(e.category).id, e.id);
    EXPECT_EQ(Name(e.category), e.name);
    EXPECT_EQ(Id(e.category), e.id);
    EXPECT_EQ(static_cast<int>(e.category), e.id);
  }
}

TEST(CategoryTest, LookupsByIdNameAndSynset) {
  for (const ExpectedCategory& e : kExpected) {
    SCOPED_TRACE(e.name);
    EXPECT_EQ(CategoryFromId(e.id), e.category);
    EXPECT_EQ(CategoryFromName(e.name), e.category);
    EXPECT_EQ(CategoryFromSynset(e.synset), e.category);
    EXPECT_EQ(ParseCategory(e.name), e.category);
  }
}

TEST(CategoryTest, UnknownKeysGiveNothing) {
  for (int id : {-1, 0, 7, 9, 100}) EXPECT_FALSE(CategoryFromId(id).has_value()) << id;
  for (const char* name : {"", "chair", "bottles", " mug", "mug "}) {
    EXPECT_FALSE(CategoryFromName(name).has_value()) << "'" << name << "'";
  }
  for (const char* synset : {"", "03001627", "0287665", "028766570"}) {
    EXPECT_FALSE(CategoryFromSynset(synset).has_value()) << synset;
  }
}

TEST(CategoryTest, ParseCategoryThrowsListingTheValidNames) {
  try {
    ParseCategory("chair");
    FAIL() << "ParseCategory(\"chair\") did not throw";
  } catch (const std::invalid_argument& e) {
    const std::string message = e.what();
    EXPECT_NE(message.find("chair"), std::string::npos) << message;
    for (const ExpectedCategory& c : kExpected) {
      EXPECT_NE(message.find(c.name), std::string::npos) << c.name << " missing in: " << message;
    }
  }
  EXPECT_THROW(ParseCategory(""), std::invalid_argument);
  EXPECT_THROW(ParseCategory("03797390"), std::invalid_argument);  // a synset is not a name
}

TEST(CategoryTest, SymmetryAboutY) {
  for (bool handle_visible : {false, true}) {
    SCOPED_TRACE(handle_visible);
    EXPECT_TRUE(IsSymmetricAboutY(Category::kBottle, handle_visible));
    EXPECT_TRUE(IsSymmetricAboutY(Category::kBowl, handle_visible));
    EXPECT_TRUE(IsSymmetricAboutY(Category::kCan, handle_visible));
    EXPECT_FALSE(IsSymmetricAboutY(Category::kCamera, handle_visible));
    EXPECT_FALSE(IsSymmetricAboutY(Category::kLaptop, handle_visible));
  }
  // A mug is symmetric only when its handle cannot be seen.
  EXPECT_TRUE(IsSymmetricAboutY(Category::kMug, /*handle_visible=*/false));
  EXPECT_FALSE(IsSymmetricAboutY(Category::kMug, /*handle_visible=*/true));
}

TEST(CategoryDeathTest, InfoOfAnInvalidValueAborts) {
  EXPECT_DEATH(Info(static_cast<Category>(7)), "invalid category value 7");
  EXPECT_DEATH(Info(static_cast<Category>(0)), "invalid category value 0");
}

}  // namespace
}  // namespace gcasp
