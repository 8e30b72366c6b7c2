// The look-ahead walk on hand-checked maps, and as the starting plan of `best`.
#include "plan/Lookahead.hpp"

#include <gtest/gtest.h>

#include "plan/Best.hpp"
#include "plan/Metrics.hpp"
#include "plan/RandomMaps.hpp"
#include "PlanTestSupport.hpp"

using namespace heatcover;
using namespace heatcover::plan;
using namespace heatcover::plan::test;

TEST(Lookahead, TakesALowCellThatLeadsToRichOnes) {
  // From col 3: left is a lone 10, right a 3 followed by three 10s. One move ahead
  // (SVReC) goes left; four moves ahead see 3 + 30 on the right. Budget 4.
  const HeatGraph g = row_map({-2, -2, 10, 0.5, 3, 10, 10, 10});
  const Fleet f{{uav_at(0, 3, 4)}};
  PlannerOptions o = hand_options();
  const Plan walk = Lookahead().plan(g, f, o, no_progress());
  EXPECT_EQ(cols(walk.routes[0]), (std::vector<int>{3, 4, 5, 6, 7})) << describe(walk.routes[0]);
  EXPECT_DOUBLE_EQ(route_reward(walk.routes[0]), 0.5 + 3 + 30);
  const Plan sv = run("svrec", g, f, o);
  EXPECT_LT(route_reward(sv.routes[0]), route_reward(walk.routes[0])) << describe(sv.routes[0]);
  EXPECT_TRUE(check_plan(g, f, walk).empty());
}

TEST(Lookahead, JumpsWhenNothingNearbyIsWorthItsLength) {
  // Only -2 around the start: no move has positive value, so it jumps (SVeC) to the
  // nearest r >= r_th, col 4, and walks on.
  const HeatGraph g = row_map({-2, 0, -2, -2, 10, 10});
  const Fleet f{{uav_at(0, 1, 6)}};
  const Plan walk = Lookahead().plan(g, f, hand_options(), no_progress());
  EXPECT_EQ(cols(walk.routes[0]), (std::vector<int>{1, 4, 5})) << describe(walk.routes[0]);
}

TEST(Lookahead, DepthAndRateChangeTheWalkButNeverTheBudget) {
  const HeatGraph g = random_heat_graph(40, 40, MapKind::Independent, 11);
  Fleet f;
  for (const auto& c : random_start_cells(g, 3, 12)) f.uavs.push_back(uav_at(c.row, c.col, 80));
  f.uavs[1].return_to_start = true;
  for (int depth : {1, 3, 5})
    for (double rate : {2.0, 5.0}) {
      LookaheadOptions lo;
      lo.depth = depth;
      lo.rate = rate;
      const Plan p = Lookahead(lo).plan(g, f, PlannerOptions{}, no_progress());
      EXPECT_TRUE(check_plan(g, f, p).empty()) << "depth " << depth << " rate " << rate << ": "
                                               << check_plan(g, f, p)[0];
      EXPECT_EQ(p.routes[1].waypoints.back().cell, f.uavs[1].start);
    }
}

TEST(Lookahead, BestStartsFromTheRicherOfSvrecAndTheWalks) {
  for (MapKind kind : {MapKind::Independent, MapKind::Clustered}) {
    const HeatGraph g = random_heat_graph(60, 60, kind, 21);
    Fleet f;
    for (const auto& c : random_start_cells(g, 2, 22)) f.uavs.push_back(uav_at(c.row, c.col, 150));
    PlannerOptions o;
    o.time_limit_s = 0;  // untimed: the fixed list of walks, reproducible
    const double sv = compute_metrics(g, f, run("svrec", g, f, o)).total_reward;
    const Plan start = best_starting_plan(g, f, o);
    const double r = compute_metrics(g, f, start).total_reward;
    EXPECT_GE(r, sv - 1e-9);
    EXPECT_TRUE(check_plan(g, f, start).empty());
    EXPECT_DOUBLE_EQ(compute_metrics(g, f, best_starting_plan(g, f, o)).total_reward, r);
  }
}
