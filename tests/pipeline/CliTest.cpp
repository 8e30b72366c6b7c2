#include "pipeline/Cli.hpp"

#include <gtest/gtest.h>

#include <fstream>

#include "core/Error.hpp"
#include "core/Version.hpp"
#include "support/TestSupport.hpp"

using namespace heatcover;
namespace po = boost::program_options;

namespace {
struct Parsed {
  cli::CommonOptions common;
  std::string endurance;
  int uavs = 0;
  std::string input;
};

Parsed parse_args(std::vector<std::string> args) {
  Parsed p;
  po::options_description desc("test");
  cli::add_common_options(desc, p.common);
  desc.add_options()("endurance", po::value(&p.endurance))("uavs", po::value(&p.uavs))(
      "input", po::value(&p.input));
  po::positional_options_description pos;
  pos.add("input", 1);
  args.insert(args.begin(), "test");
  std::vector<char*> argv;
  for (auto& a : args) argv.push_back(a.data());
  cli::parse("test", int(argv.size()), argv.data(), desc, pos, p.common);
  return p;
}
}  // namespace

TEST(Cli, GdalStyleSingleDashLongOptions) {
  auto p = parse_args({"in.tif", "-of", "GPKG", "-co", "A=1", "-co", "B=2", "-q"});
  EXPECT_EQ(p.common.output_format, "GPKG");
  ASSERT_EQ(p.common.creation_options.size(), 2u);
  EXPECT_EQ(p.common.creation_options[1], "B=2");
  EXPECT_TRUE(p.common.quiet);
  EXPECT_EQ(p.input, "in.tif");
}

TEST(Cli, ConfigKeyValueInGdalForm) {
  auto p = parse_args({"--config", "GDAL_CACHEMAX", "64", "in.tif"});
  ASSERT_EQ(p.common.config.size(), 1u);
  EXPECT_EQ(p.common.config[0], "GDAL_CACHEMAX=64");
  EXPECT_EQ(p.input, "in.tif");
}

TEST(Cli, ConfigFileUsesTheLongOptionNamesAndCommandLineWins) {
  const std::string dir = test::temp_dir("cli");
  std::ofstream(dir + "/m.ini") << "endurance = 8km\nuavs = 6\n";
  auto p = parse_args({"--config-file", dir + "/m.ini", "--uavs", "3"});
  EXPECT_EQ(p.endurance, "8km");
  EXPECT_EQ(p.uavs, 3);
}

TEST(Cli, UnknownOptionIsAUsageErrorNamingIt) {
  try {
    parse_args({"--endurnace", "8km"});
    FAIL();
  } catch (const Error& e) {
    EXPECT_EQ(e.code(), ExitCode::Usage);
    EXPECT_NE(std::string(e.what()).find("endurnace"), std::string::npos) << e.what();
  }
}

// Found by fuzzing: Boost's error formatting loops forever on its own placeholders.
TEST(Cli, PlaceholderLookalikesInAConfigFileDoNotHang) {
  const std::string dir = test::temp_dir("cli");
  std::ofstream(dir + "/bad.ini") << "endurance %original_token%= 8t ==nce = 8km\nuavs =t  7te\n";
  EXPECT_THROW(parse_args({"--config-file", dir + "/bad.ini"}), Error);
}

TEST(Cli, MissingConfigFileIsAnInputError) {
  try {
    parse_args({"--config-file", "/nonexistent/m.ini"});
    FAIL();
  } catch (const Error& e) {
    EXPECT_EQ(e.code(), ExitCode::Input);
    EXPECT_NE(std::string(e.what()).find("/nonexistent/m.ini"), std::string::npos);
  }
}

TEST(CliBinary, VersionHelpAndUnknownCommand) {
  auto v = test::run_heatcover({"--version"});
  EXPECT_EQ(v.exit_code, 0);
  // The release and the commit this build was made from (docs/install.md "Versions").
  const std::string c = commit();
  EXPECT_EQ(v.out, std::string("heatcover ") + release() + " (commit " +
                       (c.empty() ? "unknown: built outside a git checkout" : c) + ")\n");
  auto h = test::run_heatcover({"--help"});
  EXPECT_EQ(h.exit_code, 0);
  EXPECT_NE(h.out.find("tile"), std::string::npos);
  auto u = test::run_heatcover({"frobnicate"});
  EXPECT_EQ(u.exit_code, 2);
  EXPECT_NE(u.err.find("frobnicate"), std::string::npos);
  EXPECT_TRUE(u.out.empty());
}
