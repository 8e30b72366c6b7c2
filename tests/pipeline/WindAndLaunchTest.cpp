// --wind and --stagger through pipeline::plan_mission on a small synthetic raster: the etas
// against an independent integration of the legs' ground speeds from the routes' lon/lat,
// every UAV within its endurance in the wind, still air as today, the impossible headwind
// refused, and the arrivals at a shared launch spaced by the stagger.
#include "pipeline/WindAndLaunch.hpp"

#include <gtest/gtest.h>

#include <cmath>

#include "core/Error.hpp"
#include "geo/Gdal.hpp"
#include "support/Grids.hpp"
#include "support/TestSupport.hpp"

using namespace heatcover;

namespace {

constexpr double kDeg = 3.14159265358979323846 / 180;

geo::HeatRaster heat_12x14() {
  std::vector<float> heat;
  for (int i = 0; i < 12 * 14; ++i) heat.push_back(float((i * 7) % 5) / 4.0f);
  return test::heat_on_grid(test::utm_grid(12, 14), heat);
}

pipeline::PlanOptions options() {
  pipeline::PlanOptions o;
  o.heat_path = "heat.tif";
  o.uavs = 2;
  o.endurance = {heatcover::Budget{heatcover::Budget::Kind::Duration, 300}};
  o.start_cells = {{6, 7}, {2, 3}};
  o.vehicle = plan::VehicleProfile{};  // the paper's model: legs at cruise, hovers
  o.planner.time_limit_s = 0;
  o.planner.max_iterations = 100;
  return o;
}

// Great-circle length and initial bearing, as a checker reading the file would compute them.
void leg(const out::RoutePoint& a, const out::RoutePoint& b, double& d_m, double& bearing_deg) {
  const double p1 = a.lat * kDeg, p2 = b.lat * kDeg, dl = (b.lon - a.lon) * kDeg;
  const double h = std::pow(std::sin((p2 - p1) / 2), 2) + std::cos(p1) * std::cos(p2) * std::pow(std::sin(dl / 2), 2);
  d_m = 2 * 6371008.8 * std::asin(std::sqrt(h));
  bearing_deg = std::atan2(std::sin(dl) * std::cos(p2), std::cos(p1) * std::sin(p2) - std::sin(p1) * std::cos(p2) * std::cos(dl)) / kDeg;
}

std::string routes_text(const pipeline::PlannedMission& m, const std::string& name) {
  const std::string path = test::temp_dir("wind-and-launch") + "/" + name;
  out::write_routes_geojson(m.routes, path, {true});
  return test::read_file(path);
}

}  // namespace

TEST(WindAndLaunch, EtasMatchAnIndependentIntegration) {
  geo::init_gdal();
  auto o = options();
  o.wind = plan::parse_wind("8m/s@270deg");
  const auto m = pipeline::plan_mission(heat_12x14(), o, no_progress());
  ASSERT_EQ(m.routes.uavs.size(), 2u);
  EXPECT_DOUBLE_EQ(m.routes.wind_speed_mps, 8);
  EXPECT_DOUBLE_EQ(m.routes.wind_from_deg, 270);
  EXPECT_FALSE(m.routes.wind_worst_case);
  for (const auto& ur : m.routes.uavs) {
    ASSERT_GT(ur.points.size(), 3u);
    double t = ur.start_s;
    for (size_t i = 1; i < ur.points.size(); ++i) {
      const auto& a = ur.points[i - 1];
      double d = 0, b = 0;
      leg(a, ur.points[i], d, b);
      const double g = plan::ground_speed_mps(15, 8, 270, b);
      EXPECT_NEAR(ur.points[i].ground_speed_mps, g, 0.01 * g);
      t += (a.kind == "transit" ? 0 : 2.0) + d / g;
      EXPECT_NEAR(ur.points[i].eta_s, t, 0.01 * t) << "uav " << ur.uav << " waypoint " << i;
    }
    t += ur.points.back().kind == "transit" ? 0 : 2.0;
    EXPECT_NEAR(ur.flight_time_s, t - ur.start_s, 0.01 * t);
    EXPECT_LE(t - ur.start_s, 300.0);  // within the endurance in that wind
    EXPECT_LE(ur.flight_time_s, 300.0);
    EXPECT_GE(ur.worst_wind_from_deg, 0);
    EXPECT_DOUBLE_EQ(ur.duration_s, ur.flight_time_s);
  }
  // The wind members read back.
  const std::string path = test::temp_dir("wind-and-launch") + "/wind.geojson";
  out::write_routes_geojson(m.routes, path, {true});
  const out::RoutesDocument back = out::read_routes_geojson(path);
  EXPECT_DOUBLE_EQ(back.wind_speed_mps, 8);
  EXPECT_DOUBLE_EQ(back.wind_from_deg, 270);
  EXPECT_DOUBLE_EQ(back.uavs[0].flight_time_s, m.routes.uavs[0].flight_time_s);
  EXPECT_DOUBLE_EQ(back.uavs[0].points[1].ground_speed_mps, m.routes.uavs[0].points[1].ground_speed_mps);
}

TEST(WindAndLaunch, WithoutADirectionEachRouteInItsWorst) {
  geo::init_gdal();
  auto o = options();
  o.wind = plan::parse_wind("8m/s");
  const auto m = pipeline::plan_mission(heat_12x14(), o, no_progress());
  EXPECT_TRUE(m.routes.wind_worst_case);
  for (size_t v = 0; v < m.plan.routes.size(); ++v) {
    const auto& ur = m.routes.uavs[v];
    for (int from = 0; from < 360; from += 15) {
      const auto f = plan::route_wind_flight(m.plan.routes[v], m.fleet.uavs[v].budget, 8, from, m.grid_north_deg);
      EXPECT_GE(ur.flight_time_s + 1e-3, f.times.duration_s) << from;
    }
    EXPECT_NEAR(ur.worst_wind_from_deg, m.worst_flights[v].from_deg, 1e-9);
    EXPECT_LE(ur.flight_time_s, 300.0);
  }
  EXPECT_NE(routes_text(m, "worst.geojson").find("\"worst_case\": true"), std::string::npos);
}

TEST(WindAndLaunch, StillAirIsToday) {
  geo::init_gdal();
  auto o = options();
  const auto today = pipeline::plan_mission(heat_12x14(), o, no_progress());
  o.wind = plan::parse_wind("0m/s@270deg");
  const auto calm = pipeline::plan_mission(heat_12x14(), o, no_progress());
  const std::string a = routes_text(today, "today.geojson"), b = routes_text(calm, "calm.geojson");
  EXPECT_EQ(a, b);
  for (const char* key : {"wind", "ground_speed_mps", "flight_time_s", "land_s", "hold_s"})
    EXPECT_EQ(a.find(key), std::string::npos) << key;
  // A wind changes the plan's budget, so the same options plan less or the same.
  o.wind = plan::parse_wind("8m/s@270deg");
  const auto windy = pipeline::plan_mission(heat_12x14(), o, no_progress());
  EXPECT_LE(windy.metrics.total_reward, today.metrics.total_reward + 1e-9);
}

TEST(WindAndLaunch, ImpossibleHeadwindIsRefused) {
  auto o = options();
  o.wind = plan::parse_wind("20m/s@270deg");
  try {
    pipeline::plan_mission(heat_12x14(), o, no_progress());
    ADD_FAILURE() << "planned into a 20 m/s wind at 15 m/s";
  } catch (const Error& e) {
    EXPECT_EQ(e.code(), ExitCode::Infeasible);
    EXPECT_NE(e.message().find("--wind 20.0 m/s from 270 deg is at or above the cruise airspeed 15.0 m/s"), std::string::npos)
        << e.message();
    EXPECT_EQ(e.message().find('\n'), std::string::npos);
  }
  o.wind = plan::parse_wind("15m/s");
  EXPECT_THROW(pipeline::validate(o), Error);
  // Values only a library caller can give: usage errors.
  o.wind = plan::Wind{-1, 90, false};
  EXPECT_NE(test::usage_error([&] { pipeline::validate(o); }).find("--wind"), std::string::npos);
  o.wind = plan::Wind{5, 361, false};
  EXPECT_NE(test::usage_error([&] { pipeline::validate(o); }).find("--wind"), std::string::npos);
}

TEST(WindAndLaunch, ArrivalsAtASharedLaunchAreSpaced) {
  geo::init_gdal();
  for (const double step : {5.0, 0.0}) {
    auto o = options();
    o.uavs = 3;
    o.start_cells = {{6, 7}};
    o.vehicle = plan::default_quadcopter();
    o.endurance = {heatcover::Budget{heatcover::Budget::Kind::Duration, 420}};
    o.stagger_s = 30;
    o.altitude_step_m = step;
    o.min_separation_m = 20;
    o.wind = plan::parse_wind("6m/s@200deg");
    const auto m = pipeline::plan_mission(heat_12x14(), o, no_progress());
    const auto& r = m.routes.uavs;
    ASSERT_EQ(r.size(), 3u);
    for (size_t a = 0; a < r.size(); ++a) {
      EXPECT_NEAR(r[a].land_s, r[a].start_s + r[a].duration_s, 1e-3);
      EXPECT_EQ(r[a].hold_s, 0);
      EXPECT_LE(r[a].duration_s, 420.0);
      for (size_t b = a + 1; b < r.size(); ++b) {
        EXPECT_GE(std::fabs(r[a].land_s - r[b].land_s), 30 - 1e-3) << "step " << step;
        EXPECT_GE(std::fabs(r[a].points.back().eta_s - r[b].points.back().eta_s), 30 - 1e-3) << "step " << step;
        EXPECT_GE(std::fabs(r[a].start_s - r[b].start_s), 30 - 1e-3) << "step " << step;
      }
    }
    // Accepted with --min-separation: no two UAVs on one layer closer than 20 m.
    if (m.separation.shared_layer) {
      EXPECT_GE(m.separation.min_m, 20.0);
    }
    const auto lines = pipeline::landing_order_lines(m);
    ASSERT_EQ(lines.size(), 1u);
    EXPECT_EQ(lines[0].rfind("landing order at row 6 col 7: uav ", 0), 0u) << lines[0];
  }
}

TEST(WindAndLaunch, WarnsWhenUavsMeetWithoutMinSeparation) {
  geo::init_gdal();
  auto o = options();
  o.start_cells = {{6, 7}};
  testing::internal::CaptureStderr();
  const auto m = pipeline::plan_mission(heat_12x14(), o, no_progress());
  const std::string err = testing::internal::GetCapturedStderr();
  ASSERT_TRUE(m.separation.shared_layer);
  EXPECT_LT(m.separation.min_m, 20);
  EXPECT_NE(err.find("warning: "), std::string::npos) << err;
  EXPECT_NE(err.find("(under 20 m)"), std::string::npos) << err;
}
