// Each phase of the orienteering search (plan/orienteering/) on its own: after any move
// the state is feasible (every route within its budget, no customer twice), the score
// the state keeps equals the score recomputed from its routes, an improving local-search
// move really improves (shorter fleet or more score), and a rejected destroy/repair can
// be undone exactly (snapshot/restore). Both kinds of neighbour lists are covered:
// complete (TOP instances) and sparse (grid cells, closed and open routes).
#include <gtest/gtest.h>

#include <random>

#include "plan/orienteering/Acceptance.hpp"
#include "plan/orienteering/Search.hpp"

using namespace heatcover::plan;
using orienteering::Search;

namespace {

// Random customers in a square, `vehicles` vehicles from the centre; grid = integer
// positions and sparse neighbour lists (as the Heat-Graph builds them), else complete lists.
OrienteeringProblem random_problem(uint64_t seed, int customers, int vehicles, double budget, bool grid,
                                   bool closed) {
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> pos(0, 30), score(1, 10);
  std::vector<OrienteeringProblem::Node> c;
  for (int i = 0; i < customers; ++i) {
    double x = pos(rng), y = pos(rng);
    if (grid) x = std::floor(x), y = std::floor(y);
    c.push_back({x, y, std::round(score(rng))});
  }
  std::vector<OrienteeringVehicle> v(vehicles);
  for (auto& o : v) {
    o.start_x = o.start_y = 15;
    o.has_end = closed;
    o.end_x = o.end_y = 15;
    o.budget.max_length = budget;
  }
  OrienteeringProblem p(c, v);
  if (grid)
    p.build_neighbours(24, 6);
  else
    p.build_matrix(), p.build_neighbours(p.node_count());
  return p;
}

double total_length(const OrienteeringProblem& p, const OrienteeringSolution& s) {
  double l = 0;
  for (int k = 0; k < int(s.routes.size()); ++k) l += orienteering_route_length(p, k, s.routes[k]);
  return l;
}

::testing::AssertionResult consistent(const OrienteeringProblem& p, const Search& s, const char* after) {
  const OrienteeringSolution x = s.extract();
  if (!orienteering_feasible(p, x)) return ::testing::AssertionFailure() << "infeasible after " << after;
  const double recomputed = orienteering_score(p, x);
  if (std::fabs(recomputed - s.score()) > 1e-6)
    return ::testing::AssertionFailure() << "score " << s.score() << " but routes score " << recomputed << " after "
                                         << after;
  if (std::fabs(total_length(p, x) - s.total_length()) > 1e-6)
    return ::testing::AssertionFailure() << "length " << s.total_length() << " but routes " << total_length(p, x)
                                         << " after " << after;
  return ::testing::AssertionSuccess();
}

struct Case {
  bool grid, closed;
  int vehicles;
};

class OrienteeringMoves : public ::testing::TestWithParam<Case> {
 protected:
  OrienteeringProblem problem(uint64_t seed) const {
    const Case c = GetParam();
    return random_problem(seed, c.grid ? 300 : 80, c.vehicles, c.grid ? 60 : 45, c.grid, c.closed);
  }
};

std::vector<int> all_routes(const OrienteeringProblem& p) {
  std::vector<int> r(p.vehicle_count());
  for (int k = 0; k < p.vehicle_count(); ++k) r[k] = k;
  return r;
}

TEST_P(OrienteeringMoves, RepairFillsFeasiblyAndKeepsTheScore) {
  for (uint64_t seed = 1; seed <= 4; ++seed) {
    const OrienteeringProblem p = problem(seed);
    Search s(p, seed);
    s.load(OrienteeringSolution{std::vector<std::vector<int>>(p.vehicle_count()), 0});
    std::vector<int> pool;
    for (int u = 0; u < p.customer_count(); ++u) pool.push_back(u);
    std::vector<int> inserted;
    const int n = s.repair(pool, 0.1, &inserted);
    EXPECT_GT(n, 0);
    EXPECT_EQ(s.visited_count(), n);
    EXPECT_TRUE(consistent(p, s, "repair"));
  }
}

TEST_P(OrienteeringMoves, LocalSearchMovesNeverLoseAndStayConsistent) {
  for (uint64_t seed = 1; seed <= 4; ++seed) {
    const OrienteeringProblem p = problem(seed);
    Search s(p, seed);
    s.load(OrienteeringSolution{std::vector<std::vector<int>>(p.vehicle_count()), 0});
    std::vector<int> pool;
    for (int u = 0; u < p.customer_count(); ++u) pool.push_back(u);
    s.repair(pool, 0.9);  // a noisy fill leaves room for every move
    ASSERT_TRUE(consistent(p, s, "noisy repair"));
    const std::vector<int> nodes = s.visited_nodes();
    std::vector<int> unvisited;
    for (int u = 0; u < p.customer_count(); ++u)
      if (s.route_of(u) < 0) unvisited.push_back(u);
    struct Move {
      const char* name;
      std::function<bool()> apply;
      bool shortens;  // an applied move must shorten the fleet (else it must add score)
    };
    const std::vector<Move> moves = {
        {"two_opt", [&] { return s.two_opt(0); }, true},
        {"two_opt_near", [&] { return s.two_opt_near(nodes); }, true},
        {"relocate", [&] { return s.relocate(nodes); }, true},
        {"swap_between", [&] { return s.swap_between(nodes); }, true},
        {"tail_exchange", [&] { return !s.full() && s.tail_exchange(nodes); }, true},
        {"replace", [&] { return s.replace(unvisited); }, false},
    };
    for (const Move& m : moves) {
      const double score = s.score(), length = s.total_length();
      const bool applied = m.apply();
      EXPECT_TRUE(consistent(p, s, m.name)) << "seed " << seed;
      if (m.shortens) {
        EXPECT_NEAR(s.score(), score, 1e-9) << m.name;
        if (applied) EXPECT_LT(s.total_length(), length + 1e-9) << m.name << " seed " << seed;
        else EXPECT_NEAR(s.total_length(), length, 1e-9) << m.name;
      } else {
        EXPECT_GE(s.score(), score - 1e-9) << m.name;
      }
    }
    const double before = s.score();
    s.local_search(s.visited_nodes(), all_routes(p));
    EXPECT_TRUE(consistent(p, s, "local_search"));
    EXPECT_GE(s.score(), before - 1e-9);
  }
}

TEST_P(OrienteeringMoves, DestroyRepairAndRestoreAreExact) {
  for (uint64_t seed = 1; seed <= 4; ++seed) {
    const OrienteeringProblem p = problem(seed);
    Search s(p, seed);
    s.load(OrienteeringSolution{std::vector<std::vector<int>>(p.vehicle_count()), 0});
    std::vector<int> pool;
    for (int u = 0; u < p.customer_count(); ++u) pool.push_back(u);
    s.repair(pool, 0.1);
    const auto snap = s.snapshot();
    const OrienteeringSolution kept = s.extract();
    const int ops = p.vehicle_count() > 1 ? 5 : 4;
    for (int op = 0; op < ops; ++op) {
      const double score = s.score();
      const std::vector<int> removed = s.destroy(op, 5);
      EXPECT_TRUE(consistent(p, s, "destroy"));
      double lost = 0;
      for (int u : removed) {
        EXPECT_EQ(s.route_of(u), -1) << "removed node still routed, op " << op;
        lost += p.score(u);
      }
      EXPECT_NEAR(s.score(), score - lost, 1e-9) << "op " << op;
      std::vector<int> back = s.unvisited_near(removed);
      back.insert(back.end(), removed.begin(), removed.end());
      s.repair(back, 0.3);
      EXPECT_TRUE(consistent(p, s, "repair after destroy"));
      s.restore(snap);
      EXPECT_TRUE(consistent(p, s, "restore"));
      EXPECT_EQ(s.extract().routes, kept.routes) << "op " << op;
    }
    if (!s.full()) {
      std::vector<int> removed;
      const std::vector<int> ins = s.rewalk(6, &removed);
      EXPECT_TRUE(consistent(p, s, "rewalk"));
      for (int u : ins) EXPECT_GE(s.route_of(u), 0);
      for (int k = 0; k < p.vehicle_count(); ++k) s.extend(k);
      EXPECT_TRUE(consistent(p, s, "extend"));
    }
  }
}

INSTANTIATE_TEST_SUITE_P(Lists, OrienteeringMoves,
                         ::testing::Values(Case{false, true, 1}, Case{false, true, 3}, Case{false, false, 2},
                                           Case{true, true, 1}, Case{true, true, 3}, Case{true, false, 4}),
                         [](const auto& param_info) {
                           return std::string(param_info.param.grid ? "sparse" : "complete") +
                                  (param_info.param.closed ? "Closed" : "Open") + std::to_string(param_info.param.vehicles);
                         });

TEST(OrienteeringAcceptance, BetterIsScoreThenLength) {
  using orienteering::better;
  EXPECT_TRUE(better(10, 5, 9, 1));
  EXPECT_FALSE(better(9, 1, 10, 5));
  EXPECT_TRUE(better(10, 4, 10, 5));
  EXPECT_FALSE(better(10, 5, 10, 5));
}

TEST(OrienteeringAcceptance, TemperatureFallsToZeroAndWorseMovesGetRarer) {
  const orienteering::SearchParams params;
  const double hot = orienteering::temperature(params, true, 100, 10, 0.0);
  const double cool = orienteering::temperature(params, true, 100, 10, 0.9);
  EXPECT_DOUBLE_EQ(hot, params.temperature_complete * 10);
  EXPECT_LT(cool, hot);
  EXPECT_DOUBLE_EQ(orienteering::temperature(params, true, 100, 10, 1.0), 1e-9);
  // Improvements are always taken; a loss of 5 at temperature 20 about exp(-1/4) = 78% of
  // the time, at temperature 1 about exp(-5) = 0.7%.
  orienteering::Rng rng{7};
  EXPECT_TRUE(orienteering::accept(rng, params, 11, 5, 10, 5, 1.0));
  int warm = 0, cold = 0;
  for (int i = 0; i < 2000; ++i) {
    warm += orienteering::accept(rng, params, 5, 5, 10, 5, 20.0);
    cold += orienteering::accept(rng, params, 5, 5, 10, 5, 1.0);
  }
  EXPECT_GT(warm, 1400);
  EXPECT_LT(cold, 60);
}

}  // namespace
