// `heatcover bench paper` and the bench dispatcher through the real binary.
#include <cpl_json.h>
#include <gtest/gtest.h>

#include <sstream>

#include "support/TestSupport.hpp"

using namespace heatcover;
using heatcover::test::run_heatcover;

TEST(BenchPaper, PrintsTheTablesAndWritesCsvAndJson) {
  const std::string dir = test::temp_dir("bench-paper") + "/out";
  const auto r = run_heatcover({"bench", "paper", "--trials", "3", "-o", dir});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  for (const std::string t : {"### Table I (n = 1)", "### Table II (n = 6", "### Table III", "R / upper bound",
                              "| SVReC |", "| Zig-Zag |", "| Na-Greedy |", "| Heu-Greedy |",
                              "SVReC has the highest mean R in 20 of 20 columns"})
    EXPECT_NE(r.out.find(t), std::string::npos) << t << "\n" << r.out;
  const std::string csv = test::read_file(dir + "/paper.csv");
  std::istringstream lines(csv);
  std::string line;
  int n = 0;
  std::getline(lines, line);
  EXPECT_EQ(line.rfind("map,kind,rows,cols,uavs,d_m,algorithm,trials,", 0), 0u);
  while (std::getline(lines, line)) ++n;
  EXPECT_EQ(n, 80);
  CPLJSONDocument doc;
  ASSERT_TRUE(doc.Load(dir + "/paper.json"));
  EXPECT_EQ(doc.GetRoot().GetInteger("trials"), 3);
  EXPECT_EQ(doc.GetRoot().GetArray("cells").Size(), 80);
  // Outputs are not replaced without --overwrite.
  const auto again = run_heatcover({"bench", "paper", "--trials", "1", "-o", dir});
  EXPECT_EQ(again.exit_code, 7);
  EXPECT_NE(again.err.find("already exists"), std::string::npos);
}

TEST(BenchPaper, SameSeedSameTables) {
  const auto a = run_heatcover({"bench", "paper", "--trials", "2", "--algorithm", "svrec", "--algorithm", "zigzag"});
  const auto b = run_heatcover({"bench", "paper", "--trials", "2", "--algorithm", "svrec", "--algorithm", "zigzag"});
  ASSERT_EQ(a.exit_code, 0) << a.err;
  // Everything but the wall-time table is deterministic.
  auto cut = [](const std::string& s) { return s.substr(0, s.find("### R / upper bound")); };
  EXPECT_EQ(cut(a.out), cut(b.out));
  EXPECT_EQ(a.out.find("Na-Greedy"), std::string::npos);
}

TEST(BenchCommand, UnknownBenchmarkAndBadOptions) {
  const auto u = run_heatcover({"bench", "nope"});
  EXPECT_EQ(u.exit_code, 2);
  EXPECT_NE(u.err.find("paper"), std::string::npos);
  EXPECT_EQ(run_heatcover({"bench"}).exit_code, 2);
  EXPECT_EQ(run_heatcover({"bench", "paper", "--trials", "0"}).exit_code, 2);
  EXPECT_EQ(run_heatcover({"bench", "paper", "--algorithm", "astar"}).exit_code, 2);
  const auto h = run_heatcover({"bench", "--help"});
  EXPECT_EQ(h.exit_code, 0);
  EXPECT_NE(h.out.find("speed"), std::string::npos);
}

TEST(BenchSpeed, PrintsATimingTable) {
  const auto r = run_heatcover({"bench", "speed", "--reps", "2", "--algorithm", "svrec"});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(r.out.find("| svrec | 100x100 clustered | 6 x 700 |"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("| svrec | 1000x1000 clustered | 20 x 2000 |"), std::string::npos) << r.out;
}
