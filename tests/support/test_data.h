// Where tests find real third-party data (../shared next to the checkout,
// or $GCASP_SHARED_DIR). Tests needing it skip with a clear message when it
// is absent (a user's clone has none).
#pragma once

#include <filesystem>
#include <optional>

#include <gtest/gtest.h>

namespace gcasp::testing {

// The shared folder if it exists, else nothing.
std::optional<std::filesystem::path> SharedDir();

// A fresh empty temporary folder for one test.
std::filesystem::path MakeTempDir(const std::string& name);

}  // namespace gcasp::testing

// Binds `var` to ../shared/<relative> or skips the test.
#define GCASP_REQUIRE_SHARED(var, relative)                                                                     \
  const auto var##_shared = ::gcasp::testing::SharedDir();                                                      \
  if (!var##_shared || !std::filesystem::exists(*var##_shared / (relative))) {                                  \
    GTEST_SKIP() << "real data " << (relative) << " not found (needs ../shared or GCASP_SHARED_DIR); skipping"; \
  }                                                                                                             \
  const std::filesystem::path var = *var##_shared / (relative)
