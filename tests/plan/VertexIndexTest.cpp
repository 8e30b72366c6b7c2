// The SVeC spatial index against a brute-force scan.
#include "plan/VertexIndex.hpp"

#include <gtest/gtest.h>

#include "plan/RandomMaps.hpp"

using namespace heatcover::plan;

TEST(VertexIndex, AgreesWithABruteForceScan) {
  const HeatGraph g = random_heat_graph(57, 43, MapKind::Clustered, 3);
  CoveredSet cov(g);
  VertexIndex idx(g, cov, 4.0, 8);
  Rng rng(11);
  for (int q = 0; q < 400; ++q) {
    const Cell from{int(rng.below(57)), int(rng.below(43))};
    const double maxd = q % 3 == 0 ? 10.0 : 1e9;
    const auto got = idx.nearest(from, maxd, [](Cell) { return true; }, [](Cell) { return 0.0; });
    // Brute force: nearest uncovered r >= 4, ties by lowest index.
    long best_d2 = -1;
    int best = -1;
    for (int i = 0; i < 57 * 43; ++i) {
      const Cell c = g.cell(i);
      if (cov.covered(c) || g.reward(c) < 4.0) continue;
      const long dr = c.row - from.row, dc = c.col - from.col, d2 = dr * dr + dc * dc;
      if (double(d2) > maxd * maxd) continue;
      if (best_d2 < 0 || d2 < best_d2) {
        best_d2 = d2;
        best = i;
      }
    }
    if (best < 0) {
      EXPECT_FALSE(got.has_value());
    } else {
      ASSERT_TRUE(got.has_value());
      EXPECT_EQ(g.index(*got), best) << "query " << q;
      cov.cover(*got);  // the next query must not find it again (lazy deletion)
    }
  }
}

TEST(VertexIndex, HonoursAcceptAndTieScore) {
  // Two candidates at distance 2 from (2,2): (0,2) and (2,0); the tie score prefers (2,0).
  std::vector<double> r(25, 0.0);
  r[0 * 5 + 2] = 10;
  r[2 * 5 + 0] = 10;
  r[4 * 5 + 4] = 10;
  const HeatGraph g = HeatGraph::from_rewards(5, 5, r);
  CoveredSet cov(g);
  VertexIndex idx(g, cov, 4.0, 2);
  auto got = idx.nearest({2, 2}, 100, [](Cell) { return true; },
                         [](Cell c) { return c.col == 0 ? 1.0 : 0.0; });
  ASSERT_TRUE(got);
  EXPECT_EQ(*got, (Cell{2, 0}));
  got = idx.nearest({2, 2}, 100, [](Cell c) { return c.row != 2 && c.row != 0; },
                    [](Cell) { return 0.0; });
  ASSERT_TRUE(got);
  EXPECT_EQ(*got, (Cell{4, 4}));
  EXPECT_FALSE(idx.nearest({2, 2}, 1.5, [](Cell) { return true; }, [](Cell) { return 0.0; }));
}
