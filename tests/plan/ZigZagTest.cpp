// Zig-Zag's exact definition on small maps (see plan/ZigZag.hpp).
#include "plan/ZigZag.hpp"

#include <gtest/gtest.h>

#include <set>

#include "plan/Metrics.hpp"
#include "PlanTestSupport.hpp"

using namespace heatcover::plan;
using namespace heatcover::plan::test;

TEST(ZigZag, SweepsTheSerpentineFromTheStart) {
  const HeatGraph g = HeatGraph::from_rewards(3, 4, std::vector<double>(12, 1.0));
  const Fleet f{{uav_at(0, 0, 5)}};
  const Plan p = run("zigzag", g, f);
  EXPECT_EQ(cells(p.routes[0]),
            (std::vector<Cell>{{0, 0}, {0, 1}, {0, 2}, {0, 3}, {1, 3}, {1, 2}}))
      << describe(p.routes[0]);
}

TEST(ZigZag, GoesTheLongerWayFirstThenComesBack) {
  // Serpentine of 3 x 4: (0,0..3), (1,3..0), (2,0..3). The start (1,1) is at position 6:
  // 5 cells after it, 6 before, so it sweeps backwards first, then returns (transits over
  // covered cells) to sweep (1,0) and row 2.
  const HeatGraph g = HeatGraph::from_rewards(3, 4, std::vector<double>(12, 1.0));
  const Fleet f{{uav_at(1, 1, 100)}};
  const Plan p = run("zigzag", g, f);
  const std::vector<Cell> expect_prefix = {{1, 1}, {1, 2}, {1, 3}, {0, 3}, {0, 2}, {0, 1}, {0, 0}, {1, 0}, {2, 0}};
  const auto got = cells(p.routes[0]);
  ASSERT_GE(got.size(), expect_prefix.size()) << describe(p.routes[0]);
  EXPECT_EQ(std::vector<Cell>(got.begin(), got.begin() + expect_prefix.size()), expect_prefix)
      << describe(p.routes[0]);
  EXPECT_EQ(compute_metrics(g, f, p).covered_cells, 12);
  EXPECT_TRUE(check_plan(g, f, p).empty());
}

TEST(ZigZag, EachUavSweepsItsOwnBand) {
  // 4 x 5 map, 2 UAVs: bands are serpentine positions 0-9 (rows 0-1) and 10-19 (rows 2-3).
  // UAV 1 starts low, UAV 2 high, so UAV 1 gets the lower band even though it is listed first.
  const HeatGraph g = HeatGraph::from_rewards(4, 5, std::vector<double>(20, 1.0));
  const Fleet f{{uav_at(3, 0, 9), uav_at(0, 4, 9)}};
  const Plan p = run("zigzag", g, f);
  for (const auto& w : p.routes[0].waypoints) EXPECT_GE(w.cell.row, 2) << describe(p.routes[0]);
  for (const auto& w : p.routes[1].waypoints) EXPECT_LE(w.cell.row, 1) << describe(p.routes[1]);
  const PlanMetrics m = compute_metrics(g, f, p);
  EXPECT_EQ(m.covered_cells, 20);
  EXPECT_TRUE(check_plan(g, f, p).empty());
}

TEST(ZigZag, WalksToItsBandFromAStartOutsideIt) {
  const HeatGraph g = HeatGraph::from_rewards(6, 3, std::vector<double>(18, 1.0));
  // Both start in row 0; UAV 2 (same key order: fleet order) gets band rows 3-5 and walks there.
  const Fleet f{{uav_at(0, 0, 20), uav_at(0, 1, 20)}};
  const Plan p = run("zigzag", g, f);
  EXPECT_TRUE(check_plan(g, f, p).empty());
  const auto c2 = cells(p.routes[1]);
  ASSERT_GE(c2.size(), 4u);
  // Steps toward the band one cell at a time.
  for (size_t i = 1; i < 4; ++i) EXPECT_LE(step_length(c2[i - 1], c2[i]), 1.5);
  EXPECT_EQ(c2[3].row, 3);
}

TEST(ZigZag, SkipsNoDataCells) {
  std::vector<uint8_t> in(12, 1);
  in[2] = 0;  // (0,2) is no-data
  const HeatGraph g = HeatGraph::from_rewards(3, 4, std::vector<double>(12, 1.0), in);
  const Fleet f{{uav_at(0, 0, 30)}};
  const Plan p = run("zigzag", g, f);
  for (const auto& w : p.routes[0].waypoints) EXPECT_FALSE(w.cell == (Cell{0, 2}));
  EXPECT_EQ(compute_metrics(g, f, p).covered_cells, 11);
  EXPECT_TRUE(check_plan(g, f, p).empty());
}
