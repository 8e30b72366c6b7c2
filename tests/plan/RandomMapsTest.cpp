// The benchmark map generators: seeded, five levels in equal shares, clustered maps clustered.
#include "plan/RandomMaps.hpp"

#include <gtest/gtest.h>

#include <set>

#include <map>

using namespace heatcover::plan;

namespace {
// Fraction of 4-neighbour pairs with the same level.
double same_level_pairs(const std::vector<float>& h, int rows, int cols) {
  long same = 0, all = 0;
  for (int r = 0; r < rows; ++r)
    for (int c = 0; c + 1 < cols; ++c, ++all) same += h[r * cols + c] == h[r * cols + c + 1];
  return double(same) / all;
}
}  // namespace

TEST(RandomMaps, SeededAndFiveLevelsInEqualShares) {
  for (MapKind k : {MapKind::Independent, MapKind::Clustered}) {
    const auto a = random_heat(50, 50, k, 9), b = random_heat(50, 50, k, 9), c = random_heat(50, 50, k, 10);
    EXPECT_EQ(a, b);
    EXPECT_NE(a, c);
    std::map<float, int> count;
    for (float h : a) ++count[h];
    ASSERT_EQ(count.size(), 5u);
    for (const auto& [level, n] : count) EXPECT_NEAR(n, 500, k == MapKind::Clustered ? 1 : 90) << level;
  }
}

TEST(RandomMaps, ClusteredMapsHaveRegions) {
  const double ind = same_level_pairs(random_heat(100, 100, MapKind::Independent, 1), 100, 100);
  const double clu = same_level_pairs(random_heat(100, 100, MapKind::Clustered, 1), 100, 100);
  EXPECT_NEAR(ind, 0.2, 0.03);
  EXPECT_GT(clu, 0.45);
}

TEST(RandomMaps, StartCellsAreUsableAndDistinct) {
  std::vector<uint8_t> in(100, 1);
  for (int i = 0; i < 50; ++i) in[i] = 0;
  const HeatGraph g = HeatGraph::from_rewards(10, 10, std::vector<double>(100, 1.0), in);
  const auto s = random_start_cells(g, 20, 5);
  ASSERT_EQ(s.size(), 20u);
  for (size_t i = 0; i < s.size(); ++i) {
    EXPECT_TRUE(g.usable(s[i]));
    for (size_t j = 0; j < i; ++j) EXPECT_FALSE(s[i] == s[j]);
  }
}

TEST(RandomMaps, ContinuousHeatIsUniformAndSeeded) {
  const auto a = random_heat(60, 60, MapKind::Continuous, 4);
  EXPECT_EQ(a, random_heat(60, 60, MapKind::Continuous, 4));
  EXPECT_NE(a, random_heat(60, 60, MapKind::Continuous, 5));
  double sum = 0;
  std::set<float> distinct;
  for (float h : a) {
    ASSERT_GE(h, 0.0f);
    ASSERT_LE(h, 1.0f);
    sum += h;
    distinct.insert(h);
  }
  EXPECT_NEAR(sum / a.size(), 0.5, 0.03);
  EXPECT_GT(distinct.size(), a.size() * 9 / 10);  // no quantised levels
}
