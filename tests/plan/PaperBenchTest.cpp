// The paper's experiment settings and the bench runner.
#include "plan/PaperBench.hpp"

#include <gtest/gtest.h>

#include <set>

using namespace heatcover::plan;

TEST(PaperBench, SettingsAreThePapers) {
  const auto s = paper_settings();
  // Scene: 2 d_m x 2 fleet sizes; random: 2 sizes x 2 kinds x 2 d_m x 2 fleet sizes.
  ASSERT_EQ(s.size(), 4u + 16u);
  std::multiset<std::pair<int, double>> got;
  for (const auto& x : s) {
    got.insert({x.uavs, x.d_m});
    if (x.map == "scene") {
      EXPECT_EQ(x.rows, 19);
      EXPECT_EQ(x.cols, 20);
    }
  }
  for (double d : {90, 150}) EXPECT_EQ(got.count({1, d}), 1u);
  for (double d : {180, 300}) EXPECT_EQ(got.count({6, d}), 1u);
  for (double d : {250, 550, 1100, 2100}) EXPECT_EQ(got.count({1, d}), 2u);  // both random kinds
  for (double d : {450, 1050, 1800, 4200}) EXPECT_EQ(got.count({6, d}), 2u);
}

TEST(PaperBench, DeterministicAndSvrecLeads) {
  PaperBenchOptions o;
  o.trials = 3;
  const auto a = run_paper_bench(o, heatcover::no_progress());
  const auto b = run_paper_bench(o, heatcover::no_progress());
  ASSERT_EQ(a.cells.size(), 20u * 4u);
  for (size_t i = 0; i < a.cells.size(); ++i) {
    EXPECT_EQ(a.cells[i].reward.mean, b.cells[i].reward.mean);
    EXPECT_EQ(a.cells[i].sigma.mean, b.cells[i].sigma.mean);
    EXPECT_EQ(a.cells[i].reward.count, 3);
    EXPECT_GT(a.cells[i].bound_ratio.mean, 0);
    EXPECT_LE(a.cells[i].bound_ratio.mean, 1);
  }
  // On 100 x 100 maps SVReC collects well over Zig-Zag (the paper's claim).
  for (const auto& c : a.cells) {
    if (c.algorithm != "svrec" || c.setting.map != "100x100") continue;
    for (const auto& z : a.cells)
      if (z.algorithm == "zigzag" && z.setting.map == c.setting.map && z.setting.kind == c.setting.kind &&
          z.setting.uavs == c.setting.uavs && z.setting.d_m == c.setting.d_m) {
        EXPECT_GT(c.reward.mean, 1.3 * z.reward.mean);
      }
  }
}

TEST(PaperBench, StatIsMeanAndSampleStd) {
  const Stat s = make_stat({1, 2, 3, 4});
  EXPECT_DOUBLE_EQ(s.mean, 2.5);
  EXPECT_NEAR(s.std, 1.2909944487358056, 1e-12);
  EXPECT_EQ(s.count, 4);
  EXPECT_EQ(make_stat({}).count, 0);
}

TEST(PaperBench, ReturnVariantsAreExtraColumnsOnTheSameMaps) {
  PaperBenchOptions o;
  o.trials = 1;
  o.algorithms = {"greedy", "svrec"};
  o.return_variants = true;
  const auto r = run_paper_bench(o, heatcover::no_progress());
  const auto settings = paper_settings();
  ASSERT_EQ(r.cells.size(), settings.size() * 4);
  int cheaper = 0;
  for (const auto& open : r.cells) {
    if (open.algorithm.find('+') != std::string::npos) continue;
    const PaperCell* ret = nullptr;
    for (const auto& c : r.cells)
      if (c.algorithm == open.algorithm + "+return" && c.setting.map == open.setting.map &&
          c.setting.uavs == open.setting.uavs && c.setting.d_m == open.setting.d_m &&
          c.setting.kind == open.setting.kind && c.setting.rows == open.setting.rows)
        ret = &c;
    ASSERT_NE(ret, nullptr) << open.algorithm;
    // The way home costs budget: never above the bound, and below the open path on some
    // of the paper's columns (a loop cannot always be as rich as an open path).
    EXPECT_LE(ret->bound_ratio.mean, 1.0 + 1e-9);
    cheaper += ret->reward.mean < open.reward.mean - 1e-9;
  }
  EXPECT_GT(cheaper, 0);
}
