// The wind triangle against closed forms (a square route, the wind from each side), the
// budget bound against the model on random routes, still air against the still-air model,
// and the --wind parser's good and bad inputs.
#include "plan/Wind.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <random>

#include "core/Error.hpp"
#include "plan/Metrics.hpp"

using namespace heatcover::plan;

namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

// The paper's model: instant acceleration, no take-off or landing time, no hover.
Budget paper_budget() {
  Budget b;
  b.cell_size_m = 40;
  b.speed_mps = 15;
  b.hover_s = 0;
  return b;
}

Route square(int side) {
  // East, south, west, north: back to the launch.
  Route r;
  r.waypoints = {{{5, 5}, WaypointKind::Launch, 1},
                 {{5, 5 + side}, WaypointKind::Cover, 1},
                 {{5 + side, 5 + side}, WaypointKind::Cover, 1},
                 {{5 + side, 5}, WaypointKind::Cover, 1},
                 {{5, 5}, WaypointKind::Transit, 0}};
  return r;
}

Route random_route(std::mt19937& rng, bool closed) {
  std::uniform_int_distribution<int> cell(0, 30);
  Route r;
  r.waypoints.push_back({{15, 15}, WaypointKind::Launch, 1});
  const int n = 3 + int(rng() % 20);
  for (int i = 0; i < n; ++i) {
    Cell c{cell(rng), cell(rng)};
    if (c == r.waypoints.back().cell) c.col = (c.col + 1) % 31;
    r.waypoints.push_back({c, rng() % 3 ? WaypointKind::Cover : WaypointKind::Transit, 1});
  }
  if (closed && r.waypoints.back().cell != Cell{15, 15}) r.waypoints.push_back({{15, 15}, WaypointKind::Transit, 0});
  return r;
}

}  // namespace

TEST(Wind, GroundSpeedByHand) {
  // A west wind (from 270) of 8 m/s at 15 m/s airspeed.
  EXPECT_NEAR(ground_speed_mps(15, 8, 270, 270), 7, 1e-12);   // into it
  EXPECT_NEAR(ground_speed_mps(15, 8, 270, 90), 23, 1e-12);   // with it
  EXPECT_NEAR(ground_speed_mps(15, 8, 270, 0), std::sqrt(161.0), 1e-12);  // across it: crab angle
  EXPECT_NEAR(ground_speed_mps(15, 8, 270, 180), std::sqrt(161.0), 1e-12);
  // 45 deg off the headwind: wa = -8 cos 45, wc = 8 sin 45.
  const double h = 8 / std::sqrt(2.0);
  EXPECT_NEAR(ground_speed_mps(15, 8, 270, 315), std::sqrt(225 - h * h) - h, 1e-12);
  EXPECT_NEAR(ground_speed_mps(15, 0, 123, 45), 15, 1e-12);
  // Headwind at or above the airspeed: no ground speed.
  EXPECT_LE(ground_speed_mps(15, 20, 270, 270), 0);
  EXPECT_LE(ground_speed_mps(15, 15, 270, 270), 0);
}

TEST(Wind, SquareRouteFromEachSide) {
  const Budget b = paper_budget();
  const int side = 10;
  const double d = side * 40.0, va = 15, w = 8;
  const double up = d / (va - w), down = d / (va + w), across = d / std::sqrt(va * va - w * w);
  // Legs: east, south, west, north. The wind from each side makes one leg a headwind.
  struct Case {
    double from;
    double leg[4];
  };
  const Case cases[] = {{0, {across, down, across, up}},
                        {90, {up, across, down, across}},
                        {180, {across, up, across, down}},
                        {270, {down, across, up, across}}};
  for (const Case& c : cases) {
    const WindFlight f = route_wind_flight(square(side), b, w, c.from, 0);
    ASSERT_TRUE(f.flyable);
    ASSERT_EQ(f.times.eta_s.size(), 5u);
    double t = 0;
    for (int k = 0; k < 4; ++k) {
      t += c.leg[k];
      EXPECT_NEAR(f.times.eta_s[size_t(k + 1)], t, 1e-9) << "from " << c.from << " leg " << k;
      EXPECT_NEAR(f.ground_speed_mps[size_t(k + 1)], d / c.leg[k], 1e-9);
    }
    EXPECT_NEAR(f.times.duration_s, up + down + 2 * across, 1e-9);
    EXPECT_NEAR(f.air_length_m, va * (up + down + 2 * across), 1e-6);
    // The closed-route bound: at most the still-air time x va^2 / (va^2 - w^2).
    EXPECT_LE(f.times.duration_s, 4 * d / va * wind_time_factor(va, w, true) + 1e-9);
  }
  // A grid whose north is 90 deg east of true north turns the legs: the east leg now flies
  // south, so a wind from the south is its headwind.
  const WindFlight turned = route_wind_flight(square(side), b, w, 180, 90);
  EXPECT_NEAR(turned.times.eta_s[1], up, 1e-9);
  // The worst direction: no sampled direction is longer.
  const WindFlight worst = worst_wind_flight(square(side), b, w, 0);
  for (int from = 0; from < 360; from += 5)
    EXPECT_GE(worst.times.duration_s + 1e-9, route_wind_flight(square(side), b, w, from, 0).times.duration_s);
  EXPECT_GE(worst.from_deg, 0);
  EXPECT_LT(worst.from_deg, 360);
}

TEST(Wind, StillAirIsTheStillAirModel) {
  std::mt19937 rng(7);
  Budget b = paper_budget();
  b.accel_mps2 = b.decel_mps2 = 2.5;
  b.turn_speed_mps = 5;
  b.hover_s = 2;
  b.departure_s = 21;
  b.arrival_s = 36.7;
  for (int k = 0; k < 20; ++k) {
    const Route r = random_route(rng, true);
    const FlightTimes still = route_flight_times(r, b);
    const WindFlight f = route_wind_flight(r, b, 0, 270, 0);
    ASSERT_EQ(f.times.eta_s.size(), still.eta_s.size());
    for (size_t i = 0; i < still.eta_s.size(); ++i) EXPECT_EQ(f.times.eta_s[i], still.eta_s[i]);
    EXPECT_EQ(f.times.duration_s, still.duration_s);
  }
}

TEST(Wind, BudgetBoundHoldsFromAnyDirection) {
  std::mt19937 rng(11);
  std::uniform_real_distribution<double> dir(0, 360), speed(0.5, 14);
  for (int k = 0; k < 200; ++k) {
    const bool closed = k % 2 == 0;
    Budget b = paper_budget();
    b.accel_mps2 = 2.5, b.decel_mps2 = 1.5, b.turn_speed_mps = 5, b.hover_s = 2;
    b.departure_s = 10, b.arrival_s = 20;
    b.wind_mps = speed(rng);
    b.wind_closed = closed;
    b.wind_extra_s_per_m = wind_extra_s_per_m(15, b.wind_mps, closed);
    const Route r = random_route(rng, closed);
    const WindFlight f = route_wind_flight(r, b, b.wind_mps, dir(rng), dir(rng));
    ASSERT_TRUE(f.flyable);
    EXPECT_LE(f.times.duration_s, b.time_s(route_length_cells(r), route_covered_cells(r)) + 1e-6) << k;
    // A length budget: the still-air length the flight is worth.
    EXPECT_LE(f.air_length_m, route_length_cells(r) * 40 * b.wind_factor() + 1e-6) << k;
  }
}

TEST(Wind, TimeFactor) {
  EXPECT_EQ(wind_time_factor(15, 0, true), 1);
  EXPECT_NEAR(wind_time_factor(15, 8, true), 225.0 / 161, 1e-12);
  EXPECT_NEAR(wind_time_factor(15, 8, false), 15.0 / 7, 1e-12);
  EXPECT_EQ(wind_time_factor(15, 15, true), kInf);
  // Extra seconds per metre: half the headwind leg's for a closed route (half into the wind
  // and half with it), the headwind leg's for an open one.
  const double h0 = 1.0 / 7 - 1.0 / 15;
  EXPECT_EQ(wind_extra_s_per_m(15, 0, true), 0);
  EXPECT_GE(wind_extra_s_per_m(15, 8, true), h0 / 2);
  EXPECT_LE(wind_extra_s_per_m(15, 8, true), h0 / 2 * 1.01);
  EXPECT_DOUBLE_EQ(wind_extra_s_per_m(15, 8, false), h0);
  EXPECT_EQ(wind_extra_s_per_m(15, 16, true), kInf);
  Budget b = paper_budget();
  const double still = b.time_per_cell_s();
  b.wind_mps = 8;
  b.wind_closed = true;
  b.wind_extra_s_per_m = wind_extra_s_per_m(15, 8, true);
  EXPECT_NEAR(b.time_per_cell_s(), still + 40 * b.wind_extra_s_per_m, 1e-12);
}

TEST(Wind, ParsesSpeedAndDirection) {
  Wind w = parse_wind("8m/s@270deg");
  EXPECT_DOUBLE_EQ(w.speed_mps, 8);
  EXPECT_DOUBLE_EQ(w.from_deg, 270);
  EXPECT_FALSE(w.worst_case);
  w = parse_wind(" 30km/h @ 90 deg ");
  EXPECT_NEAR(w.speed_mps, 30 / 3.6, 1e-12);
  EXPECT_DOUBLE_EQ(w.from_deg, 90);
  w = parse_wind("15kn@NW");
  EXPECT_NEAR(w.speed_mps, 15 * 0.514444, 1e-9);
  EXPECT_DOUBLE_EQ(w.from_deg, 315);
  EXPECT_DOUBLE_EQ(parse_wind("8@360").from_deg, 0);
  w = parse_wind("8m/s");
  EXPECT_TRUE(w.worst_case);
  EXPECT_DOUBLE_EQ(w.speed_mps, 8);
  EXPECT_DOUBLE_EQ(parse_wind("0").speed_mps, 0);
}

TEST(Wind, RefusesBadText) {
  for (const char* bad : {"", "  ", "@270", "8m/s@", "8m/s@400deg", "8m/s@-10", "-3m/s@10", "8m/s@270@1", "fast@N",
                          "8m/s@XYZ", "8m/s@deg", "8 furlongs@90", "nan@90", "8m/s@inf"}) {
    try {
      parse_wind(bad);
      ADD_FAILURE() << "accepted '" << bad << "'";
    } catch (const heatcover::Error& e) {
      EXPECT_EQ(e.code(), heatcover::ExitCode::Usage) << bad;
      EXPECT_EQ(e.message().rfind("--wind '", 0), 0u) << e.message();
      EXPECT_EQ(e.message().find('\n'), std::string::npos);
    }
  }
}
