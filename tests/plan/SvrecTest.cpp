// SVReC on hand-checked maps: Weight Trap, Weight Sparse, VwRR ties, Weight Interference.
#include "plan/Svrec.hpp"

#include <gtest/gtest.h>

#include "plan/Metrics.hpp"
#include "PlanTestSupport.hpp"

using namespace heatcover::plan;
using namespace heatcover::plan::test;

TEST(Svrec, JumpsOutOfAWeightTrapAndOverASparseArea) {
  // col 2 -> col 1 (10); there U = {col 0 (3)}, mean 3 < r_th 4 (Weight Sparse): jump to the
  // nearest uncovered r >= 4, col 4 (distance 3). Then U = {col 3 (1)}: no vertex >= 4
  // left, so the greedy step covers col 3; then U is empty and nothing is left: stop.
  const HeatGraph g = row_map({3, 10, 5, 1, 8});
  const Fleet f{{uav_at(0, 2, 10)}};
  const Plan p = run("svrec", g, f);
  EXPECT_EQ(cols(p.routes[0]), (std::vector<int>{2, 1, 4, 3})) << describe(p.routes[0]);
  EXPECT_DOUBLE_EQ(route_length_cells(p.routes[0]), 1 + 3 + 1);
  EXPECT_DOUBLE_EQ(route_reward(p.routes[0]), 10 + 5 + 8 + 1);
  EXPECT_TRUE(check_plan(g, f, p).empty());
}

TEST(Svrec, AJumpCoversOnlyItsEndCell) {
  const HeatGraph g = row_map({10, -2, -2, -2, -2, 10, 10, 10});
  const Fleet f{{uav_at(0, 0, 7)}};
  const Plan p = run("svrec", g, f);
  EXPECT_EQ(cols(p.routes[0]), (std::vector<int>{0, 5, 6, 7})) << describe(p.routes[0]);
  EXPECT_DOUBLE_EQ(route_reward(p.routes[0]), 40);
  const PlanMetrics m = compute_metrics(g, f, p);
  EXPECT_EQ(m.covered_cells, 4);  // cols 1-4 were flown over, not searched
  // Naive Greedy walks through the low cells with the same budget.
  const Plan naive = run("greedy", g, f);
  EXPECT_DOUBLE_EQ(route_reward(naive.routes[0]), 10 - 8 + 30);
}

TEST(Svrec, JumpTooLongForTheBudgetIsNotTaken) {
  // Budget 4: the jump to col 5 costs 5, so SVReC covers its neighbours instead.
  const HeatGraph g = row_map({10, -2, -2, -2, -2, 10, 10, 10});
  const Fleet f{{uav_at(0, 0, 4)}};
  const Plan p = run("svrec", g, f);
  EXPECT_EQ(cols(p.routes[0]), (std::vector<int>{0, 1, 2, 3, 4})) << describe(p.routes[0]);
  EXPECT_LE(route_length_cells(p.routes[0]), 4.0);
}

TEST(Svrec, VwrrBreaksATieTowardTheRicherBox) {
  // 3 x 7, start (1,3). W (1,2) and E (1,4) both have r = 5.5, every other cell 3 except
  // column 1, which is 10. Without VwRR the neighbour order (E before W) would pick E; the
  // 3x3 box around W holds column 1, so VwRR picks W.
  std::vector<double> r(21, 3.0);
  for (int row = 0; row < 3; ++row) r[row * 7 + 1] = 10;
  r[1 * 7 + 2] = 5.5;
  r[1 * 7 + 4] = 5.5;
  // Column 1 must not be a neighbour of the start, and the mean of the start's uncovered
  // neighbours ((6*3 + 2*5.5)/8 = 3.6) must not trigger SVeC: r_th = 1 here.
  const HeatGraph g = HeatGraph::from_rewards(3, 7, r);
  const Fleet f{{uav_at(1, 3, 1)}};
  PlannerOptions o = hand_options();
  o.r_th = 1;
  o.box = 3;
  Plan p = run("svrec", g, f, o);
  ASSERT_EQ(p.routes[0].waypoints.size(), 2u);
  EXPECT_EQ(p.routes[0].waypoints[1].cell, (Cell{1, 2})) << describe(p.routes[0]);
  o.box = 1;  // a 1x1 box holds only the candidate: a tie again, neighbour order decides
  p = run("svrec", g, f, o);
  EXPECT_EQ(p.routes[0].waypoints[1].cell, (Cell{1, 4})) << describe(p.routes[0]);
}

TEST(Svrec, VwrrScoreIsTheMeanOfUncoveredCellsInTheBox) {
  const HeatGraph g = HeatGraph::from_rewards(3, 3, {1, 2, 3, 4, 5, 6, 7, 8, 9});
  CoveredSet cov(g);
  EXPECT_DOUBLE_EQ(vwrr_score(g, cov, {1, 1}, 3), 5.0);
  EXPECT_DOUBLE_EQ(vwrr_score(g, cov, {0, 0}, 3), (1 + 2 + 4 + 5) / 4.0);
  cov.cover({0, 0});
  EXPECT_DOUBLE_EQ(vwrr_score(g, cov, {0, 0}, 3), (2 + 4 + 5) / 3.0);
}

TEST(Svrec, SolvesWeightInterferenceBetweenTwoUavs) {
  // UAV 2 starts at col 0, next to UAV 1's launch cell: Naive Greedy leaves it there
  // (GreedyTest). SVReC jumps it to the nearest uncovered vertex with r >= r_th (col 3,
  // since UAV 1 took col 2 in the first round), then over the sparse cols 4-5 to col 6.
  const HeatGraph g = row_map({3, 5, 10, 10, -2, -2, 10, 10, 10, 10});
  const Fleet f{{uav_at(0, 1, 2), uav_at(0, 0, 9)}};
  const Plan p = run("svrec", g, f);
  EXPECT_EQ(cols(p.routes[0]), (std::vector<int>{1, 2})) << describe(p.routes[0]);
  EXPECT_EQ(cols(p.routes[1]), (std::vector<int>{0, 3, 6, 7, 8, 9})) << describe(p.routes[1]);
  EXPECT_TRUE(check_plan(g, f, p).empty());
  const PlanMetrics m = compute_metrics(g, f, p);
  EXPECT_DOUBLE_EQ(m.total_reward, 3 + 5 + 60);
  const Plan naive = run("greedy", g, f);
  EXPECT_DOUBLE_EQ(compute_metrics(g, f, naive).total_reward, 3 + 5 + 20);
}

TEST(Svrec, RejectsAnEvenBox) {
  const HeatGraph g = row_map({1, 2, 3});
  const Fleet f{{uav_at(0, 0, 2)}};
  PlannerOptions o = hand_options();
  o.box = 4;
  EXPECT_THROW(run("svrec", g, f, o), heatcover::Error);
}
