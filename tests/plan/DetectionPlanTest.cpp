// plan/DetectionPlan.hpp: with POD 1 the plan is today's; where repeating a small hot area
// pays (POD 0.5, three sorties) the plan for E repeats it and finds more than today's
// plan evaluated under the same model; on a flat map it finds no less; the plans keep the
// rules (check_plan with repeat passes).
#include <gtest/gtest.h>

#include "plan/Detection.hpp"
#include "plan/DetectionPlan.hpp"
#include "plan/Metrics.hpp"
#include "plan/Sorties.hpp"

using namespace heatcover;
using namespace heatcover::plan;

namespace {

PlannerOptions quick() {
  PlannerOptions o;
  o.time_limit_s = 0;
  o.max_iterations = 300;
  return o;
}

// A 14 x 14 map, cold (r 0.5) but for a 3 x 3 hot patch (r 10) beside the launch.
HeatGraph hot_patch(bool flat) {
  std::vector<double> r(14 * 14, flat ? 4.0 : 0.5);
  if (!flat)
    for (int row = 1; row <= 3; ++row)
      for (int col = 1; col <= 3; ++col) r[size_t(row * 14 + col)] = 10;
  return HeatGraph::from_rewards(14, 14, r);
}

Fleet one_uav() {
  Uav u;
  u.start = {0, 0};
  u.budget.max_length_cells = 14;
  u.return_to_start = true;
  return Fleet{{u}};
}

double expected(const HeatGraph& g, const DetectionPlanInput& in, const Plan& p) {
  return evaluate_detection(g, in.reward, in.pod, {}, {}, p, {}).expected_reward;
}

}  // namespace

TEST(DetectionPlan, PodOneGivesTodaysRoutes) {
  const HeatGraph g = hot_patch(false);
  DetectionPlanInput in{g.rewards(), std::vector<double>(g.rewards().size(), 1.0), {}};
  const Plan today = plan_sorties(g, one_uav(), 2, "best", quick(), no_progress());
  const Plan det = plan_for_detection(g, in, one_uav(), 2, "best", quick(), no_progress());
  ASSERT_EQ(today.routes.size(), det.routes.size());
  for (size_t v = 0; v < det.routes.size(); ++v) {
    ASSERT_EQ(today.routes[v].waypoints.size(), det.routes[v].waypoints.size());
    for (size_t i = 0; i < det.routes[v].waypoints.size(); ++i) {
      EXPECT_EQ(today.routes[v].waypoints[i].cell, det.routes[v].waypoints[i].cell);
      EXPECT_EQ(today.routes[v].waypoints[i].kind, det.routes[v].waypoints[i].kind);
    }
  }
}

TEST(DetectionPlan, RepeatingASmallHotAreaPays) {
  const HeatGraph g = hot_patch(false);
  DetectionPlanInput in{g.rewards(), std::vector<double>(g.rewards().size(), 0.5), {}};
  Plan today = plan_sorties(g, one_uav(), 3, "best", quick(), no_progress());
  DetectionPlanStats st;
  const Plan det = plan_for_detection(g, in, one_uav(), 3, "best", quick(), no_progress(), &st);
  const double e_today = expected(g, in, today), e_det = expected(g, in, det);
  EXPECT_GE(e_det, 1.15 * e_today) << "today " << e_today << " detection " << e_det << " (" << st.chosen << ")";
  const Fleet vehicles = sortie_fleet(one_uav(), 3);
  const auto problems = check_plan(g, vehicles, det, true);
  EXPECT_TRUE(problems.empty()) << problems.front();
  // The hot centre cell is passed by more than one sortie.
  const DetectionReport d = evaluate_detection(g, in.reward, in.pod, {}, {}, det, {});
  EXPECT_GE(d.cell_passes[size_t(2 * 14 + 2)], 2);
}

TEST(DetectionPlan, WhereRepeatingDoesNotPayNoLessThanToday) {
  const HeatGraph g = hot_patch(true);
  DetectionPlanInput in{g.rewards(), std::vector<double>(g.rewards().size(), 0.8), {}};
  const Plan today = plan_sorties(g, one_uav(), 2, "best", quick(), no_progress());
  const Plan det = plan_for_detection(g, in, one_uav(), 2, "best", quick(), no_progress());
  EXPECT_GE(expected(g, in, det), expected(g, in, today) - 1e-9);
  const DetectionReport d = evaluate_detection(g, in.reward, in.pod, {}, {}, det, {});
  int repeats = 0;
  for (int k : d.cell_passes) repeats += k > 1 ? 1 : 0;
  EXPECT_EQ(repeats, 0);  // a fresh cell (0.8 x 4) beats a second pass (0.16 x 4)
}

TEST(DetectionPlan, CheckPlanRefusesTwoPassesInOneRoute) {
  const HeatGraph g = HeatGraph::from_rewards(1, 3, {1, 1, 1});
  Uav u;
  u.start = {0, 0};
  Plan p;
  p.routes.push_back(Route{{{{0, 0}, WaypointKind::Launch, 1}, {{0, 1}, WaypointKind::Cover, 1},
                            {{0, 1}, WaypointKind::Cover, 0}}});
  EXPECT_FALSE(check_plan(g, Fleet{{u}}, p, true).empty());
  relabel_passes(g, p);
  EXPECT_TRUE(check_plan(g, Fleet{{u}}, p, true).empty());
  EXPECT_EQ(p.routes[0].waypoints[2].kind, WaypointKind::Transit);
}
