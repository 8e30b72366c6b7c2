// pipeline::plan_mission as a library call (no binary): a heat raster file (and one in memory), the
// fleet it builds, and the routes document's coordinates, lengths and times.
#include "pipeline/PlanMission.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <functional>

#include "core/Error.hpp"
#include "geo/Gdal.hpp"
#include "support/Grids.hpp"
#include "support/TestSupport.hpp"

using namespace heatcover;

namespace {

geo::HeatRaster heat_10x12() {
  std::vector<float> heat;
  for (int i = 0; i < 120; ++i) heat.push_back(float((i * 7) % 5) / 4.0f);
  geo::HeatRaster h = test::heat_on_grid(test::utm_grid(10, 12), heat);
  h.heat[0] = geo::kHeatNoData;
  return h;
}

pipeline::PlanOptions options() {
  pipeline::PlanOptions o;
  o.heat_path = "heat.tif";  // replaced where a file is read
  o.uavs = 2;
  o.endurance = {heatcover::Budget{heatcover::Budget::Kind::Length, 800}};
  o.start_cells = {{5, 5}, {2, 9}};
  return o;
}

}  // namespace

TEST(PlanMission, PlansFromARasterFile) {
  geo::init_gdal();
  auto o = options();
  o.heat_path = test::temp_dir("plan-mission") + "/heat.tif";
  // The default planner is the optimiser; a fixed iteration count keeps the run short
  // and reproducible.
  o.planner.time_limit_s = 0;
  o.planner.max_iterations = 200;
  geo::write_heat_raster(heat_10x12(), o.heat_path, {});
  const auto m = pipeline::plan_mission(o, no_progress());
  ASSERT_EQ(m.fleet.uavs.size(), 2u);
  // 800 m / 40 m, scaled to the longest ground length of a grid step (geodesic or great
  // circle; near 18.4 N the sphere's north-south metre is 0.46% longer than the ellipsoid's).
  const double factor = m.fleet.uavs[0].budget.ground_factor;
  EXPECT_GT(factor, 1.0);
  EXPECT_LT(factor, 1.006);
  EXPECT_DOUBLE_EQ(m.fleet.uavs[0].budget.max_length_cells, 800 / (40 * factor));
  EXPECT_TRUE(m.fleet.uavs[0].return_to_start);  // the default
  EXPECT_EQ(m.fleet.uavs[1].start, (plan::Cell{2, 9}));
  EXPECT_TRUE(plan::check_plan(m.graph, m.fleet, m.plan).empty());
  ASSERT_EQ(m.routes.uavs.size(), 2u);
  EXPECT_EQ(m.routes.algorithm, "best");
  EXPECT_DOUBLE_EQ(m.routes.total_reward, m.metrics.total_reward);
  EXPECT_EQ(m.graph.vertex_count(), 119);
  // Waypoint 0 of UAV 1 is at the centre of cell (5, 5), in WGS84.
  const OGRSpatialReference utm = test::utm18n();
  auto to_utm = geo::make_transform(geo::wgs84(), utm);
  const auto& p0 = m.routes.uavs[0].points[0];
  double x = p0.lon, y = p0.lat;
  ASSERT_TRUE(to_utm->Transform(1, &x, &y));
  EXPECT_NEAR(x, 780000 + 5.5 * 40, 0.01);
  EXPECT_NEAR(y, 2040000 - 5.5 * 40, 0.01);
  for (const auto& u : m.routes.uavs) {
    EXPECT_LE(u.length_m, 800 + 1e-6);
    EXPECT_NEAR(u.points.back().cum_length_m, u.length_m, 1e-6);
    EXPECT_DOUBLE_EQ(u.endurance_m, 800);
  }
}

TEST(PlanMission, FleetErrorsAreInfeasibleOrUsage) {
  const geo::HeatRaster h = heat_10x12();
  auto code = [&](pipeline::PlanOptions o) {
    try {
      pipeline::plan_mission(h, o, no_progress());
    } catch (const Error& e) {
      return e.code();
    }
    return ExitCode::Ok;
  };
  auto o = options();
  o.start_cells = {{0, 0}, {1, 1}};  // (0,0) is no-data
  EXPECT_EQ(code(o), ExitCode::Infeasible);
  o = options();
  o.start_cells = {{10, 0}};
  EXPECT_EQ(code(o), ExitCode::Infeasible);
  o = options();
  o.endurance = {heatcover::Budget{heatcover::Budget::Kind::Length, 60}};
  o.return_to_launch = true;  // one step there and back needs 80 m
  EXPECT_EQ(code(o), ExitCode::Infeasible);
  o = options();
  o.launch_lonlat = {{-72.3, 18.4}};
  EXPECT_EQ(code(o), ExitCode::Usage);  // both --launch and --start-cell
  o.start_cells.clear();
  EXPECT_EQ(code(o), ExitCode::Infeasible);  // far outside the raster
  o = options();
  o.algorithm = "nope";
  EXPECT_EQ(code(o), ExitCode::Usage);
  o = options();
  o.start_cells.clear();  // random start cells from the seed, always usable
  o.seed = 99;
  EXPECT_EQ(code(o), ExitCode::Ok);
}

namespace {
using test::usage_error;  // tests/support/TestSupport.hpp
}  // namespace

// The range checks are the library's: what `plan` refuses, pipeline::validate refuses too,
// with the same message, before any file is read.
TEST(PlanMissionValidate, RefusesWhatTheCommandLineRefuses) {
  EXPECT_NO_THROW(pipeline::validate(options()));
  const std::vector<std::pair<std::function<void(pipeline::PlanOptions&)>, std::string>> cases = {
      {[](pipeline::PlanOptions& o) { o.planner.time_limit_s = -1; }, "plan: --time-limit must not be negative"},
      {[](pipeline::PlanOptions& o) { o.planner.max_iterations = -5; }, "--iterations must not be negative"},
      {[](pipeline::PlanOptions& o) { o.planner.box = 4; }, "--box must be an odd number"},
      {[](pipeline::PlanOptions& o) { o.planner.threads = 0; }, "--threads must be 1 or more"},
      {[](pipeline::PlanOptions& o) { o.camera_hfov_deg = 200; o.camera_vfov_deg = 60; }, "--camera-hfov must be between 0 and 180 degrees"},
      {[](pipeline::PlanOptions& o) { o.camera_hfov_deg = 80; }, "give both --camera-hfov and --camera-vfov"},
      {[](pipeline::PlanOptions& o) { o.sorties = 0; }, "--sorties must be 1 or more"},
      {[](pipeline::PlanOptions& o) { o.sorties = 2; o.return_to_launch = false; }, "drop --no-return"},
      {[](pipeline::PlanOptions& o) { o.turnaround_s = -60; }, "--turnaround must not be negative"},
      {[](pipeline::PlanOptions& o) { o.max_range_m = -1; }, "--max-range must be positive"},
      {[](pipeline::PlanOptions& o) { o.altitude_m = 0; }, "--altitude must be positive"},
      {[](pipeline::PlanOptions& o) { o.speed_mps = 0; }, "--speed must be positive"},
      {[](pipeline::PlanOptions& o) { o.uavs = 0; }, "--uavs must be between 1 and"},
  };
  for (const auto& [change, message] : cases) {
    pipeline::PlanOptions o = options();
    change(o);
    const std::string what = usage_error([&] { pipeline::validate(o); });
    EXPECT_NE(what.find(message), std::string::npos) << what;
    // plan_mission refuses before it reads the (missing) raster.
    o.heat_path = "/nonexistent/heat.tif";
    EXPECT_EQ(usage_error([&] { pipeline::plan_mission(o, no_progress()); }), what);
  }
}
