// Cells searched before a plan (HeatGraph::set_precovered) and a route that ends elsewhere
// than it starts (Uav::home, plan --resume), for every planner.
#include <gtest/gtest.h>

#include <set>

#include "plan/Metrics.hpp"
#include "PlanTestSupport.hpp"
#include "plan/RandomMaps.hpp"

namespace heatcover::plan::test {
namespace {

HeatGraph varied(int rows, int cols) {
  std::vector<double> r(size_t(rows) * cols);
  for (size_t i = 0; i < r.size(); ++i) r[i] = double((i * 7) % 11) - 1;  // -1 .. 9
  return HeatGraph::from_rewards(rows, cols, r);
}

PlannerOptions fixed() {
  PlannerOptions o;
  o.time_limit_s = 0;
  o.max_iterations = 200;
  return o;
}

class EveryPlanner : public ::testing::TestWithParam<std::string> {};

TEST_P(EveryPlanner, NeverCoversAPrecoveredCellAndCollectsNothingThere) {
  HeatGraph g = varied(12, 12);
  std::vector<uint8_t> mask(144, 0);
  for (int r = 0; r < 12; ++r)
    for (int c = 0; c < 6; ++c) mask[size_t(r) * 12 + c] = 1;  // the west half was searched
  g.set_precovered(mask);
  EXPECT_EQ(g.reward({3, 2}), 0.0);
  Fleet f;
  f.uavs = {uav_at(6, 3, 30), uav_at(2, 9, 30)};  // one launches on a searched cell
  for (auto& u : f.uavs) u.return_to_start = true;
  Plan p = run(GetParam(), g, f, fixed());
  precovered_as_transit(g, p);
  const auto problems = check_plan(g, f, p);
  EXPECT_TRUE(problems.empty()) << problems.front();
  for (const auto& route : p.routes)
    for (const auto& w : route.waypoints)
      if (g.precovered(w.cell)) {
        EXPECT_EQ(w.kind, WaypointKind::Transit) << describe(route);
        EXPECT_EQ(w.reward, 0.0);
      }
  // check_plan refuses a plan that covers a searched cell.
  Plan bad = p;
  bad.routes[0].waypoints.push_back({{5, 4}, WaypointKind::Cover, 0.0});
  bool refused = false;
  for (const auto& s : check_plan(g, f, bad)) refused |= s.find("searched before") != std::string::npos;
  EXPECT_TRUE(refused);
}

TEST_P(EveryPlanner, AReturningRouteEndsAtItsHomeCell) {
  const HeatGraph g = varied(10, 10);
  Fleet f;
  Uav u = uav_at(8, 8, 25);
  u.home = Cell{1, 1};
  u.return_to_start = true;
  f.uavs = {u};
  const Plan p = run(GetParam(), g, f, fixed());
  ASSERT_EQ(p.routes.size(), 1u);
  EXPECT_EQ(p.routes[0].waypoints.front().cell, (Cell{8, 8}));
  EXPECT_EQ(p.routes[0].waypoints.back().cell, (Cell{1, 1})) << describe(p.routes[0]);
  const auto problems = check_plan(g, f, p);
  EXPECT_TRUE(problems.empty()) << problems.front();
}

INSTANTIATE_TEST_SUITE_P(Planners, EveryPlanner,
                         ::testing::Values("zigzag", "greedy", "heuristic-greedy", "svrec", "lookahead", "best"));

}  // namespace
}  // namespace heatcover::plan::test
