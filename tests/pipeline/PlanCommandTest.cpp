// `heatcover plan` through the real binary: the routes file as independent readers see it
// (check-outputs, ogrinfo, our reader), lengths and rewards recomputed from the file and
// the heat raster, pipes, and every bad-input case (exit code, message, no output left).
#include <gtest/gtest.h>

#include <cmath>
#include <set>

#include "core/Units.hpp"
#include "export/RoutesGeoJson.hpp"
#include "geo/Gdal.hpp"
#include "geo/HeatRaster.hpp"
#include "plan/HeatGraph.hpp"
#include "plan/RandomMaps.hpp"
#include "support/Grids.hpp"
#include "support/TestSupport.hpp"

using namespace heatcover;
using heatcover::test::run_heatcover;
using heatcover::test::run_shell;
using heatcover::test::shell_quote;

namespace {

// A 30 x 40 clustered heat raster in UTM 18N near Port-au-Prince, with a no-data corner.
geo::HeatRaster make_heat() {
  geo::HeatRaster h = test::heat_on_grid(test::utm_grid(30, 40), plan::random_heat(30, 40, plan::MapKind::Clustered, 5));
  for (int r = 0; r < 3; ++r)
    for (int c = 0; c < 3; ++c) h.heat[r * 40 + c] = geo::kHeatNoData;
  return h;
}

std::string heat_file() {
  static const std::string path = [] {
    const std::string p = test::temp_dir("plan-cli") + "/heat.tif";
    geo::write_heat_raster(make_heat(), p, {});
    return p;
  }();
  return path;
}

// Metres between two lon/lat points through the grid CRS (independent of the planner).
struct Frame {
  geo::TransformPtr to_utm;
  geo::TransformPtr to_wgs;
  Frame() {
    geo::init_gdal();
    const OGRSpatialReference utm = test::utm18n();
    to_utm = geo::make_transform(geo::wgs84(), utm);
    to_wgs = geo::make_transform(utm, geo::wgs84());
  }
  std::pair<double, double> utm(double lon, double lat) const {
    double x = lon, y = lat;
    EXPECT_TRUE(to_utm->Transform(1, &x, &y));
    return {x, y};
  }
  std::pair<double, double> wgs(double x, double y) const {
    EXPECT_TRUE(to_wgs->Transform(1, &x, &y));
    return {x, y};
  }
};

// Everything an independent checker verifies on a routes file.
void check_routes(const std::string& path, const geo::HeatRaster& heat) {
  const auto chk = run_shell(std::string(HEATCOVER_CHECK_OUTPUTS) + " " + shell_quote(path));
  EXPECT_EQ(chk.exit_code, 0) << chk.out;
  EXPECT_NE(chk.out.find("0 errors"), std::string::npos) << chk.out;
  const out::RoutesDocument doc = out::read_routes_geojson(path);
  const Frame frame;
  std::set<std::pair<int, int>> covered;
  double total_r = 0, total_len = 0;
  for (const auto& u : doc.uavs) {
    double len_m = 0, r = 0;
    for (size_t i = 0; i < u.points.size(); ++i) {
      const auto& p = u.points[i];
      // Coordinates are the cell centre (within 0.5 m).
      const auto xy = frame.utm(p.lon, p.lat);
      EXPECT_NEAR(xy.first, heat.grid.center(p.row, p.col).x, 0.5);
      EXPECT_NEAR(xy.second, heat.grid.center(p.row, p.col).y, 0.5);
      if (i > 0) {
        const auto a = frame.utm(u.points[i - 1].lon, u.points[i - 1].lat);
        len_m += std::hypot(xy.first - a.first, xy.second - a.second);
      }
      EXPECT_NEAR(p.cum_length_m, len_m, 0.5 * double(i + 1));
      if (p.kind != "transit") {
        EXPECT_TRUE(covered.insert({p.row, p.col}).second) << "cell covered twice";
        const double rr = plan::reward_from_heat(heat.heat[size_t(p.row) * heat.grid.cols + p.col]);
        EXPECT_DOUBLE_EQ(p.reward, rr);
        r += rr;
      } else {
        EXPECT_EQ(p.reward, 0);
      }
    }
    EXPECT_NEAR(u.length_m, len_m, 0.5 * double(u.points.size()));
    if (u.endurance_m > 0) {
      EXPECT_LE(u.length_m, u.endurance_m + 1e-6);
    }
    EXPECT_NEAR(u.reward, r, 1e-6);
    total_r += r;
    total_len += u.length_m;
  }
  EXPECT_NEAR(doc.total_reward, total_r, 1e-6);
  EXPECT_NEAR(doc.total_length_m, total_len, 1e-3);
  int vertices = 0;
  for (float h : heat.heat) vertices += h >= 0;
  EXPECT_NEAR(doc.cover_rate, double(covered.size()) / vertices, 1e-12);
}

}  // namespace

TEST(PlanCommand, EveryAlgorithmWritesAValidRoutesFile) {
  const geo::HeatRaster heat = make_heat();
  for (const std::string algo : {"zigzag", "greedy", "heuristic-greedy", "svrec"}) {
    const std::string out = test::temp_dir("plan-algo") + "/routes.geojson";
    const auto r = run_heatcover({"plan", heat_file(), "-o", out, "--uavs", "3", "--endurance", "2.5km",
                                  "--algorithm", algo, "--seed", "4"});
    ASSERT_EQ(r.exit_code, 0) << r.err;
    EXPECT_NE(r.err.find("R = "), std::string::npos) << r.err;  // fleet summary on stderr
    EXPECT_TRUE(r.out.empty());
    check_routes(out, heat);
    const auto doc = out::read_routes_geojson(out);
    EXPECT_EQ(doc.algorithm, algo);
    EXPECT_EQ(doc.uavs.size(), 3u);
  }
}

TEST(PlanCommand, LaunchPointsAndOgrinfo) {
  const geo::HeatRaster heat = make_heat();
  const Frame frame;
  const auto ll = frame.wgs(heat.grid.center(10, 20).x, heat.grid.center(10, 20).y);
  char launch[64];
  std::snprintf(launch, sizeof launch, "%.8f,%.8f", ll.first, ll.second);
  const std::string out = test::temp_dir("plan-launch") + "/routes.geojson";
  const auto r = run_heatcover({"plan", heat_file(), "-o", out, "--uavs", "2", "--endurance", "1200m",
                                "--endurance", "2km", "--launch", launch, "--iterations", "100"});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  check_routes(out, heat);
  const auto doc = out::read_routes_geojson(out);
  ASSERT_EQ(doc.uavs.size(), 2u);
  for (const auto& u : doc.uavs) {
    EXPECT_EQ(u.points[0].row, 10);
    EXPECT_EQ(u.points[0].col, 20);
  }
  EXPECT_EQ(doc.uavs[0].points[0].kind, "launch");
  EXPECT_EQ(doc.uavs[1].points[0].kind, "transit");  // the second UAV launches on a covered cell
  EXPECT_DOUBLE_EQ(doc.uavs[0].endurance_m, 1200);
  EXPECT_DOUBLE_EQ(doc.uavs[1].endurance_m, 2000);
  const auto info = run_shell("ogrinfo -ro -al -so " + shell_quote(out));
  ASSERT_EQ(info.exit_code, 0);
  const int features = 2 + int(doc.uavs[0].points.size() + doc.uavs[1].points.size());
  EXPECT_NE(info.out.find("Feature Count: " + std::to_string(features)), std::string::npos) << info.out;
}

TEST(PlanCommand, TimeBudgetAndReturn) {
  const geo::HeatRaster heat = make_heat();
  const std::string out = test::temp_dir("plan-time") + "/routes.geojson";
  // The paper's time model: length / speed + hover x covered cells.
  // A fixed amount of optimiser work: the same routes on every machine, however loaded.
  const auto r = run_heatcover({"plan", heat_file(), "-o", out, "--endurance", "4min", "--start-cell",
                                "15,20", "--return", "--speed", "10m/s", "--hover", "3s", "--vehicle", "paper",
                                "--iterations", "300"});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  check_routes(out, heat);
  const auto doc = out::read_routes_geojson(out);
  const auto& u = doc.uavs[0];
  EXPECT_DOUBLE_EQ(u.endurance_s, 240);
  EXPECT_LE(u.duration_s, 240 + 1e-6);
  // Exported to the millimetre and the millisecond; times are ground lengths (at most 0.6%
  // more than grid lengths) / speed.
  EXPECT_GE(u.duration_s, u.length_m / 10 + 3 * u.covered_cells - 1e-3);
  EXPECT_LE(u.duration_s, 1.006 * u.length_m / 10 + 3 * u.covered_cells + 1e-3);
  EXPECT_GT(u.duration_s, 200);  // the budget is used, not wasted
  EXPECT_EQ(u.points.back().row, 15);
  EXPECT_EQ(u.points.back().col, 20);
  EXPECT_TRUE(doc.return_to_launch);
  EXPECT_EQ(doc.vehicle, "paper");
  EXPECT_DOUBLE_EQ(doc.speed_mps, 10);
  EXPECT_DOUBLE_EQ(doc.hover_s, 3);
  // eta of the last waypoint = the route's duration minus the last hover (none: transit).
  EXPECT_NEAR(u.points.back().eta_s, u.duration_s, 1e-3);

  // The default quadcopter: take-off, climb, stop-and-go at every cell, descent and landing
  // all come out of the same 4 minutes, so fewer cells fit.
  const std::string quad = test::temp_dir("plan-time") + "/quad.geojson";
  const auto q = run_heatcover({"plan", heat_file(), "-o", quad, "--endurance", "4min", "--start-cell", "15,20",
                                "--speed", "10m/s", "--hover", "3s", "--iterations", "300"});
  ASSERT_EQ(q.exit_code, 0) << q.err;
  const auto qd = out::read_routes_geojson(quad);
  const auto& v = qd.uavs[0];
  EXPECT_EQ(qd.vehicle, "quadcopter");
  EXPECT_LE(v.duration_s, 240 + 1e-6);
  EXPECT_LT(v.covered_cells, u.covered_cells);
  // Take-off 5 s + climb 40 m at 2.5 m/s before waypoint 0; descent at 1.5 m/s + landing 10 s after the last.
  EXPECT_NEAR(v.points.front().eta_s, 21, 1e-3);
  EXPECT_NEAR(v.duration_s - v.points.back().eta_s, 40 / 1.5 + 10, 2e-3);
  EXPECT_GT(v.duration_s, v.length_m / 10 + 3 * v.covered_cells + 21 + 36);
}

TEST(PlanCommand, PipesGiveTheSameRoutesAsFiles) {
  const std::string dir = test::temp_dir("plan-pipe");
  const std::string file_out = dir + "/routes.geojson";
  // The default optimiser is reproducible for a fixed iteration count (not a time limit).
  const auto a = run_heatcover({"plan", heat_file(), "-o", file_out, "--uavs", "2", "--endurance", "2km", "--iterations", "100"});
  ASSERT_EQ(a.exit_code, 0) << a.err;
  const auto b = run_shell("cat " + shell_quote(heat_file()) + " | " + shell_quote(HEATCOVER_BIN) +
                           " plan - -o - --uavs 2 --endurance 2km --iterations 100 -q");
  ASSERT_EQ(b.exit_code, 0) << b.err;
  EXPECT_TRUE(b.err.empty()) << b.err;  // -q
  EXPECT_EQ(b.out, test::read_file(file_out));
  // Deterministic: the same command gives the same bytes.
  const std::string again = dir + "/again.geojson";
  ASSERT_EQ(run_heatcover({"plan", heat_file(), "-o", again, "--uavs", "2", "--endurance", "2km", "--iterations", "100"}).exit_code, 0);
  EXPECT_EQ(test::read_file(again), test::read_file(file_out));
}

TEST(PlanCommand, ThreadsRepeatForAnIterationCount) {
  const std::string dir = test::temp_dir("plan-threads");
  auto plan = [&](const std::string& name, std::vector<std::string> extra, const std::string& env = "") {
    std::string cmd = env + " " + shell_quote(HEATCOVER_BIN) + " plan " + shell_quote(heat_file()) + " -o " +
                      shell_quote(dir + "/" + name) + " --uavs 2 --endurance 2km --iterations 100 -q";
    for (const auto& e : extra) cmd += " " + e;
    const auto r = run_shell(cmd);
    EXPECT_EQ(r.exit_code, 0) << r.err;
    return test::read_file(dir + "/" + name);
  };
  // Two threads: the same bytes twice; one thread by option or by GDAL_NUM_THREADS alike.
  EXPECT_EQ(plan("a.geojson", {"--threads", "2"}), plan("b.geojson", {"--threads", "2"}));
  EXPECT_EQ(plan("c.geojson", {"--threads", "1"}), plan("d.geojson", {}, "GDAL_NUM_THREADS=1"));
  const auto bad = run_shell("GDAL_NUM_THREADS=zero " + shell_quote(HEATCOVER_BIN) + " plan " + shell_quote(heat_file()) +
                             " -o " + shell_quote(dir + "/e.geojson") + " --endurance 2km --iterations 10");
  EXPECT_EQ(bad.exit_code, 2) << bad.err;
  EXPECT_NE(bad.err.find("GDAL_NUM_THREADS"), std::string::npos) << bad.err;
  EXPECT_FALSE(test::file_exists(dir + "/e.geojson"));
}

TEST(PlanCommand, BadInputsFailCleanly) {
  const std::string dir = test::temp_dir("plan-bad");
  const std::string out = dir + "/routes.geojson";
  struct Bad {
    std::vector<std::string> args;
    int code;
    std::string message;
  };
  const std::vector<Bad> cases = {
      {{"--endurance", "30m"}, 6, "too short for one 40 m step"},
      {{"--endurance", "5s"}, 6, "too short"},
      {{"--endurance", "1km", "--launch", "10,10"}, 6, "outside the heat raster"},
      {{"--endurance", "1km", "--start-cell", "1,1"}, 6, "no-data"},
      {{"--endurance", "1km", "--start-cell", "30,0"}, 6, "outside the heat raster"},
      {{"--endurance", "1km", "--algorithm", "astar"}, 2, "unknown algorithm"},
      {{"--endurance", "1km", "--uavs", "3", "--launch", "1,1", "--launch", "2,2"}, 2, "--launch given 2 times"},
      {{"--endurance", "ten"}, 2, "--endurance"},
      {{"--endurance", "-5km"}, 2, "positive"},
      {{}, 2, "--endurance is required"},
      {{"--endurance", "1km", "--box", "4"}, 2, "--box"},
      {{"--endurance", "1km", "--order", "random"}, 2, "--order"},
      {{"--endurance", "1km", "--time-limit", "-1s"}, 2, "--time-limit must not be negative"},
      {{"--endurance", "1km", "--iterations", "-5"}, 2, "--iterations must not be negative"},
  };
  for (const auto& c : cases) {
    std::vector<std::string> args = {"plan", heat_file(), "-o", out};
    args.insert(args.end(), c.args.begin(), c.args.end());
    const auto r = run_heatcover(args);
    EXPECT_EQ(r.exit_code, c.code) << c.message << ": " << r.err;
    EXPECT_NE(r.err.find(c.message), std::string::npos) << r.err;
    EXPECT_EQ(r.err.rfind("ERROR: ", 0), 0u) << r.err;
    EXPECT_FALSE(test::file_exists(out)) << c.message;
  }
  EXPECT_TRUE(test::list_dir(dir).empty());  // no temporary left behind
  // Missing input: exit 3, names the file.
  const auto m = run_heatcover({"plan", dir + "/nope.tif", "-o", out, "--endurance", "1km"});
  EXPECT_EQ(m.exit_code, 3);
  EXPECT_NE(m.err.find("nope.tif"), std::string::npos);
  // An existing output is not touched without --overwrite.
  test::run_shell("echo keep > " + shell_quote(out));
  const auto e = run_heatcover({"plan", heat_file(), "-o", out, "--endurance", "1km"});
  EXPECT_EQ(e.exit_code, 7);
  EXPECT_EQ(test::read_file(out), "keep\n");
  EXPECT_EQ(run_heatcover({"plan", heat_file(), "-o", out, "--endurance", "1km", "--overwrite", "--iterations", "100"})
                .exit_code,
            0);
}

// No-fly zones that miss the grid (a CRS mix-up) still give a plan, with a warning.
TEST(PlanCommand, NoFlyZonesOffTheGridAreReported) {
  const std::string dir = test::temp_dir("plan-nofly-off");
  const std::string zones = dir + "/zones.geojson";
  test::run_shell("echo '{\"type\":\"FeatureCollection\",\"features\":[{\"type\":\"Feature\",\"properties\":{},"
                  "\"geometry\":{\"type\":\"Polygon\",\"coordinates\":[[[0,0],[1,0],[1,1],[0,1],[0,0]]]}}]}' > " +
                  shell_quote(zones));
  const auto r = run_heatcover({"plan", heat_file(), "-o", dir + "/routes.geojson", "--endurance", "1km", "--no-fly", zones,
                                "--iterations", "100"});
  EXPECT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(r.err.find("no no-fly polygon touches the grid"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("zones.geojson"), std::string::npos) << r.err;
}

TEST(PlanCommand, HelpListsTheOptions) {
  const auto r = run_heatcover({"plan", "--help"});
  EXPECT_EQ(r.exit_code, 0);
  for (const std::string o : {"--endurance", "--launch", "--start-cell", "--algorithm", "--r-th", "--box",
                              "--order", "--return", "--altitude", "--speed", "--hover", "--seed"})
    EXPECT_NE(r.out.find(o), std::string::npos) << o;
}
