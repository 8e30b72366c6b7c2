// The flight-time model against segments computed by hand, and its budget bound against
// the model on random routes.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <random>

#include "plan/Fleet.hpp"
#include "plan/Metrics.hpp"
#include "plan/VehicleModel.hpp"

using namespace heatcover::plan;

namespace {
constexpr double kInf = std::numeric_limits<double>::infinity();
}

TEST(VehicleModel, LegsByHand) {
  // 40 m from a stop to a stop at 2.5 m/s^2: 45 m to reach 15 m/s and 45 m to stop do not
  // fit, so it peaks at sqrt(2 x 40 / (1/2.5 + 1/2.5)) = 10 m/s: 4 s up, 4 s down.
  EXPECT_NEAR(leg_time_s(40, 0, 0, 15, 2.5, 2.5), 8.0, 1e-12);
  // 200 m: 6 s up (45 m), 6 s down (45 m), 110 m at 15 m/s.
  EXPECT_NEAR(leg_time_s(200, 0, 0, 15, 2.5, 2.5), 12 + 110.0 / 15, 1e-12);
  // Entering at the 5 m/s turn speed: 4 s and 40 m up, then as above.
  EXPECT_NEAR(leg_time_s(200, 5, 0, 15, 2.5, 2.5), 4 + 6 + 115.0 / 15, 1e-12);
  // Unequal rates: 3 s up at 5 m/s^2 (22.5 m), 7.5 s down at 2 m/s^2 (56.25 m).
  EXPECT_NEAR(leg_time_s(100, 0, 0, 15, 5, 2), 3 + 7.5 + (100 - 22.5 - 56.25) / 15, 1e-12);
  // Instant acceleration: length / speed.
  EXPECT_NEAR(leg_time_s(40, 0, 0, 15, kInf, kInf), 40.0 / 15, 1e-12);
  EXPECT_EQ(leg_time_s(0, 0, 0, 15, 2.5, 2.5), 0.0);
  // Never faster than cruising the whole leg, never slower than the full stop-and-go bound.
  for (double d : {1.0, 10.0, 40.0, 56.6, 90.0, 500.0}) {
    const double t = leg_time_s(d, 0, 0, 15, 2.5, 2.5);
    EXPECT_GE(t, d / 15);
    EXPECT_LE(t, d / 15 + stop_penalty_s(default_quadcopter()) + 1e-12);
  }
}

TEST(VehicleModel, FlightByHand) {
  const VehicleProfile v = default_quadcopter();
  // Take-off 5 s + climb 40 m at 2.5 m/s; descent 40 m at 1.5 m/s + landing 10 s.
  EXPECT_NEAR(departure_s(v, 40), 21, 1e-12);
  EXPECT_NEAR(arrival_s(v, 40), 40 / 1.5 + 10, 1e-12);
  // launch (hover 2 s), 40 m to a cover cell (8 s, hover 2 s), 40 m home (8 s), land.
  const FlightTimes f = flight_times({{0, true}, {40, true}, {40, false}}, v, 40);
  ASSERT_EQ(f.eta_s.size(), 3u);
  EXPECT_NEAR(f.eta_s[0], 21, 1e-9);
  EXPECT_NEAR(f.eta_s[1], 31, 1e-9);
  EXPECT_NEAR(f.eta_s[2], 41, 1e-9);
  EXPECT_NEAR(f.duration_s, 41 + 40 / 1.5 + 10, 1e-9);
  // A transit in the middle is passed at 5 m/s: 200 m in 6 + 4 + (200 - 45 - 40) / 15 s.
  const FlightTimes t = flight_times({{0, true}, {200, false}, {200, true}}, v, 40);
  EXPECT_NEAR(t.eta_s[1] - t.eta_s[0], 2 + 6 + 4 + 115.0 / 15, 1e-9);
  EXPECT_NEAR(t.eta_s[2] - t.eta_s[1], 4 + 6 + 115.0 / 15, 1e-9);
  // The paper's model: length / speed + hover.
  const FlightTimes p = flight_times({{0, true}, {40, true}, {40, false}}, VehicleProfile{}, 40);
  EXPECT_NEAR(p.duration_s, 80.0 / 15 + 4, 1e-9);
}

TEST(VehicleModel, BudgetBoundIsNeverBelowTheModel) {
  Budget b;
  b.cell_size_m = 40;
  b.speed_mps = 15;
  b.hover_s = 2;
  b.accel_mps2 = b.decel_mps2 = 2.5;
  b.turn_speed_mps = 5;
  b.departure_s = 21;
  b.arrival_s = 36.7;
  std::mt19937 rng(7);
  std::uniform_int_distribution<int> step(-3, 3), kind(0, 3);
  for (int trial = 0; trial < 200; ++trial) {
    Route r;
    r.waypoints.push_back({{50, 50}, WaypointKind::Launch, 1});
    for (int i = 0; i < 30; ++i) {
      Cell c = r.waypoints.back().cell;
      int dr = 0, dc = 0;
      while (dr == 0 && dc == 0) dr = step(rng), dc = step(rng);
      c.row += dr, c.col += dc;
      r.waypoints.push_back({c, kind(rng) == 0 ? WaypointKind::Transit : WaypointKind::Cover, 0});
    }
    const double exact = route_flight_times(r, b).duration_s;
    const double bound = b.time_s(route_length_cells(r), route_covered_cells(r));
    EXPECT_GE(bound + 1e-9, exact) << "trial " << trial;
    // Tight to within the stop-and-go charge of the long legs.
    EXPECT_LT(bound, 2.5 * exact);
  }
}

TEST(VehicleModel, ProfileProblems) {
  EXPECT_EQ(profile_problem(default_quadcopter()), "");
  EXPECT_EQ(profile_problem(VehicleProfile{}), "");
  VehicleProfile v = default_quadcopter();
  v.accel_mps2 = 0;
  EXPECT_EQ(profile_problem(v), "accel_mps2 must be positive");
  v = default_quadcopter();
  v.landing_s = -1;
  EXPECT_EQ(profile_problem(v), "landing_s must not be negative");
  v = default_quadcopter();
  v.cruise_speed_mps = NAN;
  EXPECT_NE(profile_problem(v), "");
}
