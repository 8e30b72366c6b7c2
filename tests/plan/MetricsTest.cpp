// Metrics recomputed by hand on small plans.
#include "plan/Metrics.hpp"

#include <gtest/gtest.h>

#include <cmath>

#include "PlanTestSupport.hpp"

using namespace heatcover::plan;
using namespace heatcover::plan::test;

namespace {
Plan hand_plan() {
  // 2 x 3 map; UAV 1: (0,0) launch -> (0,1) cover -> (1,2) cover (diagonal) -> (0,1) transit.
  Plan p;
  Route r;
  r.waypoints = {{{0, 0}, WaypointKind::Launch, 1},
                 {{0, 1}, WaypointKind::Cover, 2},
                 {{1, 2}, WaypointKind::Cover, 6},
                 {{0, 1}, WaypointKind::Transit, 0}};
  p.routes.push_back(r);
  return p;
}
const HeatGraph kG = HeatGraph::from_rewards(2, 3, {1, 2, 3, 4, 5, 6});
}  // namespace

TEST(Metrics, RewardLengthDurationAndCoverRate) {
  Fleet f{{uav_at(0, 0, 10)}};
  const PlanMetrics m = compute_metrics(kG, f, hand_plan());
  EXPECT_DOUBLE_EQ(m.total_reward, 9);
  EXPECT_EQ(m.covered_cells, 3);
  EXPECT_DOUBLE_EQ(m.cover_rate, 0.5);
  EXPECT_NEAR(m.uavs[0].length_cells, 1 + 2 * std::sqrt(2.0), 1e-12);
  EXPECT_NEAR(m.total_length_m, 40 * (1 + 2 * std::sqrt(2.0)), 1e-9);
  EXPECT_NEAR(m.uavs[0].duration_s, 40 * (1 + 2 * std::sqrt(2.0)) / 15 + 3 * 2, 1e-9);
  // Bound: floor(10) + 1 = 11 cells >= 6 positive rewards: 21.
  EXPECT_DOUBLE_EQ(m.upper_bound, 21);
  EXPECT_NEAR(m.bound_ratio, 9.0 / 21, 1e-12);
  EXPECT_TRUE(check_plan(kG, f, hand_plan()).empty());
}

TEST(Metrics, UpperBoundCountsFloorDmPlusOneCellsPerUav) {
  const HeatGraph g = HeatGraph::from_rewards(1, 6, {-2, 10, 3, 8, 0.5, 5});
  Fleet f{{uav_at(0, 0, 1.9), uav_at(0, 1, 0.5)}};  // 2 + 1 cells
  EXPECT_DOUBLE_EQ(reward_upper_bound(g, f), 10 + 8 + 5);
  Budget t;
  t.max_time_s = 2 + (40.0 / 15 + 2) * 3;  // exactly 4 cells: launch hover + 3 x (step + hover)
  EXPECT_EQ(max_cells(t), 4);
}

TEST(Metrics, EtaAndTimeToReward) {
  Fleet f{{uav_at(0, 0, 10)}};
  const Plan p = hand_plan();
  const auto eta = waypoint_eta_s(p.routes[0], f.uavs[0].budget);
  ASSERT_EQ(eta.size(), 4u);
  EXPECT_DOUBLE_EQ(eta[0], 0);
  EXPECT_NEAR(eta[1], 40.0 / 15 + 2, 1e-12);                                 // one hover done
  EXPECT_NEAR(eta[2], 40 * (1 + std::sqrt(2.0)) / 15 + 4, 1e-12);
  const auto t = time_to_reward(kG, f, p, {1, 3, 9, 10});
  EXPECT_DOUBLE_EQ(t[0], 2);                         // launch reward once its hover ends
  EXPECT_NEAR(t[1], eta[1] + 2, 1e-12);
  EXPECT_NEAR(t[2], eta[2] + 2, 1e-12);
  EXPECT_TRUE(std::isnan(t[3]));
}

TEST(Metrics, CheckPlanFindsBrokenRules) {
  Fleet f{{uav_at(0, 0, 3)}};  // too short for 2 + 2 sqrt(2)
  Plan p = hand_plan();
  auto problems = check_plan(kG, f, p);
  ASSERT_FALSE(problems.empty());
  EXPECT_NE(problems[0].find("over budget"), std::string::npos);
  f.uavs[0].budget.max_length_cells = 10;
  p.routes[0].waypoints[3].kind = WaypointKind::Cover;  // (0,1) covered twice
  p.routes[0].waypoints[3].reward = 2;
  problems = check_plan(kG, f, p);
  ASSERT_FALSE(problems.empty());
  EXPECT_NE(problems[0].find("more than once"), std::string::npos);
  // Double cover never counts twice in R.
  EXPECT_DOUBLE_EQ(compute_metrics(kG, f, p).total_reward, 9);
}
