// plan/Sorties.hpp on seeded random maps: the n x K routes form a valid plan of the sortie
// fleet (budgets, return to the launch, each cell covered once), the first sorties keep the
// single-sortie plan's R, the total is at least the naive loop's, a UAV's earlier sortie
// carries at least as much reward as its later ones, and the schedule and the R-over-time
// curve follow the definitions.
#include <gtest/gtest.h>

#include "plan/Best.hpp"
#include "plan/Metrics.hpp"
#include "plan/RandomMaps.hpp"
#include "plan/Separation.hpp"
#include "plan/Sorties.hpp"

using namespace heatcover;
using namespace heatcover::plan;

namespace {

double total(const Plan& p) {
  double r = 0;
  for (const auto& route : p.routes) r += route_reward(route);
  return r;
}

Fleet two_uavs(const HeatGraph& g, bool time_budget) {
  Fleet f;
  for (const auto& c : random_start_cells(g, 2, 5)) {
    Uav u;
    u.start = c;
    if (time_budget) {
      u.budget.max_time_s = 200;  // 40 m cells at 15 m/s + 2 s hover
    } else {
      u.budget.max_length_cells = 18;
    }
    u.return_to_start = true;
    f.uavs.push_back(u);
  }
  return f;
}

class SortiesPlan : public ::testing::TestWithParam<bool> {};

TEST_P(SortiesPlan, ValidFirstSortiesKeepTheSingleRAndEarlierSortiesAreRicher) {
  const HeatGraph g = random_heat_graph(20, 20, MapKind::Clustered, 3);
  const Fleet uavs = two_uavs(g, GetParam());
  PlannerOptions o;
  o.time_limit_s = 0;
  o.max_iterations = 40;
  const int K = 3;
  const Fleet vehicles = sortie_fleet(uavs, K);
  ASSERT_EQ(vehicles.uavs.size(), 6u);
  EXPECT_EQ(vehicles.uavs[4].uav, 0);  // sortie-major: vehicle 4 is sortie 3 of UAV 0
  EXPECT_EQ(vehicles.uavs[4].sortie, 3);

  SortieStats st;
  const Plan p = plan_sorties(g, uavs, K, "best", o, no_progress(), &st);
  ASSERT_EQ(p.routes.size(), 6u);
  const auto problems = check_plan(g, vehicles, p);
  EXPECT_TRUE(problems.empty()) << problems.front();
  for (size_t v = 0; v < p.routes.size(); ++v) {
    EXPECT_EQ(p.routes[v].waypoints.front().cell, vehicles.uavs[v].start);
    EXPECT_EQ(p.routes[v].waypoints.back().cell, vehicles.uavs[v].start);
  }
  const Plan single = BestPlanner().plan(g, uavs, o, no_progress());
  double first = 0;
  for (size_t v = 0; v < 2; ++v) first += route_reward(p.routes[v]);
  EXPECT_GE(first, total(single) - 1e-9);
  EXPECT_NEAR(st.single_reward, total(single), 1e-9);
  const Plan naive = plan_sorties_naive(g, uavs, K, "best", o);
  EXPECT_TRUE(check_plan(g, vehicles, naive).empty());
  EXPECT_GE(total(p), total(naive) - 1e-9);
  EXPECT_GT(total(p), total(single));
  // The closed-route bound holds and is at most the plain top-rewards bound.
  EXPECT_GE(closed_route_reward_bound(g, vehicles), total(p) - 1e-9);
  EXPECT_LE(closed_route_reward_bound(g, vehicles), reward_upper_bound(g, vehicles) + 1e-9);
  // The two UAVs have distinct launch cells: each UAV's sorties by falling reward, up to the
  // launch cell's reward that sortie 1 collects.
  for (size_t u = 0; u < 2; ++u)
    for (int s = 1; s < K; ++s)
      EXPECT_GE(route_reward(p.routes[size_t(s - 1) * 2 + u]) + 10, route_reward(p.routes[size_t(s) * 2 + u]));
}

INSTANTIATE_TEST_SUITE_P(LengthAndTimeBudgets, SortiesPlan, ::testing::Values(false, true));

TEST(SortiesOtherPlanners, PlanTheSortieFleet) {
  const HeatGraph g = random_heat_graph(20, 20, MapKind::Independent, 4);
  const Fleet uavs = two_uavs(g, false);
  PlannerOptions o;
  for (const char* a : {"greedy", "svrec", "zigzag"}) {
    const Plan p = plan_sorties(g, uavs, 2, a, o, no_progress());
    const auto problems = check_plan(g, sortie_fleet(uavs, 2), p);
    EXPECT_TRUE(problems.empty()) << a << ": " << problems.front();
  }
}

TEST(SortiesSchedule, LaterSortiesTakeOffAfterLandingAndTurnaround) {
  Fleet f;
  f.uavs.resize(2);
  f.uavs[1].start_s = 30;  // --stagger
  Fleet v = sortie_fleet(f, 3);
  schedule_sorties(v, 2, {100, 200, 110, 210, 120, 220}, 300);
  EXPECT_DOUBLE_EQ(v.uavs[0].start_s, 0);
  EXPECT_DOUBLE_EQ(v.uavs[1].start_s, 30);
  EXPECT_DOUBLE_EQ(v.uavs[2].start_s, 400);        // 0 + 100 + 300
  EXPECT_DOUBLE_EQ(v.uavs[3].start_s, 530);        // 30 + 200 + 300
  EXPECT_DOUBLE_EQ(v.uavs[4].start_s, 400 + 410);  // 400 + 110 + 300
  EXPECT_DOUBLE_EQ(v.uavs[5].start_s, 530 + 510);
}

TEST(SortiesSchedule, RewardByTimeCountsArrivalsUpToEachFraction) {
  const auto r = reward_by_time({0, 10, 50, 100}, {1, 2, 4, 8}, 0, 100, {0.25, 0.5, 0.75, 1.0});
  ASSERT_EQ(r.size(), 4u);
  EXPECT_DOUBLE_EQ(r[0], 3);
  EXPECT_DOUBLE_EQ(r[1], 7);
  EXPECT_DOUBLE_EQ(r[2], 7);
  EXPECT_DOUBLE_EQ(r[3], 15);
}

// Two sorties of one aircraft meet at the launch at the turnaround: not a separation.
TEST(SortiesSeparation, SortiesOfOneAircraftAreNotCompared) {
  FlightTrack a, b;
  a.start_s = 0, a.end_s = 100, b.start_s = 100, b.end_s = 200;
  a.x_m = {0, 0}, a.y_m = {0, 0}, a.eta_s = {5, 95}, a.hold_s = {0, 0};
  b.x_m = {0, 0}, b.y_m = {0, 0}, b.eta_s = {105, 195}, b.hold_s = {0, 0};
  EXPECT_DOUBLE_EQ(min_separation({a, b}).min_m, 0);  // as two aircraft: they touch at t = 100
  a.uav = b.uav = 0;
  const Separation s = min_separation({a, b});
  EXPECT_FALSE(s.shared_layer);
  EXPECT_FALSE(std::isfinite(s.min_m));
}

}  // namespace
