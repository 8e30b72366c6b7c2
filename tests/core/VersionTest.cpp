// The build's version: the release is the project's, the commit is git describe of the
// sources (or empty), and the string the outputs carry joins them.
#include "core/Version.hpp"

#include <gtest/gtest.h>

#include <filesystem>
#include <string>

#include "support/TestSupport.hpp"

using namespace heatcover;

TEST(Version, ReleaseIsTheProjectVersionAndTheStringJoinsTheCommit) {
  EXPECT_STREQ(release(), HEATCOVER_VERSION);  // project(heatcover VERSION ...)
  const std::string c = commit();
  if (c.empty() || c == std::string("v") + release())
    EXPECT_EQ(version_string(), release());
  else
    EXPECT_EQ(version_string(), std::string(release()) + "+" + c);
}

TEST(Version, CommitIsWhatGitDescribesOfTheSources) {
  // Built from a git checkout, the commit is its describe (the build may be older than the
  // last commit, so the test checks the commit it names, not the text); built from sources
  // outside git, there is none.
  const std::string c = commit();
  const auto head = test::run_shell("git -C " + test::shell_quote(HEATCOVER_SOURCE_DIR) + " rev-parse --show-toplevel");
  std::string top = head.out;
  while (!top.empty() && top.back() == '\n') top.pop_back();
  if (head.exit_code != 0 ||
      std::filesystem::weakly_canonical(top) != std::filesystem::weakly_canonical(HEATCOVER_SOURCE_DIR)) {
    EXPECT_EQ(c, "") << "sources outside git, yet a commit";
    return;
  }
  ASSERT_FALSE(c.empty()) << "built from a git checkout, yet no commit";
  std::string hash = c;
  if (hash.size() > 6 && hash.compare(hash.size() - 6, 6, "-dirty") == 0) hash.resize(hash.size() - 6);
  const size_t g = hash.rfind("-g");
  if (g != std::string::npos) hash = hash.substr(g + 2);
  const auto named = test::run_shell("git -C " + test::shell_quote(HEATCOVER_SOURCE_DIR) + " rev-parse --verify --quiet " +
                                     test::shell_quote(hash + "^{commit}"));
  EXPECT_EQ(named.exit_code, 0) << c << " names no commit of the sources";
}
