#include "classify/HeatProfile.hpp"

#include <gtest/gtest.h>

#include <fstream>
#include <functional>
#include <sstream>

#include "core/Error.hpp"
#include "core/ErrorContext.hpp"
#include "support/TestSupport.hpp"

using namespace heatcover;
using namespace heatcover::classify;

namespace {
std::string shipped(const std::string& name) {
  return test::read_file(std::string(HEATCOVER_SOURCE_DIR) + "/classify/profiles/" + name + ".csv");
}
ExitCode code_of(const std::function<void()>& f) {
  try {
    f();
  } catch (const Error& e) {
    return e.code();
  }
  return ExitCode::Ok;
}
}  // namespace

TEST(HeatProfile, FireProfileIsThePapers) {
  const HeatProfile p = load_profile("fire");
  ASSERT_EQ(p.entries.size(), 6u);
  const std::vector<std::pair<std::string, double>> want = {
      {"building", 1.0}, {"road", 0.8}, {"bare", 0.6}, {"grass", 0.6}, {"tree", 0.4}, {"water", 0.2}};
  for (const auto& [name, heat] : want) {
    const int i = p.index_of(name);
    ASSERT_GE(i, 0) << name;
    EXPECT_DOUBLE_EQ(p.heat(i), heat) << name;
  }
  EXPECT_EQ(p.index_of("  Building "), p.index_of("building"));  // trimmed, case-insensitive
  EXPECT_EQ(p.index_of("house"), -1);
}

TEST(HeatProfile, EmbeddedCopiesEqualTheShippedFiles) {
  for (const auto& name : builtin_profile_names()) EXPECT_EQ(builtin_profile_csv(name), shipped(name)) << name;
  EXPECT_EQ(builtin_table_csv("worldcover"), shipped("worldcover"));
}

TEST(HeatProfile, FloodAndEarthquakeAreValidAndDiffer) {
  const HeatProfile flood = load_profile("flood");
  const HeatProfile quake = load_profile("earthquake");
  EXPECT_DOUBLE_EQ(flood.heat(flood.index_of("building")), 1.0);
  EXPECT_GT(flood.heat(flood.index_of("water")), load_profile("fire").heat(0) * 0.5);
  EXPECT_LT(quake.heat(quake.index_of("tree")), quake.heat(quake.index_of("road")));
  EXPECT_EQ(flood.entries.size(), 6u);
  EXPECT_EQ(quake.entries.size(), 6u);
}

TEST(HeatProfile, CsvFileWithHeaderCommentsAndCrlf) {
  const std::string dir = test::temp_dir("profile");
  const std::string path = dir + "/mine.csv";
  std::ofstream(path) << "# my profile\r\nclass,heat\r\nRubble,1\r\n\r\ntent, 0.9\r\n";
  const HeatProfile p = load_profile(path);
  ASSERT_EQ(p.entries.size(), 2u);
  EXPECT_EQ(p.entries[0].name, "rubble");
  EXPECT_DOUBLE_EQ(p.heat(p.index_of("tent")), 0.9);
}

TEST(HeatProfile, BinaryFileIsNamedAsSuch) {
  const std::string dir = test::temp_dir("profile-binary");
  const std::string path = dir + "/model.gpkg";
  std::ofstream(path, std::ios::binary) << std::string("SQLite format 3\0\x10\x00\x01", 19) << ",0.5\n";
  try {
    load_profile(path);
    FAIL() << "accepted a binary file";
  } catch (const Error& e) {
    EXPECT_EQ(e.code(), ExitCode::Data);
    EXPECT_NE(std::string(e.what()).find("binary file"), std::string::npos) << e.what();
  }
}

TEST(HeatProfile, BadTablesAreRefused) {
  EXPECT_EQ(code_of([] { parse_profile_csv("class,heat\nroad,1.5\n", "t.csv"); }), ExitCode::Data);
  EXPECT_EQ(code_of([] { parse_profile_csv("road,abc\n", "t.csv"); }), ExitCode::Data);
  EXPECT_EQ(code_of([] { parse_profile_csv("road,0.5\nroad,0.6\n", "t.csv"); }), ExitCode::Data);
  EXPECT_EQ(code_of([] { parse_profile_csv("class,heat\n", "t.csv"); }), ExitCode::Data);
  EXPECT_EQ(code_of([] { parse_profile_csv("road,0.5,extra\n", "t.csv"); }), ExitCode::Data);
  EXPECT_EQ(code_of([] { load_profile("volcano"); }), ExitCode::Usage);
  EXPECT_EQ(code_of([] { load_profile("/no/such/profile.csv"); }), ExitCode::Input);
  try {
    parse_profile_csv("class,heat\nroad,1.5\n", "t.csv");
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("line 2"), std::string::npos) << e.what();
  }
}

TEST(LandCoverTable, WorldCoverCodes) {
  const LandCoverTable t = load_landcover_table("worldcover");
  ASSERT_EQ(t.classes.size(), 11u);
  for (int code : {10, 20, 30, 40, 50, 60, 70, 80, 90, 95, 100}) EXPECT_GE(t.index_of(code), 0) << code;
  EXPECT_DOUBLE_EQ(t.classes[size_t(t.index_of(50))].heat, 1.0);  // built-up = building
  EXPECT_DOUBLE_EQ(t.classes[size_t(t.index_of(80))].heat, 0.2);  // water, as in the fire profile
  EXPECT_DOUBLE_EQ(t.classes[size_t(t.index_of(10))].heat, 0.4);  // tree
  EXPECT_EQ(t.classes[size_t(t.index_of(50))].name, "built-up");
  EXPECT_EQ(t.index_of(0), -1);
}

TEST(LandCoverTable, CsvWithoutNames) {
  const LandCoverTable t = parse_landcover_csv("1,0.5\n2,1\n", "t.csv");
  ASSERT_EQ(t.classes.size(), 2u);
  EXPECT_EQ(t.classes[1].name, "code_2");
  EXPECT_EQ(code_of([] { parse_landcover_csv("x,0.5\n", "t.csv"); }), ExitCode::Data);
  EXPECT_EQ(code_of([] { parse_landcover_csv("1,0.5\n1,0.6\n", "t.csv"); }), ExitCode::Data);
}

// A library caller that opened no stage gets "classify"; a caller's own stage wins.
TEST(HeatProfile, ErrorsNameClassifyUnlessTheCallerOpenedAStage) {
  auto what_of = [](const std::function<void()>& f) -> std::string {
    try {
      f();
    } catch (const Error& e) {
      return e.what();
    }
    return "";
  };
  const std::string message = "--profile 'volcano' is neither a built-in profile";
  const std::string plain = what_of([] { load_profile("volcano"); });
  EXPECT_EQ(plain.rfind("classify: " + message, 0), 0u) << plain;
  const ScopedStage scope("render");
  const std::string under = what_of([] { load_profile("volcano"); });
  EXPECT_EQ(under.rfind("render: " + message, 0), 0u) << under;
}
