// The orienteering model and search on small problems whose optimum is known by hand.
#include <gtest/gtest.h>

#include <cmath>

#include "plan/Orienteering.hpp"

using namespace heatcover::plan;

namespace {

OrienteeringVehicle vehicle(double sx, double sy, double max_len, bool has_end = false, double ex = 0, double ey = 0) {
  OrienteeringVehicle v;
  v.start_x = sx, v.start_y = sy;
  v.has_end = has_end, v.end_x = ex, v.end_y = ey;
  v.budget.max_length = max_len;
  return v;
}

OrienteeringOptions iterations(long n, uint64_t seed = 1) {
  OrienteeringOptions o;
  o.time_limit_s = 0;
  o.max_iterations = n;
  o.seed = seed;
  return o;
}

}  // namespace

TEST(Orienteering, OpenPathTakesTheBestReachableCustomers) {
  // Customers on the x axis at 1..6 with scores; a budget of 3 reaches x <= 3 only, but
  // going left (x = -1, -2) is worth more: start at 0, budget 4 -> {-1,-2} then back is 2+2,
  // or {1,2,3,4} = 4. Scores make {1,2,3,4} best (1+1+1+10).
  std::vector<OrienteeringProblem::Node> c = {{1, 0, 1}, {2, 0, 1}, {3, 0, 1}, {4, 0, 10}, {5, 0, 50},
                                              {-1, 0, 5}, {-2, 0, 5}};
  OrienteeringProblem p(c, {vehicle(0, 0, 4)});
  p.build_matrix();
  const auto s = solve_orienteering(p, {}, iterations(200));
  EXPECT_TRUE(orienteering_feasible(p, s));
  EXPECT_DOUBLE_EQ(s.score, 13);
  EXPECT_LE(orienteering_route_length(p, 0, s.routes[0]), 4 + 1e-9);
}

TEST(Orienteering, FixedEndCountsTheWayThere) {
  // Start (0,0), end (10,0), budget 13: via (5,1) the path is 2*sqrt(26) = 10.20, via
  // (5,4) 2*sqrt(41) = 12.81, via (5,-6) 2*sqrt(61) = 15.62 (too long).
  std::vector<OrienteeringProblem::Node> c = {{5, 1, 3}, {5, 4, 7}, {5, -6, 100}};
  OrienteeringProblem p(c, {vehicle(0, 0, 13, true, 10, 0)});
  p.build_matrix();
  const auto s = solve_orienteering(p, {}, iterations(100));
  ASSERT_TRUE(orienteering_feasible(p, s));
  // (5,1) and (5,4) in a row: sqrt(26) + 3 + sqrt(41) = 14.5 > 13. Best: (5,4) alone, 7.
  EXPECT_DOUBLE_EQ(s.score, 7);
}

TEST(Orienteering, TimeBudgetChargesEveryVisit) {
  // Ten customers one unit apart; length is free (no length budget) but each unit of
  // length costs 1 s and each visit 4 s; 22 s allows 4 visits (4 length + 16 hover = 20;
  // 5 would be 25).
  std::vector<OrienteeringProblem::Node> c;
  for (int i = 1; i <= 10; ++i) c.push_back({double(i), 0, 1});
  OrienteeringVehicle v = vehicle(0, 0, std::numeric_limits<double>::infinity());
  v.budget.max_time = 22;
  v.budget.time_per_length = 1;
  v.budget.time_per_visit = 4;
  OrienteeringProblem p(c, {v});
  p.build_matrix();
  const auto s = solve_orienteering(p, {}, iterations(100));
  EXPECT_TRUE(orienteering_feasible(p, s));
  EXPECT_DOUBLE_EQ(s.score, 4);
}

TEST(Orienteering, SharedCustomersCountOnce) {
  // Two vehicles from the same start, a cluster reachable by both: every customer at most
  // once, and both vehicles used when one cannot take everything.
  std::vector<OrienteeringProblem::Node> c;
  for (int i = 0; i < 12; ++i) c.push_back({std::cos(i * 0.5236) * 3, std::sin(i * 0.5236) * 3, double(1 + i % 3)});
  OrienteeringProblem p(c, {vehicle(0, 0, 9, true, 0, 0), vehicle(0, 0, 9, true, 0, 0)});
  p.build_matrix();
  const auto s = solve_orienteering(p, {}, iterations(300));
  ASSERT_TRUE(orienteering_feasible(p, s));
  EXPECT_FALSE(s.routes[0].empty());
  EXPECT_FALSE(s.routes[1].empty());
  EXPECT_DOUBLE_EQ(s.score, orienteering_score(p, s));
}

TEST(Orienteering, DeterministicForSeedAndIterations) {
  std::vector<OrienteeringProblem::Node> c;
  uint64_t x = 12345;
  for (int i = 0; i < 80; ++i) {
    x = x * 6364136223846793005ULL + 1442695040888963407ULL;
    c.push_back({double((x >> 20) % 100), double((x >> 40) % 100), double(1 + (x >> 10) % 9)});
  }
  OrienteeringProblem p(c, {vehicle(50, 50, 120), vehicle(50, 50, 120, true, 0, 0)});
  p.build_matrix();
  const auto a = solve_orienteering(p, {}, iterations(150, 7));
  const auto b = solve_orienteering(p, {}, iterations(150, 7));
  EXPECT_EQ(a.routes, b.routes);
  EXPECT_TRUE(orienteering_feasible(p, a));
}

TEST(Orienteering, NeverWorseThanTheStart) {
  std::vector<OrienteeringProblem::Node> c;
  for (int i = 0; i < 30; ++i) c.push_back({double(i % 6), double(i / 6), double(1 + i % 4)});
  OrienteeringProblem p(c, {vehicle(0, 0, 10)});
  p.build_neighbours(8);  // the sparse mode used on grids
  OrienteeringSolution start;
  start.routes = {{1, 2, 3, 4, 5}};
  ASSERT_TRUE(orienteering_feasible(p, start));
  const double s0 = orienteering_score(p, start);
  const auto s = solve_orienteering(p, start, iterations(0));
  EXPECT_GE(s.score, s0);
  EXPECT_TRUE(orienteering_feasible(p, s));
  const auto s2 = solve_orienteering(p, start, iterations(200));
  EXPECT_GE(s2.score, s.score - 1e-9);
}

TEST(Orienteering, InfeasibleStartIsRejected) {
  std::vector<OrienteeringProblem::Node> c = {{1, 0, 1}, {50, 0, 1}};
  OrienteeringProblem p(c, {vehicle(0, 0, 5)});
  p.build_matrix();
  OrienteeringSolution bad;
  bad.routes = {{0, 1}};
  EXPECT_FALSE(orienteering_feasible(p, bad));
  const auto s = solve_orienteering(p, bad, iterations(20));
  EXPECT_TRUE(orienteering_feasible(p, s));
  EXPECT_DOUBLE_EQ(s.score, 1);
}
