// Transits around no-fly cells: every segment clear, shortest up to string pulling.
#include <gtest/gtest.h>

#include <cmath>

#include "plan/Transit.hpp"

using namespace heatcover::plan;

namespace {
HeatGraph open_grid(int rows, int cols) {
  return HeatGraph::from_rewards(rows, cols, std::vector<double>(size_t(rows) * cols, 1.0));
}
double polyline(const std::vector<Cell>& p) {
  double l = 0;
  for (size_t i = 1; i < p.size(); ++i) l += step_length(p[i - 1], p[i]);
  return l;
}
}  // namespace

TEST(Transit, StraightWhenClear) {
  HeatGraph g = open_grid(10, 10);
  GridTransit t(g);
  EXPECT_EQ(t.path({1, 1}, {7, 4}).size(), 2u);
  EXPECT_DOUBLE_EQ(t.length({1, 1}, {7, 4}), std::sqrt(36.0 + 9.0));
}

TEST(Transit, AroundAWallThroughItsGap) {
  // A vertical wall at col 5, rows 0..8, gap at row 9.
  HeatGraph g = open_grid(10, 11);
  std::vector<uint8_t> blocked(110, 0);
  for (int r = 0; r < 9; ++r) blocked[size_t(r) * 11 + 5] = 1;
  g.set_blocked(blocked);
  GridTransit t(g);
  const auto p = t.path({0, 0}, {0, 10});
  ASSERT_GE(p.size(), 3u);
  EXPECT_EQ(p.front(), (Cell{0, 0}));
  EXPECT_EQ(p.back(), (Cell{0, 10}));
  for (size_t i = 1; i < p.size(); ++i) EXPECT_TRUE(g.segment_clear(p[i - 1], p[i])) << i;
  for (const auto& c : p) EXPECT_FALSE(g.blocked(c));
  // It must go down to row 9 and back: at least 2 * 9 + 10 cells of Manhattan-ish detour
  // lower bound: the straight lines to the gap and back.
  const double lb = 2 * std::sqrt(9.0 * 9.0 + 5.0 * 5.0) - 1e-9;
  EXPECT_GE(t.length({0, 0}, {0, 10}), lb * 0.99);
  EXPECT_LE(t.length({0, 0}, {0, 10}), 2 * 9 + 10 + 1e-9);  // never worse than the grid path
  EXPECT_DOUBLE_EQ(t.length({0, 0}, {0, 10}), polyline(p));
  EXPECT_DOUBLE_EQ(t.length({0, 10}, {0, 0}), t.length({0, 0}, {0, 10}));
}

TEST(Transit, NoCornerCutting) {
  // Two blocked cells touching diagonally: the diagonal between the other two is not
  // flyable (the segment touches both blocked corners).
  HeatGraph g = open_grid(2, 2);
  g.set_blocked({0, 1, 1, 0});
  GridTransit t(g);
  EXPECT_TRUE(t.path({0, 0}, {1, 1}).empty());
  EXPECT_EQ(t.length({0, 0}, {1, 1}), GridTransit::kUnreachable);
}

TEST(Transit, EnclosedCellIsUnreachable) {
  HeatGraph g = open_grid(7, 7);
  std::vector<uint8_t> blocked(49, 0);
  for (int r = 1; r <= 5; ++r)
    for (int c = 1; c <= 5; ++c)
      if (r == 1 || r == 5 || c == 1 || c == 5) blocked[size_t(r) * 7 + c] = 1;
  g.set_blocked(blocked);
  GridTransit t(g);
  EXPECT_TRUE(t.path({0, 0}, {3, 3}).empty());
  EXPECT_EQ(t.length({0, 0}, {3, 3}), GridTransit::kUnreachable);
  EXPECT_FALSE(t.path({0, 0}, {6, 6}).empty());
}
