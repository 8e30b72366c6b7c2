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

// A parse error that quotes a binary file must not spill raw bytes over the terminal.
TEST(Error, BinaryAndOverlongTextIsMadePrintable) {
  const std::string garbage = std::string("heat '\x89PNG\r\n\x1a\n\x00\xff", 16) + "caf\xc3\xa9'";
  Error e(ExitCode::Data, "classify", "p.csv", garbage);
  EXPECT_STREQ(e.what(), "classify: p.csv: heat '?PNG  ? ??caf\xc3\xa9'");  // valid UTF-8 kept
  Error longer(ExitCode::Data, "classify", "p.csv", std::string(5000, 'x'));
  EXPECT_EQ(longer.message(), std::string(400, 'x') + "...");
  EXPECT_LT(std::string(longer.what()).size(), 450u);
}
