// The parallel searches (`--threads`): parallel proposals inside one annealing run
// (plan/orienteering/Proposals.cpp, the default on grids) and independent workers
// exchanging their best (Parallel.cpp, on TOP instances or with exchange_every > 0), and the
// starting walks: reproducible for a thread count and an iteration count, valid plans, the
// independent workers never worse than one thread at the same iterations per thread
// (worker 0 is the one-thread search), proposals taken two per step on a fleet, every
// worker stops on Ctrl-C or when the caller says stop. Plus p5.3.e, the small Chao
// instance whose listed best-known score needs truncated distances (bench top --distances
// truncated).
#include <gtest/gtest.h>

#include <cmath>
#include <cstdlib>

#include "core/Cancel.hpp"
#include "core/Error.hpp"
#include "core/Threads.hpp"
#include "plan/Best.hpp"
#include "plan/Metrics.hpp"
#include "plan/RandomMaps.hpp"
#include "plan/Top.hpp"

using namespace heatcover;
using namespace heatcover::plan;

namespace {

const std::string kData = std::string(HEATCOVER_TEST_DATA) + "/top/";

PlannerOptions opts(long iterations, int threads, uint64_t seed = 1, long exchange_every = 0) {
  PlannerOptions o;
  o.exchange_every = exchange_every;
  o.max_iterations = iterations;
  o.time_limit_s = 0;
  o.seed = seed;
  o.threads = threads;
  return o;
}

double reward(const Plan& p) {
  double r = 0;
  for (const auto& route : p.routes) r += route_reward(route);
  return r;
}

void expect_same(const Plan& a, const Plan& b) {
  ASSERT_EQ(a.routes.size(), b.routes.size());
  for (size_t k = 0; k < a.routes.size(); ++k) {
    ASSERT_EQ(a.routes[k].waypoints.size(), b.routes[k].waypoints.size()) << "uav " << k;
    for (size_t i = 0; i < a.routes[k].waypoints.size(); ++i)
      EXPECT_EQ(a.routes[k].waypoints[i].cell, b.routes[k].waypoints[i].cell) << "uav " << k << " waypoint " << i;
  }
}

Fleet fleet_on(const HeatGraph& g, int n, double length_cells, uint64_t seed, bool ret = false) {
  Fleet f;
  for (const auto& s : random_start_cells(g, n, seed)) {
    Uav u;
    u.start = s;
    u.budget.max_length_cells = length_cells;
    u.return_to_start = ret;
    f.uavs.push_back(u);
  }
  return f;
}

// No-fly rectangles (never on the starts): the search then uses the caching detour oracle.
HeatGraph with_no_fly(const HeatGraph& g, const Fleet& f) {
  std::vector<uint8_t> b(size_t(g.rows()) * g.cols(), 0);
  for (int r = 8; r < 14; ++r)
    for (int c = 5; c < 30; ++c) b[size_t(r) * g.cols() + c] = 1;
  for (int r = 20; r < 32; ++r)
    for (int c = 18; c < 22; ++c) b[size_t(r) * g.cols() + c] = 1;
  for (const auto& u : f.uavs) b[size_t(g.index(u.start))] = 0;
  HeatGraph out = g;
  out.set_blocked(b);
  return out;
}

}  // namespace

TEST(ParallelSearch, TwoThreadsRepeatForAnIterationCount) {
  const HeatGraph g = random_heat_graph(40, 40, MapKind::Clustered, 5);
  const Fleet f = fleet_on(g, 3, 80, 6);
  BestPlanner planner;
  const Plan a = planner.plan(g, f, opts(300, 2, 9), no_progress());
  const Plan b = planner.plan(g, f, opts(300, 2, 9), no_progress());
  expect_same(a, b);
  EXPECT_TRUE(check_plan(g, f, a).empty());
}

TEST(ParallelSearch, OneThreadIsTheOneThreadSearch) {
  // threads = 1 is the library default and the search as it was: no worker, no exchange.
  const HeatGraph g = random_heat_graph(40, 40, MapKind::Independent, 3);
  const Fleet f = fleet_on(g, 2, 70, 4);
  PlannerOptions plain;
  plain.max_iterations = 200;
  plain.time_limit_s = 0;
  plain.seed = 2;
  EXPECT_EQ(plain.threads, 1);
  BestPlanner planner;
  BestStats s1;
  const Plan a = plan_best(g, f, plain, no_progress(), best_starting_plan(g, f, plain), &s1);
  const Plan b = planner.plan(g, f, opts(200, 1, 2), no_progress());
  expect_same(a, b);
  EXPECT_EQ(s1.iterations, 200);
}

TEST(ParallelSearch, IndependentWorkersNeverWorseAtTheSameIterationsPerThread) {
  for (uint64_t seed : {1, 2, 3}) {
    const HeatGraph g = random_heat_graph(40, 40, seed == 2 ? MapKind::Independent : MapKind::Clustered, seed);
    const Fleet f = fleet_on(g, seed == 3 ? 1 : 3, seed == 3 ? 150 : 60, seed + 10, seed == 1);
    BestPlanner planner;
    const Plan one = planner.plan(g, f, opts(400, 1, seed), no_progress());
    const Plan two = planner.plan(g, f, opts(400, 2, seed, 200), no_progress());
    const Plan again = planner.plan(g, f, opts(400, 2, seed, 200), no_progress());
    expect_same(two, again);
    EXPECT_TRUE(check_plan(g, f, two).empty()) << "seed " << seed;
    EXPECT_GE(reward(two), reward(one) - 1e-9) << "seed " << seed;
  }
}

// Proposals on a fleet and a single UAV, with and without return: valid plans, the same
// plan again, and never below the starting plan.
TEST(ParallelSearch, ProposalsGiveValidRepeatablePlans) {
  for (uint64_t seed : {1, 2, 3}) {
    const HeatGraph g = random_heat_graph(40, 40, seed == 2 ? MapKind::Independent : MapKind::Clustered, seed);
    const Fleet f = fleet_on(g, seed == 3 ? 1 : 3, seed == 3 ? 150 : 60, seed + 10, seed == 1);
    const PlannerOptions o = opts(400, 2, seed);
    const Plan start = best_starting_plan(g, f, o);
    BestStats st;
    const Plan two = plan_best(g, f, o, no_progress(), start, &st);
    const Plan again = plan_best(g, f, o, no_progress(), start);
    expect_same(two, again);
    for (const auto& problem : check_plan(g, f, two)) ADD_FAILURE() << "seed " << seed << ": " << problem;
    EXPECT_GE(reward(two), reward(start) - 1e-9) << "seed " << seed;
    EXPECT_EQ(st.iterations, 800) << "seed " << seed;  // 400 steps of 2 perturbations
    // On a fleet some steps take both proposals (they changed different routes).
    if (f.uavs.size() > 1) {
      EXPECT_GT(st.adoptions, 0) << "seed " << seed;
    }
  }
}

TEST(ParallelSearch, NoFlyZonesGiveEachWorkerItsOwnDetours) {
  const HeatGraph base = random_heat_graph(40, 40, MapKind::Clustered, 8);
  const Fleet f = fleet_on(base, 3, 70, 12, true);
  const HeatGraph g = with_no_fly(base, f);
  BestPlanner planner;
  const Plan a = planner.plan(g, f, opts(200, 3, 4), no_progress());
  const Plan b = planner.plan(g, f, opts(200, 3, 4), no_progress());
  expect_same(a, b);
  for (const auto& problem : check_plan(g, f, a)) ADD_FAILURE() << problem;
  const Plan one = planner.plan(g, f, opts(200, 1, 4), no_progress());
  const Plan ind = planner.plan(g, f, opts(200, 3, 4, 50), no_progress());
  for (const auto& problem : check_plan(g, f, ind)) ADD_FAILURE() << problem;
  EXPECT_GE(reward(ind), reward(one) - 1e-9);
}

// Only the caller's "stop" or Ctrl-C can end these searches (10^12 iterations per
// worker): a worker that missed it would hang the test until its kill timeout.
TEST(ParallelSearch, CallerStopEndsEveryWorker) {
  const HeatGraph g = random_heat_graph(60, 60, MapKind::Independent, 2);
  const Fleet f = fleet_on(g, 2, 200, 3);
  int calls = 0;
  const ProgressFn stop = [&](double, const std::string&) { return ++calls < 3; };
  BestStats st;
  const Plan p = plan_best(g, f, opts(1000000000000L, 2), stop, std::nullopt, &st);
  EXPECT_LT(st.iterations, 2000000000000L);
  EXPECT_TRUE(check_plan(g, f, p).empty());
  EXPECT_GT(reward(p), 0);
}

// A time limit and no iteration cap: every worker ends on its own clock (or the test's
// kill timeout reports a hang); how close to the limit is a benchmark, not a test.
TEST(ParallelSearch, TimeLimitEndsEveryWorker) {
  const HeatGraph g = random_heat_graph(60, 60, MapKind::Clustered, 4);
  const Fleet f = fleet_on(g, 3, 120, 5);
  PlannerOptions o = opts(-1, 2);
  o.time_limit_s = 0.3;
  const Plan p = BestPlanner().plan(g, f, o, no_progress());
  EXPECT_TRUE(check_plan(g, f, p).empty());
  EXPECT_GT(reward(p), 0);
}

TEST(ParallelSearch, CancelEndsEveryWorker) {
  const HeatGraph g = random_heat_graph(80, 80, MapKind::Clustered, 9);
  const Fleet f = fleet_on(g, 4, 150, 4);
  const PlannerOptions o = opts(1000000000000L, 2);
  const Plan start = best_starting_plan(g, f, o);
  // Ctrl-C arrives during the search (at worker 0's first progress report).
  const ProgressFn ctrl_c = [](double, const std::string&) {
    request_cancel();
    return true;
  };
  const Plan p = plan_best(g, f, o, ctrl_c, start);
  const bool cancelled = cancel_requested();
  reset_cancel();
  EXPECT_TRUE(cancelled);
  EXPECT_TRUE(check_plan(g, f, p).empty());
  EXPECT_GE(reward(p), reward(start) - 1e-9);
}

// A time limit and no iteration count on a grid: the asynchronous proposals
// (plan/orienteering/Async.cpp). On a fleet with return, one UAV, and no-fly zones (each
// worker its own detour oracle): a valid plan, never below its start, both workers' perturbations
// counted. (How much it gains in the time is a benchmark, BENCHMARKS.md.)
TEST(ParallelSearch, AsyncTimedRunImprovesOnItsStart) {
  for (int variant = 0; variant < 3; ++variant) {
    const HeatGraph base = random_heat_graph(50, 50, variant == 1 ? MapKind::Independent : MapKind::Clustered, 20 + variant);
    const Fleet f = fleet_on(base, variant == 1 ? 1 : 3, variant == 1 ? 250 : 90, 30 + variant, variant != 1);
    const HeatGraph g = variant == 2 ? with_no_fly(base, f) : base;
    // The start: the fixed untimed walks, so that the search has all of its time limit.
    const Plan start = best_starting_plan(g, f, opts(100, 2, 5));
    PlannerOptions o = opts(-1, 2, 5);
    o.time_limit_s = 0.4;
    BestStats st;
    const Plan p = plan_best(g, f, o, no_progress(), start, &st);
    for (const auto& problem : check_plan(g, f, p)) ADD_FAILURE() << "variant " << variant << ": " << problem;
    EXPECT_GE(reward(p), reward(start) - 1e-9) << "variant " << variant;
    EXPECT_GE(st.final_reward, st.start_reward - 1e-9) << "variant " << variant;
    EXPECT_GT(st.iterations, 0) << "variant " << variant;
  }
}

// The asynchronous search at a count of perturbations (bench best --async): exactly
// iterations x threads of them, a valid plan, never below its start.
TEST(ParallelSearch, AsyncProposalsAtACountOfPerturbations) {
  const HeatGraph g = random_heat_graph(50, 50, MapKind::Clustered, 7);
  const Fleet f = fleet_on(g, 3, 90, 8, true);
  PlannerOptions o = opts(300, 2, 6);
  o.async_proposals = true;
  const Plan start = best_starting_plan(g, f, o);
  BestStats st;
  const Plan p = plan_best(g, f, o, no_progress(), start, &st);
  for (const auto& problem : check_plan(g, f, p)) ADD_FAILURE() << problem;
  EXPECT_GE(reward(p), reward(start) - 1e-9);
  EXPECT_EQ(st.iterations, 600);
}

// The same search with an hour's time limit: only Ctrl-C or the caller's stop can end it
// (a worker that missed either would hang the test until its kill timeout).
TEST(ParallelSearch, AsyncTimedRunStopsOnCancelAndOnTheCallersStop) {
  const HeatGraph g = random_heat_graph(80, 80, MapKind::Clustered, 11);
  const Fleet f = fleet_on(g, 4, 150, 6);
  const Plan start = best_starting_plan(g, f, opts(100, 2, 3));
  PlannerOptions o = opts(-1, 2, 3);
  o.time_limit_s = 3600;
  int calls = 0;
  const ProgressFn ctrl_c = [&](double, const std::string&) {
    if (++calls == 4) request_cancel();
    return true;
  };
  BestStats st;
  const Plan p = plan_best(g, f, o, ctrl_c, start, &st);
  const bool cancelled = cancel_requested();
  reset_cancel();
  EXPECT_TRUE(cancelled);
  EXPECT_GE(calls, 4);
  for (const auto& problem : check_plan(g, f, p)) ADD_FAILURE() << problem;
  EXPECT_GE(reward(p), reward(start) - 1e-9);
  EXPECT_GT(st.iterations, 0);

  calls = 0;
  const ProgressFn stop = [&](double, const std::string&) { return ++calls < 4; };
  const Plan q = plan_best(g, f, o, stop, start, &st);
  EXPECT_EQ(calls, 4);
  for (const auto& problem : check_plan(g, f, q)) ADD_FAILURE() << problem;
  EXPECT_GE(reward(q), reward(start) - 1e-9);
}

// TOP instances (complete lists) run the independent workers: the same routes twice, never
// below one thread at the same iterations per thread, and the same as asking for them.
TEST(ParallelSearch, TopTwoThreadsRepeatAndNeverWorse) {
  const TopInstance inst = read_top_instance(kData + "p5.3.k.txt");
  OrienteeringOptions o;
  o.time_limit_s = 0;
  o.max_iterations = 600;
  o.seed = 3;
  const TopResult one = solve_top(inst, o);
  o.threads = 2;
  const TopResult a = solve_top(inst, o);
  const TopResult b = solve_top(inst, o);
  EXPECT_EQ(a.routes, b.routes);
  EXPECT_GE(a.score, one.score);
  EXPECT_EQ(a.stats.threads, 2);
  EXPECT_EQ(a.stats.iterations, 1200);
  for (size_t k = 0; k < a.routes.size(); ++k) EXPECT_LE(top_route_length(inst, a.routes[k]), inst.tmax + 1e-9);
  o.exchange_every = 200;  // the default period, asked for
  EXPECT_EQ(solve_top(inst, o).routes, a.routes);
}

namespace {

// The exact optimum of a small TOP instance by enumeration: every route over the points
// a vehicle can reach (a subset DP: shortest path from the start through a subset to the
// end) and every split of them over the vehicles. Distances under the instance's convention.
double enumerated_optimum(const TopInstance& inst, size_t expect_reachable) {
  const auto& pts = inst.points;
  auto d = [&](int a, int b) { return top_distance(inst, a, b); };
  const int end = int(pts.size()) - 1;
  std::vector<int> reach;
  for (int i = 1; i < end; ++i)
    if (d(0, i) + d(i, end) <= inst.tmax + 1e-9) reach.push_back(i);
  EXPECT_EQ(reach.size(), expect_reachable);
  const int n = int(reach.size());
  const size_t full = (size_t(1) << n);
  std::vector<double> path(full * n, 1e300);  // shortest start -> mask ending at j
  for (int j = 0; j < n; ++j) path[(size_t(1) << j) * n + j] = d(0, reach[j]);
  for (size_t m = 1; m < full; ++m)
    for (int j = 0; j < n; ++j) {
      const double v = path[m * n + j];
      if (v > inst.tmax) continue;
      for (int k = 0; k < n; ++k)
        if (!(m >> k & 1)) {
          double& w = path[(m | (size_t(1) << k)) * n + k];
          w = std::min(w, v + d(reach[j], reach[k]));
        }
    }
  std::vector<double> score(full, 0);
  std::vector<uint8_t> fits(full, 0);
  fits[0] = 1;
  for (size_t m = 1; m < full; ++m) {
    double best = 1e300;
    for (int j = 0; j < n; ++j)
      if (m >> j & 1) score[m] += pts[reach[j]].score, best = std::min(best, path[m * n + j] + d(reach[j], end));
    fits[m] = best <= inst.tmax + 1e-9;
  }
  std::vector<double> f(full, 0);  // best with the vehicles so far, within mask
  for (int v = 0; v < inst.vehicles; ++v) {
    std::vector<double> nf(full, 0);
    for (size_t m = 0; m < full; ++m)
      for (size_t s = m;; s = (s - 1) & m) {
        if (fits[s]) nf[m] = std::max(nf[m], score[s] + f[m ^ s]);
        if (s == 0) break;
      }
    f = nf;
  }
  return f[full - 1];
}

}  // namespace

// p5.3.e: 12 of its 64 points are reachable at all; the literature's 110 needs distances
// truncated to one decimal. The exact optimum with Euclidean lengths is 95: the search
// finds it with a fixed iteration count, one thread or two.
TEST(ParallelSearch, P53eReachesItsEuclideanOptimum) {
  const TopInstance inst = read_top_instance(kData + "p5.3.e.txt");
  const double optimum = enumerated_optimum(inst, 12);
  EXPECT_DOUBLE_EQ(optimum, 95);
  OrienteeringOptions o;
  o.time_limit_s = 0;
  o.max_iterations = 2000;
  EXPECT_DOUBLE_EQ(solve_top(inst, o).score, optimum);
  o.threads = 2;
  EXPECT_DOUBLE_EQ(solve_top(inst, o).score, optimum);
}

// The same instance with distances truncated to one decimal: the enumeration gives the listed 110,
// and so does the search, whose routes fit tmax under that convention.
TEST(ParallelSearch, P53eReachesTheBestKnownScoreWithTruncatedDistances) {
  TopInstance inst = read_top_instance(kData + "p5.3.e.txt");
  inst.truncated_distances = true;
  EXPECT_DOUBLE_EQ(top_distance(inst, 0, 1), std::floor(10 * std::hypot(inst.points[0].x - inst.points[1].x,
                                                                          inst.points[0].y - inst.points[1].y) + 1e-9) / 10);
  const double optimum = enumerated_optimum(inst, 12);
  EXPECT_DOUBLE_EQ(optimum, 110);
  OrienteeringOptions o;
  o.time_limit_s = 0;
  o.max_iterations = 2000;
  const TopResult r = solve_top(inst, o);
  EXPECT_DOUBLE_EQ(r.score, optimum);
  for (size_t k = 0; k < r.routes.size(); ++k) EXPECT_LE(top_route_length(inst, r.routes[k]), inst.tmax + 1e-9);
  o.threads = 2;
  EXPECT_DOUBLE_EQ(solve_top(inst, o).score, optimum);
}

// p6.4.k: the listed best-known score 546 is reached neither with Euclidean lengths (whose
// optimum is 528: scripts/top-exact enumerates every feasible route, 102335 customer sets,
// and solves the covering MIP with CBC; the TopExact tests run it) nor with truncated ones
// (optimum 564). The search reaches 528 with a fixed iteration count, one thread or two.
TEST(ParallelSearch, P64kReachesItsProvenEuclideanOptimum) {
  const TopInstance inst = read_top_instance(kData + "p6.4.k.txt");
  OrienteeringOptions o;
  o.time_limit_s = 0;
  o.max_iterations = 10000;
  const TopResult r = solve_top(inst, o);
  EXPECT_DOUBLE_EQ(r.score, 528);
  for (size_t k = 0; k < r.routes.size(); ++k) EXPECT_LE(top_route_length(inst, r.routes[k]), inst.tmax + 1e-9);
  o.threads = 2;
  EXPECT_DOUBLE_EQ(solve_top(inst, o).score, 528);
}

// p4.2.i (listed best-known score 918): without the stall kick (SearchParams::kick_every)
// one thread x 10000 iterations ends at 872 and 867 for seeds 1 and 2 (918 for seed 3),
// one of the two routes stuck in another region of the map; with it, 918 for both.
TEST(ParallelSearch, P42iLeavesItsBasinWithTheStallKick) {
  const TopInstance inst = read_top_instance(kData + "p4.2.i.txt");
  for (uint64_t seed : {1, 2}) {
    OrienteeringOptions o;
    o.time_limit_s = 0;
    o.max_iterations = 10000;
    o.seed = seed;
    const TopResult r = solve_top(inst, o);
    EXPECT_DOUBLE_EQ(r.score, 918) << "seed " << seed;
    for (size_t k = 0; k < r.routes.size(); ++k) EXPECT_LE(top_route_length(inst, r.routes[k]), inst.tmax + 1e-9);
  }
}

TEST(ParallelSearch, ThreadCounts) {
  EXPECT_EQ(parse_threads("1"), 1);
  EXPECT_EQ(parse_threads("16"), 16);
  EXPECT_GE(parse_threads("ALL_CPUS"), 1);
  EXPECT_GE(parse_threads("all_cpus"), 1);
  for (const char* bad : {"0", "-1", "abc", "2x", " 2", "1.5", "9999999"}) {
    try {
      parse_threads(bad);
      ADD_FAILURE() << bad << " accepted";
    } catch (const Error& e) {
      EXPECT_EQ(e.code(), ExitCode::Usage) << bad;
      EXPECT_NE(e.message().find("--threads"), std::string::npos);
    }
  }
  ::setenv("GDAL_NUM_THREADS", "3", 1);
  EXPECT_EQ(parse_threads(""), 3);
  EXPECT_EQ(parse_threads("2"), 2);  // the option wins over the environment
  ::setenv("GDAL_NUM_THREADS", "ALL_CPUS", 1);
  EXPECT_GE(parse_threads(""), 1);
  ::unsetenv("GDAL_NUM_THREADS");
  EXPECT_GE(parse_threads(""), 1);
}
