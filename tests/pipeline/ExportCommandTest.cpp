// heatcover export through the real binary: every format, stdin/stdout and pipes, and the
// bad-input cases (exit code, one-line message naming the file, nothing left behind).
#include <cpl_json.h>
#include <gtest/gtest.h>

#include <filesystem>

#include "export/ExportFixtures.hpp"
#include "support/TestSupport.hpp"

using namespace heatcover;
using test::run_heatcover;
using test::run_shell;
using test::shell_quote;

namespace {

class ExportCommandTest : public ::testing::Test {
 protected:
  void SetUp() override {
    dir = test::temp_dir("export-cli");
    test::write_sample_inputs(dir, 2);
    routes = dir + "/routes.geojson";
  }
  void expect_valid(const std::string& path) {
    std::string log;
    EXPECT_EQ(test::check_outputs(path, &log), 0) << path << ": " << log;
  }
  std::string dir, routes;
};

TEST_F(ExportCommandTest, EveryFormatPassesTheChecks) {
  for (const char* ext : {"kml", "gpx", "gpkg", "geojson"}) {
    const std::string out = dir + "/out." + ext;
    const auto r = run_heatcover({"export", routes, "-o", out, "--heat", dir + "/heat.tif"});
    ASSERT_EQ(r.exit_code, 0) << ext << ": " << r.err;
    expect_valid(out);
    EXPECT_EQ(run_shell("ogrinfo -ro -so " + shell_quote(out)).exit_code, 0) << ext;
  }
  for (const char* ext : {"plan", "waypoints"}) {
    const auto r = run_heatcover({"export", routes, "-o", dir + "/m." + ext, "-q"});
    ASSERT_EQ(r.exit_code, 0) << r.err;
    EXPECT_TRUE(r.err.empty()) << r.err;  // -q
    expect_valid(dir + "/m-uav1." + ext);
    expect_valid(dir + "/m-uav2." + ext);
  }
}

TEST_F(ExportCommandTest, HoverAndFirmwareOptionsReachThePlan) {
  const auto r = run_heatcover({"export", routes, "-o", dir + "/one.plan", "--uav", "1", "--hover", "5s",
                                "--firmware", "px4", "--speed", "36km/h", "--altitude", "0.05km"});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const std::string plan = test::read_file(dir + "/one.plan");
  EXPECT_NE(plan.find("\"firmwareType\": 12"), std::string::npos);
  EXPECT_NE(plan.find("\"cruiseSpeed\": 10"), std::string::npos);
  EXPECT_NE(plan.find("\"Altitude\": 50"), std::string::npos);
  // Hold time 5 s in param 1 of every cover waypoint.
  EXPECT_NE(plan.find("\"command\": 16"), std::string::npos);
  CPLJSONDocument doc;
  ASSERT_TRUE(doc.LoadMemory(plan));
  int holds = 0;
  for (const auto& item : doc.GetRoot().GetArray("mission/items"))
    if (item.GetInteger("command") == 16 && item.GetArray("params")[0].ToDouble() == 5.0) ++holds;
  EXPECT_EQ(holds, 8);  // UAV 1: 9 waypoints, launch + 7 cover hold, 1 transit does not
  expect_valid(dir + "/one.plan");
}

TEST_F(ExportCommandTest, StdinStdoutAndPipes) {
  auto r = run_heatcover({"export", "-", "-o", dir + "/in.kml"}, routes);
  ASSERT_EQ(r.exit_code, 0) << r.err;
  expect_valid(dir + "/in.kml");
  r = run_shell(shell_quote(HEATCOVER_BIN) + " export " + shell_quote(routes) + " -o - -of gpx > " +
                shell_quote(dir + "/out.gpx"));
  ASSERT_EQ(r.exit_code, 0) << r.err;
  expect_valid(dir + "/out.gpx");
  r = run_shell("cat " + shell_quote(routes) + " | " + shell_quote(HEATCOVER_BIN) + " export - -o - -of waypoints --uav 2 | " +
                "cat > " + shell_quote(dir + "/piped.waypoints"));
  ASSERT_EQ(r.exit_code, 0) << r.err;
  expect_valid(dir + "/piped.waypoints");
  EXPECT_EQ(test::read_file(dir + "/piped.waypoints").rfind("QGC WPL 110\n", 0), 0u);
}

TEST_F(ExportCommandTest, BadInputs) {
  struct Case {
    std::vector<std::string> args;
    int code;
    std::string needle;
  };
  const std::string out = dir + "/bad.kml";
  test::run_shell("echo '{not json' > " + shell_quote(dir + "/broken.geojson"));
  const std::vector<Case> cases = {
      {{"export", dir + "/missing.geojson", "-o", out}, 3, "missing.geojson"},
      {{"export", dir + "/broken.geojson", "-o", out}, 3, "broken.geojson"},
      {{"export", routes, "-o", dir + "/bad.shp"}, 2, "bad.shp"},
      {{"export", routes, "-o", out, "-of", "shapefile"}, 2, "shapefile"},
      {{"export", routes, "-o", out, "--amsl"}, 2, "--dem"},
      {{"export", routes, "-o", out, "--firmware", "inav"}, 2, "inav"},
      {{"export", routes, "-o", out, "--uav", "9"}, 2, "--uav 9"},
      {{"export", routes, "-o", out, "--altitude", "40 parsecs"}, 2, "altitude"},
      {{"export", routes, "-o", out, "--dem", dir + "/nodem.tif"}, 3, "nodem.tif"},
      {{"export", routes, "-o", dir + "/nofolder/x.kml"}, 7, "nofolder"},
      {{"export", routes}, 2, "-o"},
      {{"export", routes, "-o", "-", "-of", "plan"}, 2, "stdout"},
  };
  for (const auto& c : cases) {
    const auto r = run_heatcover(c.args);
    EXPECT_EQ(r.exit_code, c.code) << c.args[1] << " " << r.err;
    EXPECT_NE(r.err.find(c.needle), std::string::npos) << r.err;
    EXPECT_EQ(r.err.find('\n'), r.err.size() - 1) << "one line: " << r.err;
    EXPECT_EQ(r.err.rfind("ERROR: ", 0), 0u) << r.err;
  }
  EXPECT_FALSE(test::file_exists(out));
  for (const auto& f : test::list_dir(dir)) EXPECT_EQ(f.find(".tmp-"), std::string::npos) << f;
}

TEST_F(ExportCommandTest, ExistingOutputNeedsOverwrite) {
  const std::string out = dir + "/r.gpx";
  ASSERT_EQ(run_heatcover({"export", routes, "-o", out}).exit_code, 0);
  const std::string before = test::read_file(out);
  auto r = run_heatcover({"export", routes, "-o", out, "--uav", "1"});
  EXPECT_EQ(r.exit_code, 7);
  EXPECT_NE(r.err.find("r.gpx"), std::string::npos);
  EXPECT_EQ(test::read_file(out), before);
  r = run_heatcover({"export", routes, "-o", out, "--uav", "1", "--overwrite"});
  EXPECT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(test::read_file(out), before);
  // One .plan per UAV: all or none. uav2's file exists, so nothing is written.
  ASSERT_EQ(run_heatcover({"export", routes, "-o", dir + "/p.plan", "--uav", "2"}).exit_code, 0);
  std::filesystem::rename(dir + "/p.plan", dir + "/p-uav2.plan");
  r = run_heatcover({"export", routes, "-o", dir + "/p.plan"});
  EXPECT_EQ(r.exit_code, 7) << r.err;
  EXPECT_FALSE(test::file_exists(dir + "/p-uav1.plan"));
}

TEST_F(ExportCommandTest, Help) {
  const auto r = run_heatcover({"export", "--help"});
  EXPECT_EQ(r.exit_code, 0);
  EXPECT_NE(r.out.find("--firmware"), std::string::npos);
  EXPECT_NE(r.out.find("--amsl"), std::string::npos);
}

}  // namespace
