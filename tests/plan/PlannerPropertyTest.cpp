// Invariants of every planner on seeded random maps: the plan passes check_plan (budget,
// distinct covered cells across the fleet, start cells, no-fly segments, return), R
// recomputed from the waypoints equals the planner's, and planning twice gives the same plan.
#include <gtest/gtest.h>

#include <cmath>
#include <memory>
#include <set>
#include <tuple>

#include "core/ErrorContext.hpp"
#include "plan/Metrics.hpp"
#include "PlanTestSupport.hpp"
#include "plan/RandomMaps.hpp"

using namespace heatcover::plan;
using namespace heatcover::plan::test;

namespace {

struct Case {
  std::string algorithm;
  MapKind kind;
  int uavs;
  FleetOrder order;
  int variant;  // 0 length budget, 1 time budget, 2 return to start, 3 no-fly cells, 4 return + no-fly
};

std::string case_name(const Case& c) {
  std::string s = c.algorithm + (c.kind == MapKind::Clustered ? "_clustered" : "_independent") +
                  "_n" + std::to_string(c.uavs) + (c.order == FleetOrder::RoundRobin ? "_rr" : "_seq") +
                  "_v" + std::to_string(c.variant);
  for (auto& ch : s)
    if (ch == '-') ch = '_';
  return s;
}

class PlannerProperty : public ::testing::TestWithParam<Case> {};

bool same_plan(const Plan& a, const Plan& b) {
  if (a.routes.size() != b.routes.size()) return false;
  for (size_t u = 0; u < a.routes.size(); ++u) {
    const auto& x = a.routes[u].waypoints;
    const auto& y = b.routes[u].waypoints;
    if (x.size() != y.size()) return false;
    for (size_t i = 0; i < x.size(); ++i)
      if (x[i].cell != y[i].cell || x[i].kind != y[i].kind) return false;
  }
  return true;
}

}  // namespace

TEST_P(PlannerProperty, InvariantsHoldOnRandomMaps) {
  const Case c = GetParam();
  for (uint64_t seed = 1; seed <= 6; ++seed) {
    HeatGraph g = random_heat_graph(30, 40, c.kind, seed);
    if (c.variant >= 3) {
      std::vector<uint8_t> blocked(30 * 40, 0);
      for (int r = 8; r < 20; ++r) blocked[r * 40 + 15] = 1;  // a wall with gaps at both ends
      for (int col = 25; col < 32; ++col) blocked[22 * 40 + col] = 1;
      g.set_blocked(blocked);
    }
    Fleet f;
    for (const Cell& s : random_start_cells(g, c.uavs, seed * 7919)) {
      Uav u;
      u.start = s;
      if (c.variant == 1) {
        u.budget.max_time_s = 400 + 50 * double(seed);  // ~15 cells/min at 15 m/s, 2 s hover
      } else {
        u.budget.max_length_cells = 60 + 13 * double(seed) + 0.5;
      }
      u.return_to_start = c.variant == 2 || c.variant == 4;
      f.uavs.push_back(u);
    }
    PlannerOptions o;  // the defaults (r_th, box), with the case's order
    o.order = c.order;
    const Plan p = run(c.algorithm, g, f, o);
    const auto problems = check_plan(g, f, p);
    EXPECT_TRUE(problems.empty()) << "seed " << seed << ": " << problems.front();
    const PlanMetrics m = compute_metrics(g, f, p);
    double claimed = 0;
    std::set<int> covered;
    for (size_t u = 0; u < p.routes.size(); ++u) {
      claimed += route_reward(p.routes[u]);
      EXPECT_NEAR(m.uavs[u].length_cells, route_length_cells(p.routes[u]), 1e-9);
      for (const auto& w : p.routes[u].waypoints)
        if (w.kind != WaypointKind::Transit) {
          EXPECT_TRUE(covered.insert(g.index(w.cell)).second);
        }
      if (c.variant == 1)
        EXPECT_LE(m.uavs[u].duration_s, f.uavs[u].budget.max_time_s + 1e-6);
      else
        EXPECT_LE(m.uavs[u].length_cells, f.uavs[u].budget.max_length_cells + 1e-9);
      if (f.uavs[u].return_to_start) {
        EXPECT_EQ(p.routes[u].waypoints.back().cell, f.uavs[u].start);
      }
    }
    EXPECT_NEAR(m.total_reward, claimed, 1e-6);
    EXPECT_LE(m.total_reward, m.upper_bound + 1e-9);
    EXPECT_TRUE(same_plan(p, run(c.algorithm, g, f, o))) << "not deterministic, seed " << seed;
  }
}

std::vector<Case> all_cases() {
  std::vector<Case> out;
  for (const std::string a : {"zigzag", "greedy", "heuristic-greedy", "svrec", "lookahead"})
    for (MapKind k : {MapKind::Independent, MapKind::Clustered})
      for (int n : {1, 4})
        for (FleetOrder o : {FleetOrder::RoundRobin, FleetOrder::Sequential})
          for (int v = 0; v < 5; ++v) {
            if (n == 1 && o == FleetOrder::Sequential) continue;  // same as round-robin
            out.push_back({a, k, n, o, v});
          }
  return out;
}

INSTANTIATE_TEST_SUITE_P(AllPlanners, PlannerProperty, ::testing::ValuesIn(all_cases()),
                         [](const ::testing::TestParamInfo<Case>& i) { return case_name(i.param); });

TEST(PlannerRegistry, KnowsThePaperPlannersAndRefusesOthers) {
  for (const std::string n : {"zigzag", "greedy", "heuristic-greedy", "svrec"})
    EXPECT_EQ(make_planner(n)->name(), n);
  try {
    make_planner("astar");
    FAIL();
  } catch (const heatcover::Error& e) {
    EXPECT_EQ(e.code(), heatcover::ExitCode::Usage);
    EXPECT_NE(std::string(e.what()).find("svrec"), std::string::npos);
  }
}

// The planners' errors belong to "plan" whatever stage the caller opened (run, bench).
TEST(PlannerRegistry, ErrorsNameThePlanStageUnderAnyCaller) {
  for (const char* caller : {"", "run", "bench"}) {
    std::unique_ptr<heatcover::ScopedStage> scope;
    if (*caller) scope = std::make_unique<heatcover::ScopedStage>(caller);
    try {
      make_planner("astar");
      ADD_FAILURE() << "accepted astar";
    } catch (const heatcover::Error& e) {
      EXPECT_EQ(e.stage(), "plan") << caller;
      EXPECT_EQ(std::string(e.what()).rfind("plan: unknown algorithm 'astar'", 0), 0u) << e.what();
    }
    EXPECT_EQ(heatcover::current_stage(), *caller ? std::string(caller) : std::string("heatcover"));
  }
}

TEST(PlannerOrder, SvrecBeatsZigZagOnLargeRandomMaps) {
  // The paper's qualitative claim, on one 100 x 100 map (the bench measures it over trials).
  const HeatGraph g = random_heat_graph(100, 100, MapKind::Independent, 42);
  Fleet f{{uav_at(50, 50, 1100)}};
  const double zz = compute_metrics(g, f, run("zigzag", g, f)).total_reward;
  const double sv = compute_metrics(g, f, run("svrec", g, f)).total_reward;
  EXPECT_GT(sv, 1.5 * zz);
}
