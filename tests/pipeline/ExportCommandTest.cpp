// heatcover export through the real binary: every format, stdin/stdout and pipes, and the
// bad-input cases (exit code, one-line message naming the file, nothing left behind).
#include <cpl_json.h>
#include <gtest/gtest.h>

#include <array>
#include <filesystem>
#include <sstream>

#include "support/Exports.hpp"
#include "export/RoutesGeoJson.hpp"
#include "geo/Gdal.hpp"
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
      {{"export", routes, "-o", dir + "/bad.kmz", "--dji-drone", "phantom9"}, 2, "--dji-drone 'phantom9'"},
      {{"export", routes, "-o", dir + "/bad.kmz", "--dji-drone", "mini4", "--dji-app", "pilot2"}, 2, "DJI Fly"},
      {{"export", routes, "-o", dir + "/bad.csv", "--max-waypoints", "1"}, 2, "--max-waypoints"},
      {{"export", routes, "-o", dir + "/bad.plan", "--max-waypoints", "50"}, 2, "--max-waypoints"},
  };
  for (const auto& c : cases) {
    const auto r = run_heatcover(c.args);
    EXPECT_EQ(r.exit_code, c.code) << c.args[1] << " " << r.err;
    EXPECT_NE(r.err.find(c.needle), std::string::npos) << r.err;
    EXPECT_EQ(r.err.find('\n'), r.err.size() - 1) << "one line: " << r.err;
    EXPECT_EQ(r.err.rfind("ERROR: ", 0), 0u) << r.err;
  }
  EXPECT_FALSE(test::file_exists(out));
  for (const auto& f : test::list_dir(dir)) {
    EXPECT_EQ(f.find(".tmp-"), std::string::npos) << f;
    EXPECT_EQ(f.rfind("bad", 0), std::string::npos) << f;
  }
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

// The acceptance check: waypoint coordinates in .plan, .waypoints, KML and GPX match
// routes.geojson (as the reader returns it) to 1e-7 degrees, hold times match --hover.
TEST_F(ExportCommandTest, EveryFormatMatchesTheRoutesFile) {
  const out::RoutesDocument doc = out::read_routes_geojson(routes);
  for (const char* ext : {"plan", "waypoints", "kml", "gpx"}) {
    const auto r = run_heatcover({"export", routes, "-o", dir + "/all." + ext, "--hover", "4s"});
    ASSERT_EQ(r.exit_code, 0) << r.err;
  }
  for (const auto& u : doc.uavs) {
    const std::string k = std::to_string(u.uav);
    // .plan: NAV_WAYPOINT items in order.
    CPLJSONDocument plan;
    ASSERT_TRUE(plan.Load(dir + "/all-uav" + k + ".plan"));
    std::vector<std::array<double, 3>> got;  // lat, lon, hold
    for (const auto& item : plan.GetRoot().GetArray("mission/items"))
      if (item.GetInteger("command") == 16) {
        const auto p = item.GetArray("params");
        got.push_back({p[4].ToDouble(), p[5].ToDouble(), p[0].ToDouble()});
      }
    ASSERT_EQ(got.size(), u.points.size());
    for (size_t i = 0; i < got.size(); ++i) {
      EXPECT_NEAR(got[i][0], u.points[i].lat, 1e-7);
      EXPECT_NEAR(got[i][1], u.points[i].lon, 1e-7);
      EXPECT_EQ(got[i][2], u.points[i].kind == "transit" ? 0.0 : 4.0);
    }
    // .waypoints: rows with command 16 after home.
    std::istringstream in(test::read_file(dir + "/all-uav" + k + ".waypoints"));
    std::string line;
    std::getline(in, line);
    got.clear();
    while (std::getline(in, line)) {
      std::vector<std::string> f;
      std::istringstream ls(line);
      std::string cell;
      while (std::getline(ls, cell, '\t')) f.push_back(cell);
      ASSERT_EQ(f.size(), 12u);
      if (f[0] != "0" && f[3] == "16") got.push_back({std::stod(f[8]), std::stod(f[9]), std::stod(f[4])});
    }
    ASSERT_EQ(got.size(), u.points.size());
    for (size_t i = 0; i < got.size(); ++i) {
      EXPECT_NEAR(got[i][0], u.points[i].lat, 1e-7);
      EXPECT_NEAR(got[i][1], u.points[i].lon, 1e-7);
      EXPECT_EQ(got[i][2], u.points[i].kind == "transit" ? 0.0 : 4.0);
    }
  }
  // KML and GPX through OGR's readers.
  for (const char* ext : {"kml", "gpx"}) {
    geo::DatasetPtr ds(GDALDataset::Open((dir + "/all." + ext).c_str(), GDAL_OF_VECTOR));
    ASSERT_TRUE(ds) << ext;
    size_t n = 0;
    for (auto* layer : ds->GetLayers()) {
      // GPX extensions come back prefixed with their namespace ("heatcover_uav").
      const std::string prefix = std::string(ext) == "gpx" ? "heatcover_" : "";
      const int iu = layer->GetLayerDefn()->GetFieldIndex((prefix + "uav").c_str());
      const int is = layer->GetLayerDefn()->GetFieldIndex((prefix + "seq").c_str());
      if (iu < 0 || is < 0) continue;
      for (auto& f : *layer) {
        const OGRGeometry* g = f->GetGeometryRef();
        if (!g || wkbFlatten(g->getGeometryType()) != wkbPoint || !f->IsFieldSetAndNotNull(is)) continue;
        const auto& p = doc.uavs.at(f->GetFieldAsInteger(iu) - 1).points.at(f->GetFieldAsInteger(is));
        EXPECT_NEAR(g->toPoint()->getX(), p.lon, 1e-7) << ext;
        EXPECT_NEAR(g->toPoint()->getY(), p.lat, 1e-7) << ext;
        EXPECT_EQ(f->GetFieldAsDouble((prefix + "hold_s").c_str()), p.kind == "transit" ? 0.0 : 4.0) << ext;
        ++n;
      }
    }
    size_t expected = 0;
    for (const auto& u : doc.uavs) expected += u.points.size();
    EXPECT_EQ(n, expected) << ext;
  }
}

// plan | export through a real pipe gives the same files as exporting the routes that went
// through the pipe (tee keeps a copy), so the pipe changes nothing.
TEST_F(ExportCommandTest, PipeFromPlanEqualsFiles) {
  const std::string bin = shell_quote(HEATCOVER_BIN), heat = shell_quote(dir + "/heat.tif");
  const std::string plan =
      " plan " + heat + " --uavs 2 --endurance 600m --start-cell 1,1 --start-cell 6,6 --algorithm svrec -q -o - | tee ";
  auto r = run_shell(bin + plan + shell_quote(dir + "/a.geojson") + " | " + bin + " export - -o " +
                     shell_quote(dir + "/piped.kml") + " -q");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  r = run_shell(bin + plan + shell_quote(dir + "/b.geojson") + " | " + bin + " export - -o " +
                shell_quote(dir + "/piped.waypoints") + " -q");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  r = run_heatcover({"export", dir + "/a.geojson", "-o", dir + "/file.kml", "-q"});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  r = run_heatcover({"export", dir + "/b.geojson", "-o", dir + "/file.waypoints", "-q"});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_EQ(test::read_file(dir + "/piped.kml"), test::read_file(dir + "/file.kml"));
  for (const char* k : {"1", "2"}) {
    const std::string piped = test::read_file(dir + "/piped-uav" + k + ".waypoints");
    EXPECT_FALSE(piped.empty());
    EXPECT_EQ(piped, test::read_file(dir + "/file-uav" + k + ".waypoints"));
  }
  expect_valid(dir + "/piped.kml");
}

TEST_F(ExportCommandTest, Help) {
  const auto r = run_heatcover({"export", "--help"});
  EXPECT_EQ(r.exit_code, 0);
  EXPECT_NE(r.out.find("--firmware"), std::string::npos);
  EXPECT_NE(r.out.find("--amsl"), std::string::npos);
  EXPECT_NE(r.out.find("--dji-drone"), std::string::npos);
  EXPECT_NE(r.out.find("--max-waypoints"), std::string::npos);
  const auto formats = run_heatcover({"export", "--formats"});
  EXPECT_NE(formats.out.find("dji        .kmz"), std::string::npos) << formats.out;
  EXPECT_NE(formats.out.find("litchi     .csv"), std::string::npos) << formats.out;
}

}  // namespace
