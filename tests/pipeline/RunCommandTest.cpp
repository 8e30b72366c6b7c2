// heatcover run on the bundled Haiti sample: every output readable by its real client,
// the mission record consistent, the shell pipe equal to run, nothing left on failure.
#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <string>
#include <vector>

#include "support/HaitiFixture.hpp"
#include "support/TestSupport.hpp"

using namespace heatcover;

namespace {
const std::string kImage = std::string(HEATCOVER_SAMPLES) + "/haiti/rgbn.tif";
const std::string kLabels = std::string(HEATCOVER_SAMPLES) + "/haiti/labels.geojson";
const std::string kLaunch = std::string(HEATCOVER_SAMPLES) + "/haiti/launch.geojson";

// A fixed amount of optimiser work, so run and the pipe make the same plan. The model is
// the sample's, trained once per build (support/HaitiFixture.hpp): training itself is
// tested by the first test here and by the classify tests.
std::vector<std::string> run_args(const std::string& dir) {
  return {"run", kImage, "--model", test::haiti().model, "--launch-file", kLaunch, "--endurance", "8km",
          "--iterations", "300", "-q", "-o", dir};
}

std::string q(const std::string& s) { return test::shell_quote(s); }
}  // namespace

TEST(RunCommand, WritesEveryOutputAndEachPassesItsReader) {
  const std::string dir = test::temp_dir("run") + "/mission";
  // Not -q: the summary goes to stderr, stdout carries data only.
  auto r = test::run_heatcover({"run", kImage, "--labels", kLabels, "--launch-file", kLaunch, "--endurance", "8km",
                                "--iterations", "300", "-o", dir});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_TRUE(r.out.empty()) << "stdout must carry data only";
  // The summary names R, sigma and every UAV.
  EXPECT_NE(r.err.find("R = "), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("sigma = "), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("uav 6:"), std::string::npos) << r.err;
  const std::vector<std::string> expected = {
      "cells.gpkg", "classes.gpkg", "heat.class.qml", "heat.qml", "heat.tif", "heat.tif.aux.xml", "mission.gpkg",
      "quicklook.png", "report.json", "routes.geojson", "routes.kml",
      // Named after the launch sites of the launch file.
      "uav1-north-river-bed-beside-the-road-bridge.kmz", "uav1-north-river-bed-beside-the-road-bridge.plan",
      "uav1-north-river-bed-beside-the-road-bridge.waypoints", "uav2-north-river-bed-beside-the-road-bridge.kmz",
      "uav2-north-river-bed-beside-the-road-bridge.plan", "uav2-north-river-bed-beside-the-road-bridge.waypoints",
      "uav3-north-river-bed-beside-the-road-bridge.kmz", "uav3-north-river-bed-beside-the-road-bridge.plan",
      "uav3-north-river-bed-beside-the-road-bridge.waypoints", "uav4-south-river-bed.kmz", "uav4-south-river-bed.plan",
      "uav4-south-river-bed.waypoints", "uav5-south-river-bed.kmz", "uav5-south-river-bed.plan",
      "uav5-south-river-bed.waypoints", "uav6-south-river-bed.kmz", "uav6-south-river-bed.plan",
      "uav6-south-river-bed.waypoints"};
  // Litchi files: one per UAV, or -part1, -part2, ... when the route is over Litchi's 99
  // waypoints (docs/fly-dji-litchi.md); every UAV has its first one.
  std::vector<std::string> listed, csv;
  for (const auto& f : test::list_dir(dir)) (f.size() > 4 && f.substr(f.size() - 4) == ".csv" ? csv : listed).push_back(f);
  EXPECT_EQ(listed, expected);
  for (const auto& f : expected) {
    if (f.substr(f.size() - 4) != ".kmz") continue;
    const std::string stem = f.substr(0, f.size() - 4);
    EXPECT_TRUE(std::count(csv.begin(), csv.end(), stem + ".csv") + std::count(csv.begin(), csv.end(), stem + "-part1.csv") == 1)
        << stem;
  }
  for (const auto& f : csv) EXPECT_EQ(f.rfind("uav", 0), 0u) << f;
  std::string files;
  for (const auto& f : {"routes.geojson", "routes.kml", "uav1-north-river-bed-beside-the-road-bridge.plan",
                        "uav6-south-river-bed.plan", "uav1-north-river-bed-beside-the-road-bridge.waypoints",
                        "uav6-south-river-bed.waypoints", "cells.gpkg", "classes.gpkg", "heat.tif", "report.json",
                        "mission.gpkg"})
    files += " " + q(dir + "/" + f);
  auto check = test::run_shell(q(HEATCOVER_CHECK_OUTPUTS) + files);
  EXPECT_EQ(check.exit_code, 0) << check.out << check.err;
  auto info = test::run_shell("ogrinfo -ro -so " + q(dir + "/mission.gpkg"));
  EXPECT_EQ(info.exit_code, 0) << info.err;
  // Named .gpkg: GDAL no longer warns about the GeoPackage application_id on open.
  EXPECT_EQ(info.err, "") << info.err;
  // Every GeoPackage carries QGIS default styles (export/QgisStyles.hpp).
  for (const char* gpkg : {"cells.gpkg", "classes.gpkg", "mission.gpkg"}) {
    auto styles = test::run_shell("sqlite3 " + q(dir + "/" + gpkg) +
                                  " \"SELECT COUNT(*) FROM layer_styles WHERE useAsDefault = 1\"");
    EXPECT_EQ(styles.exit_code, 0) << gpkg << styles.err;
    EXPECT_NE(styles.out, "0\n") << gpkg;
  }
  EXPECT_NE(info.out.find("GPKG"), std::string::npos) << info.out;
  auto png = test::run_shell("gdalinfo " + q(dir + "/quicklook.png"));
  EXPECT_EQ(png.exit_code, 0);
  EXPECT_NE(png.out.find("Driver: PNG"), std::string::npos);
}

TEST(RunCommand, MissionRecordAddsUpAndTwoRunsGiveTwoMissions) {
  const std::string base = test::temp_dir("run");
  const std::string record = base + "/all.sqlite";
  for (const char* name : {"/a", "/b"}) {
    auto args = run_args(base + name);
    args.insert(args.end(), {"--record", record});
    if (std::string(name) == "/b") {
      // A folder holding a record under the name earlier versions used (mission.sqlite):
      // the run continues it in mission.gpkg and leaves the old file as it was.
      std::filesystem::create_directories(base + name);
      std::filesystem::copy_file(record, base + name + "/mission.sqlite");
    }
    auto r = test::run_heatcover(args);
    ASSERT_EQ(r.exit_code, 0) << r.err;
  }
  auto legacy = test::run_shell("sqlite3 " + q(base + "/b/mission.sqlite") + " 'select count(*) from mission'");
  EXPECT_EQ(legacy.out, "1\n");
  auto continued = test::run_shell("sqlite3 " + q(base + "/b/mission.gpkg") + " 'select count(*) from mission'");
  EXPECT_EQ(continued.out, "2\n");
  auto count = test::run_shell("sqlite3 " + q(record) + " 'select count(*) from mission'");
  EXPECT_EQ(count.out, "2\n");
  // R of each mission equals the sum of its launch and cover waypoint rewards.
  auto sums = test::run_shell(
      "sqlite3 " + q(record) +
      " \"select m.id, round(m.total_reward, 3) = round((select sum(reward) from waypoint w where "
      "w.mission = m.id and w.kind in ('launch','cover')), 3) from mission m\"");
  EXPECT_EQ(sums.out, "1|1\n2|1\n") << sums.err;
  // Which input (by SHA-256) each mission came from.
  auto sha = test::run_shell("sqlite3 " + q(record) +
                             " \"select count(distinct sha256) from input where role = 'image'\"");
  EXPECT_EQ(sha.out, "1\n");
  auto integrity = test::run_shell("sqlite3 " + q(record) + " 'pragma integrity_check'");
  EXPECT_EQ(integrity.out, "ok\n");
  // Each run's own folder holds its mission too.
  auto own = test::run_shell("sqlite3 " + q(base + "/a/mission.gpkg") + " 'select count(*) from mission'");
  EXPECT_EQ(own.out, "1\n");
}

TEST(RunCommand, ShellPipeGivesTheSameRoutesAsRun) {
  const std::string base = test::temp_dir("run");
  auto r = test::run_heatcover(run_args(base + "/run"));
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const std::string bin = q(HEATCOVER_BIN);
  const std::string pipe = bin + " classify " + q(kImage) + " --model " + q(test::haiti().model) + " -o - -q | " + bin +
                           " plan - --launch-file " + q(kLaunch) +
                           " --endurance 8km --iterations 300 -q -o - | tee " + q(base + "/routes.geojson") +
                           " | " + bin + " export - -q --heat " + q(base + "/run/heat.tif") + " -o " +
                           q(base + "/routes.kml");
  auto p = test::run_shell("bash -c " + q("set -o pipefail; " + pipe));
  ASSERT_EQ(p.exit_code, 0) << p.err;
  EXPECT_EQ(test::read_file(base + "/routes.geojson"), test::read_file(base + "/run/routes.geojson"));
  // run's KML carries the covered cells too, as export does when given the heat raster.
  EXPECT_EQ(test::read_file(base + "/routes.kml"), test::read_file(base + "/run/routes.kml"));
}

TEST(RunCommand, FailureLeavesNothingAndAFullFolderNeedsOverwrite) {
  const std::string base = test::temp_dir("run");
  // Labels whose class is not in the profile: classify fails after tiling.
  const std::string bad = base + "/bad.geojson";
  test::run_shell("sed 's/\"building\"/\"castle\"/' " + q(kLabels) + " > " + q(bad));
  auto r = test::run_heatcover({"run", kImage, "--labels", bad, "--endurance", "8km", "--launch-file",
                                kLaunch, "-q", "-o", base + "/out"});
  EXPECT_EQ(r.exit_code, 4) << r.err;
  EXPECT_NE(r.err.find("castle"), std::string::npos) << r.err;
  EXPECT_EQ(test::list_dir(base), std::vector<std::string>{"bad.geojson"});

  auto ok = test::run_heatcover(run_args(base + "/out"));
  ASSERT_EQ(ok.exit_code, 0) << ok.err;
  const std::string before = test::read_file(base + "/out/routes.geojson");
  auto again = test::run_heatcover(run_args(base + "/out"));
  EXPECT_EQ(again.exit_code, 7);
  EXPECT_NE(again.err.find("--overwrite"), std::string::npos) << again.err;
  EXPECT_EQ(test::read_file(base + "/out/routes.geojson"), before);
  auto args = run_args(base + "/out");
  args.push_back("--overwrite");
  auto replaced = test::run_heatcover(args);
  ASSERT_EQ(replaced.exit_code, 0) << replaced.err;
  // The record keeps the earlier mission; no working folder is left beside the output.
  auto count = test::run_shell("sqlite3 " + q(base + "/out/mission.gpkg") + " 'select count(*) from mission'");
  EXPECT_EQ(count.out, "2\n");
  EXPECT_EQ(test::list_dir(base), (std::vector<std::string>{"bad.geojson", "out"}));
}

TEST(RunCommand, NoFlyZonesReachTheGroundStationAsGeofenceExclusions) {
  const std::string base = test::temp_dir("run");
  const std::string zone = base + "/nofly.geojson";
  test::run_shell("printf '%s' " +
                  q("{\"type\":\"FeatureCollection\",\"features\":[{\"type\":\"Feature\",\"properties\":{},"
                    "\"geometry\":{\"type\":\"Polygon\",\"coordinates\":[[[-72.222,18.52],[-72.215,18.52],"
                    "[-72.215,18.515],[-72.222,18.515],[-72.222,18.52]]]}}]}") +
                  " > " + q(zone));
  auto args = run_args(base + "/out");
  args.insert(args.end(), {"--no-fly", zone});
  auto r = test::run_heatcover(args);
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const std::string plan = test::read_file(base + "/out/uav1-north-river-bed-beside-the-road-bridge.plan");
  EXPECT_NE(plan.find("\"inclusion\": false"), std::string::npos) << plan.substr(0, 400);
  EXPECT_NE(test::read_file(base + "/out/routes.geojson").find("\"no_fly\""), std::string::npos);
  auto check = test::run_shell(q(HEATCOVER_CHECK_OUTPUTS) + " " + q(base + "/out/uav1-north-river-bed-beside-the-road-bridge.plan"));
  EXPECT_EQ(check.exit_code, 0) << check.out;
}
