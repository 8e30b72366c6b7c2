// The optimiser planner on seeded random maps: every mission constraint holds (checked
// here from the waypoints, independently of the planner), it never returns less than
// SVReC on the same input, and it is reproducible for a seed and an iteration count.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <set>

#include "core/Cancel.hpp"
#include "plan/Best.hpp"
#include "plan/Metrics.hpp"
#include "plan/RandomMaps.hpp"

using namespace heatcover;
using namespace heatcover::plan;

namespace {

PlannerOptions opts(long iterations, uint64_t seed = 1) {
  PlannerOptions o;
  o.max_iterations = iterations;
  o.time_limit_s = 0;
  o.seed = seed;
  return o;
}

// Random rectangles of no-fly cells (never on the starts).
std::vector<uint8_t> random_no_fly(const HeatGraph& g, const std::vector<Cell>& starts, uint64_t seed) {
  Rng rng(seed);
  std::vector<uint8_t> b(size_t(g.rows()) * g.cols(), 0);
  for (int k = 0; k < 4; ++k) {
    const int r0 = int(rng.below(g.rows())), c0 = int(rng.below(g.cols()));
    const int h = 2 + int(rng.below(6)), w = 2 + int(rng.below(6));
    for (int r = r0; r < std::min(g.rows(), r0 + h); ++r)
      for (int c = c0; c < std::min(g.cols(), c0 + w); ++c) b[size_t(r) * g.cols() + c] = 1;
  }
  for (const auto& s : starts) b[size_t(g.index(s))] = 0;
  return b;
}

// Everything a flight needs, recomputed from the waypoints.
void expect_valid(const HeatGraph& g, const Fleet& f, const Plan& p) {
  ASSERT_EQ(p.routes.size(), f.uavs.size());
  std::set<int> covered;
  for (size_t u = 0; u < f.uavs.size(); ++u) {
    const auto& w = p.routes[u].waypoints;
    const Uav& uav = f.uavs[u];
    ASSERT_FALSE(w.empty());
    EXPECT_EQ(w.front().cell, uav.start);
    double len = 0;
    int cells = 0;
    for (size_t i = 0; i < w.size(); ++i) {
      EXPECT_TRUE(g.usable(w[i].cell)) << "uav " << u << " waypoint " << i;
      EXPECT_FALSE(g.blocked(w[i].cell));
      if (i > 0) {
        len += step_length(w[i - 1].cell, w[i].cell);
        EXPECT_TRUE(g.segment_clear(w[i - 1].cell, w[i].cell)) << "uav " << u << " segment " << i;
      }
      if (w[i].kind != WaypointKind::Transit) {
        ++cells;
        EXPECT_TRUE(covered.insert(g.index(w[i].cell)).second) << "cell covered twice";
        EXPECT_DOUBLE_EQ(w[i].reward, g.reward(w[i].cell));
      } else {
        EXPECT_EQ(w[i].reward, 0);
      }
    }
    EXPECT_LE(len, uav.budget.max_length_cells + 1e-9);
    EXPECT_LE(uav.budget.time_s(len, cells), uav.budget.max_time_s + 1e-9);
    if (uav.return_to_start) {
      EXPECT_EQ(w.back().cell, uav.start) << "uav " << u << " does not return";
    }
  }
  // The project's own checker agrees.
  for (const auto& problem : check_plan(g, f, p)) ADD_FAILURE() << problem;
}

double reward(const Plan& p) {
  double r = 0;
  for (const auto& route : p.routes) r += route_reward(route);
  return r;
}

struct Case {
  int size;
  int uavs;
  double d_m;  // total, split evenly
  MapKind kind;
  bool ret;
  bool time_budget;
  bool no_fly;
};

}  // namespace

class BestOnRandomMaps : public ::testing::TestWithParam<Case> {};

TEST_P(BestOnRandomMaps, ConstraintsHoldAndNeverBelowSvrec) {
  const Case c = GetParam();
  for (uint64_t seed = 1; seed <= 3; ++seed) {
    HeatGraph g = random_heat_graph(c.size, c.size, c.kind, seed);
    std::vector<Cell> starts = random_start_cells(g, c.uavs, seed + 100);
    if (c.no_fly) g.set_blocked(random_no_fly(g, starts, seed));
    Fleet f;
    for (int k = 0; k < c.uavs; ++k) {
      Uav u;
      u.start = starts[k];
      u.return_to_start = c.ret;
      if (c.time_budget) {
        // 25 min at 15 m/s over 40 m cells with 2 s hover, scaled down to the map.
        u.budget.max_time_s = c.d_m / c.uavs * 40.0 / 15.0 * 1.5;
      } else {
        u.budget.max_length_cells = c.d_m / c.uavs;
      }
      f.uavs.push_back(u);
    }
    const Plan sv = make_planner("svrec")->plan(g, f, opts(0), no_progress());
    BestStats st;
    const Plan best = plan_best(g, f, opts(60, seed), no_progress(), sv, &st);
    SCOPED_TRACE("seed " + std::to_string(seed));
    expect_valid(g, f, best);
    EXPECT_GE(reward(best), reward(sv) - 1e-9);
    EXPECT_DOUBLE_EQ(st.final_reward, reward(best));
    // The reported metrics agree with the waypoints.
    EXPECT_NEAR(compute_metrics(g, f, best).total_reward, reward(best), 1e-6);
  }
}

INSTANTIATE_TEST_SUITE_P(
    Maps, BestOnRandomMaps,
    ::testing::Values(Case{50, 1, 250, MapKind::Independent, false, false, false},
                      Case{50, 6, 450, MapKind::Clustered, false, false, false},
                      Case{50, 1, 250, MapKind::Clustered, true, false, false},
                      Case{50, 3, 300, MapKind::Independent, false, true, false},
                      Case{40, 2, 200, MapKind::Independent, true, true, true},
                      Case{40, 1, 150, MapKind::Clustered, false, false, true},
                      Case{60, 6, 600, MapKind::Clustered, true, false, true},
                      Case{60, 6, 900, MapKind::Continuous, true, true, false},
                      Case{60, 6, 1200, MapKind::Continuous, false, false, true}));

TEST(Best, ImprovesOnSvrecOnAPaperSetting) {
  // 50 x 50, n = 1, d_m = 250 (paper, Table I): a real improvement, not just a copy.
  HeatGraph g = random_heat_graph(50, 50, MapKind::Independent, 11);
  Fleet f;
  Uav u;
  u.start = random_start_cells(g, 1, 12)[0];
  u.budget.max_length_cells = 250;
  f.uavs.push_back(u);
  const Plan sv = make_planner("svrec")->plan(g, f, opts(0), no_progress());
  const Plan best = plan_best(g, f, opts(300), no_progress(), sv);
  expect_valid(g, f, best);
  EXPECT_GT(reward(best), 1.1 * reward(sv));
}

TEST(Best, ReproducibleForSeedAndIterations) {
  HeatGraph g = random_heat_graph(40, 40, MapKind::Clustered, 5);
  Fleet f;
  for (const auto& s : random_start_cells(g, 3, 6)) {
    Uav u;
    u.start = s;
    u.budget.max_length_cells = 80;
    f.uavs.push_back(u);
  }
  BestPlanner planner;
  const Plan a = planner.plan(g, f, opts(80, 9), no_progress());
  const Plan b = planner.plan(g, f, opts(80, 9), no_progress());
  ASSERT_EQ(a.routes.size(), b.routes.size());
  for (size_t k = 0; k < a.routes.size(); ++k) {
    ASSERT_EQ(a.routes[k].waypoints.size(), b.routes[k].waypoints.size());
    for (size_t i = 0; i < a.routes[k].waypoints.size(); ++i)
      EXPECT_EQ(a.routes[k].waypoints[i].cell, b.routes[k].waypoints[i].cell);
  }
  EXPECT_EQ(a.algorithm, "best");
}

TEST(Best, StopsWhenTheCallerCancels) {
  HeatGraph g = random_heat_graph(60, 60, MapKind::Independent, 2);
  Fleet f;
  Uav u;
  u.start = {30, 30};
  u.budget.max_length_cells = 400;
  f.uavs.push_back(u);
  // No time limit and more iterations than any machine runs: only the caller's "stop"
  // can end this search; a planner that ignored it would hang (the test's kill timeout).
  const PlannerOptions o = opts(1000000000000L);
  int calls = 0;
  const ProgressFn stop = [&](double, const std::string&) { return ++calls < 2; };
  BestStats st;
  const Plan p = plan_best(g, f, o, stop, std::nullopt, &st);
  EXPECT_LT(st.iterations, 1000000000000L);
  expect_valid(g, f, p);
  EXPECT_GT(reward(p), 0);
}

TEST(Best, RegisteredAsDefaultAlgorithm) {
  EXPECT_EQ(planner_names().front(), "best");
  EXPECT_EQ(make_planner("best")->name(), "best");
}

// A huge map and a short limit, no iteration cap: every phase (setup, the first repair and
// local search from SVReC's plan, the timed loop) honours the limit, or the search would
// run on until the test's kill timeout (a hang, not a slow run); the plan is valid and
// >= SVReC. How close to the limit it stops is a benchmark (`bench best`), not a test:
// wall-clock figures depend on the machine's load.
TEST(Best, HugeMapHonoursTheTimeLimit) {
  HeatGraph g = random_heat_graph(800, 800, MapKind::Independent, 5);
  const std::vector<Cell> starts = random_start_cells(g, 30, 7);
  Fleet f;
  for (const Cell& s : starts) {
    Uav u;
    u.start = s;
    u.budget.max_length_cells = 3000;
    f.uavs.push_back(u);
  }
  const Plan sv = make_planner("svrec")->plan(g, f, opts(0), no_progress());
  PlannerOptions o;
  o.time_limit_s = 0.5;
  o.seed = 3;
  o.max_iterations = -1;
  BestStats st;
  const Plan best = plan_best(g, f, o, no_progress(), sv, &st);
  std::printf("search stopped after %.3f s of a %.1f s limit, %ld iterations\n", st.seconds, o.time_limit_s,
              long(st.iterations));
  expect_valid(g, f, best);
  EXPECT_GE(reward(best), reward(sv) - 1e-9);
}

// Ctrl-C (the cancel flag) ends the search, even without a time limit: 10^8 iterations
// would run for hours, so a search that ignored the flag hangs (the test's kill timeout).
TEST(Best, CancelStopsAnUnlimitedSearch) {
  HeatGraph g = random_heat_graph(300, 300, MapKind::Clustered, 9);
  const std::vector<Cell> starts = random_start_cells(g, 6, 4);
  Fleet f;
  for (const Cell& s : starts) {
    Uav u;
    u.start = s;
    u.budget.max_length_cells = 400;
    f.uavs.push_back(u);
  }
  const Plan sv = make_planner("svrec")->plan(g, f, opts(0), no_progress());
  request_cancel();
  BestStats st;
  const Plan best = plan_best(g, f, opts(100000000), no_progress(), sv, &st);
  reset_cancel();
  EXPECT_LT(st.iterations, 100000000);
  expect_valid(g, f, best);
  EXPECT_GE(reward(best), reward(sv) - 1e-9);
}
