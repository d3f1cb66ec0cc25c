// Frame names from users' files as output folders: never outside the run's
// folder, never on its own files, distinct names in distinct folders, and
// links that survive # and ?.
#include "gcasp/core/output_path.h"

#include <gtest/gtest.h>

#include <set>
#include <string>
#include <vector>

namespace gcasp {
namespace {
namespace fs = std::filesystem;

// Whether `path` stays inside the folder it is relative to, as the file system resolves it.
bool StaysInside(const fs::path& path) {
  if (path.is_absolute() || path.has_root_name() || path.has_root_directory()) return false;
  int depth = 0;
  for (const fs::path& part : path) {
    if (part == "..") return false;
    if (part == "." || part.empty()) return false;
    ++depth;
  }
  return depth > 0;
}

TEST(FrameOutputPath, OrdinaryNamesAreKept) {
  EXPECT_EQ(FrameOutputPath("0000"), fs::path("0000"));
  EXPECT_EQ(FrameOutputPath("CAMERA/val/00000/0001"), fs::path("CAMERA/val/00000/0001"));
  EXPECT_EQ(FrameOutputPath("scene_1.take-2"), fs::path("scene_1.take-2"));
}

TEST(FrameOutputPath, NamesThatWouldLeaveTheFolderStayInside) {
  for (const std::string name : {"../x", "..", ".", "/etc/passwd", "a/../../b", "", "a//b", "a/", "~", ".hidden"}) {
    EXPECT_TRUE(StaysInside(FrameOutputPath(name))) << "'" << name << "' -> " << FrameOutputPath(name);
  }
  EXPECT_EQ(FrameOutputPath("../x"), fs::path("%2E./x"));
  EXPECT_EQ(FrameOutputPath("/etc/passwd"), fs::path("%/etc/passwd"));
  EXPECT_EQ(FrameOutputPath(""), fs::path("%"));
}

TEST(FrameOutputPath, NamesOfTheRunsOwnFilesAreEscaped) {
  EXPECT_EQ(FrameOutputPath("index.html"), fs::path("%69ndex.html"));
  EXPECT_EQ(FrameOutputPath("report"), fs::path("%72eport"));
  EXPECT_EQ(FrameOutputPath("Summary.JSON"), fs::path("%53ummary.JSON"));
  EXPECT_EQ(FrameOutputPath("a/objects"), fs::path("a/%6Fbjects"));
  EXPECT_EQ(FrameOutputPath("a/result.json"), fs::path("a/%72esult.json"));
  EXPECT_EQ(FrameOutputPath("fused"), fs::path("%66used"));
  EXPECT_EQ(FrameOutputPath("a/scene.json"), fs::path("a/%73cene.json"));
}

TEST(FrameOutputPath, OtherBytesAreWrittenAsHexAndDistinctNamesStayDistinct) {
  EXPECT_EQ(FrameOutputPath("a#b?c d%"), fs::path("a%23b%3Fc%20d%25"));
  const std::vector<std::string> names = {"a#b", "a%23b", "a%b",        "a b",          "a_b",
                                          "%",   "",      "..",         "%2E.",         ".",
                                          "a/b", "a%2Fb", "index.html", "%69ndex.html", "\xc3\xa9t\xc3\xa9"};
  std::set<fs::path> folders;
  for (const std::string& name : names) folders.insert(FrameOutputPath(name));
  EXPECT_EQ(folders.size(), names.size());
}

TEST(UrlEncodePath, KeepsSlashesAndEscapesTheRest) {
  EXPECT_EQ(UrlEncodePath("a%23b/c d"), "a%2523b/c%20d");
  EXPECT_EQ(UrlEncodePath("CAMERA/val/0001"), "CAMERA/val/0001");
}

}  // namespace
}  // namespace gcasp
