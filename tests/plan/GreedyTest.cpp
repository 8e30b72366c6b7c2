// Naive and Heuristic Greedy on hand-checked maps.
#include <gtest/gtest.h>

#include "plan/Metrics.hpp"
#include "PlanTestSupport.hpp"

using namespace heatcover::plan;
using namespace heatcover::plan::test;

namespace {
// A Weight Trap: from col 2 the best neighbour is col 1 (10), then col 0 (3); there every
// neighbour is covered although budget and cells (col 3, col 4) remain.
const std::vector<double> kTrap = {3, 10, 5, 1, 8};
}  // namespace

TEST(NaiveGreedy, StopsInAWeightTrap) {
  const HeatGraph g = row_map(kTrap);
  const Fleet f{{uav_at(0, 2, 10)}};
  const Plan p = run("greedy", g, f);
  ASSERT_EQ(p.routes.size(), 1u);
  EXPECT_EQ(cols(p.routes[0]), (std::vector<int>{2, 1, 0})) << describe(p.routes[0]);
  EXPECT_DOUBLE_EQ(route_reward(p.routes[0]), 5 + 10 + 3);
  EXPECT_DOUBLE_EQ(route_length_cells(p.routes[0]), 2);
}

TEST(HeuristicGreedy, CrossesCoveredCellsOutOfTheTrap) {
  const HeatGraph g = row_map(kTrap);
  const Fleet f{{uav_at(0, 2, 6)}};
  const Plan p = run("heuristic-greedy", g, f);
  // From col 0: col 1 is covered (10 - 10 = 0) -> transit; then col 2 (5 - 10) beats
  // col 0 (3 - 10); then the uncovered col 3 (1) and col 4 (8).
  EXPECT_EQ(cols(p.routes[0]), (std::vector<int>{2, 1, 0, 1, 2, 3, 4})) << describe(p.routes[0]);
  EXPECT_EQ(p.routes[0].waypoints[3].kind, WaypointKind::Transit);
  EXPECT_EQ(p.routes[0].waypoints[4].kind, WaypointKind::Transit);
  EXPECT_DOUBLE_EQ(route_reward(p.routes[0]), 27);
  EXPECT_TRUE(check_plan(g, f, p).empty());
}

TEST(HeuristicGreedy, BouncesInADynamicWeightTrap) {
  // Start reward 0.5: from col 1, col 0 (3 - 10) beats col 2 (0.5 - 10), and from col 0
  // only col 1 remains: the UAV beats between col 0 and col 1 until the budget is spent.
  const HeatGraph g = row_map({3, 10, 0.5, 1, 8});
  const Fleet f{{uav_at(0, 2, 6)}};
  const Plan p = run("heuristic-greedy", g, f);
  EXPECT_EQ(cols(p.routes[0]), (std::vector<int>{2, 1, 0, 1, 0, 1, 0})) << describe(p.routes[0]);
  EXPECT_DOUBLE_EQ(route_reward(p.routes[0]), 13.5);
}

TEST(NaiveGreedy, NeverExceedsTheBudget) {
  // Diagonal moves cost sqrt(2): with d_m = 2.5 only one diagonal and one side move fit.
  const HeatGraph g = HeatGraph::from_rewards(3, 3, {10, 1, 10, 1, 0, 1, 10, 1, 10});
  const Fleet f{{uav_at(1, 1, 2.5)}};
  const Plan p = run("greedy", g, f);
  EXPECT_LE(route_length_cells(p.routes[0]), 2.5);
  // A corner (10) first (diagonal, 1.414); then only a side step (1) fits: 2.414.
  EXPECT_EQ(p.routes[0].waypoints.size(), 3u) << describe(p.routes[0]);
  EXPECT_EQ(p.routes[0].waypoints[1].cell, (Cell{0, 2}));  // NE: first 10 in neighbour order
}

TEST(NaiveGreedy, WeightInterferenceStopsTheSecondUav) {
  // UAV 2 starts at col 0; its only neighbour is UAV 1's launch cell.
  const HeatGraph g = row_map({3, 5, 10, 10, -2, -2, 10, 10, 10, 10});
  const Fleet f{{uav_at(0, 1, 2), uav_at(0, 0, 9)}};
  const Plan p = run("greedy", g, f);
  EXPECT_EQ(p.routes[1].waypoints.size(), 1u) << describe(p.routes[1]);
  EXPECT_EQ(cols(p.routes[0]), (std::vector<int>{1, 2, 3}));
}
