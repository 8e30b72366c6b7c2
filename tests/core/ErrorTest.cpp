#include "core/Error.hpp"

#include <gtest/gtest.h>

using namespace heatcover;

TEST(Error, MessageNamesStageAndPathOnOneLine) {
  Error e(ExitCode::Data, "classify", "labels.gpkg", "field 'class' not found\n(fields: id)");
  EXPECT_STREQ(e.what(), "classify: labels.gpkg: field 'class' not found (fields: id)");
  EXPECT_EQ(e.code(), ExitCode::Data);
  EXPECT_EQ(e.stage(), "classify");
  EXPECT_EQ(e.path(), "labels.gpkg");
}

TEST(Error, PathIsOptional) {
  Error e(ExitCode::Usage, "plan", "", "unknown algorithm 'x'");
  EXPECT_STREQ(e.what(), "plan: unknown algorithm 'x'");
}

TEST(Error, ExitCodesAreTheDocumentedNumbers) {
  EXPECT_EQ(int(ExitCode::Usage), 2);
  EXPECT_EQ(int(ExitCode::Input), 3);
  EXPECT_EQ(int(ExitCode::Data), 4);
  EXPECT_EQ(int(ExitCode::Crs), 5);
  EXPECT_EQ(int(ExitCode::Infeasible), 6);
  EXPECT_EQ(int(ExitCode::Output), 7);
  EXPECT_EQ(int(ExitCode::Interrupted), 130);
}
