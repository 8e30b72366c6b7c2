// Chao TOP reading and solving (instances copied into tests/data/top).
#include <gtest/gtest.h>

#include <cmath>
#include <fstream>

#include "core/Error.hpp"
#include "plan/Top.hpp"
#include "support/TestSupport.hpp"

using namespace heatcover;
using namespace heatcover::plan;

namespace {
const std::string kData = std::string(HEATCOVER_TEST_DATA) + "/top/";

void check_solution(const TopInstance& inst, const TopResult& r) {
  std::vector<int> seen(inst.points.size(), 0);
  double score = 0;
  ASSERT_EQ(int(r.routes.size()), inst.vehicles);
  for (const auto& route : r.routes) {
    double len = 0;
    int prev = 0;
    for (int i : route) {
      ASSERT_GT(i, 0);
      ASSERT_LT(i, int(inst.points.size()) - 1);
      EXPECT_EQ(seen[i]++, 0) << "point " << i << " visited twice";
      score += inst.points[i].score;
      len += std::hypot(inst.points[i].x - inst.points[prev].x, inst.points[i].y - inst.points[prev].y);
      prev = i;
    }
    const auto& end = inst.points.back();
    len += std::hypot(end.x - inst.points[prev].x, end.y - inst.points[prev].y);
    if (!route.empty()) {
      EXPECT_LE(len, inst.tmax + 1e-9);
    }
  }
  EXPECT_DOUBLE_EQ(score, r.score);
}
}  // namespace

TEST(Top, ReadsInstanceHeaderAndPoints) {
  const TopInstance inst = read_top_instance(kData + "p4.4.e.txt");
  EXPECT_EQ(inst.name, "p4.4.e");
  EXPECT_EQ(inst.vehicles, 4);
  EXPECT_DOUBLE_EQ(inst.tmax, 22.5);
  ASSERT_EQ(inst.points.size(), 100u);
  EXPECT_DOUBLE_EQ(inst.points.front().x, 18.19);
  EXPECT_DOUBLE_EQ(inst.points.back().y, 18.26);
  EXPECT_EQ(inst.points.front().score, 0);
}

TEST(Top, ReadsBothBksFormats) {
  const auto csv = read_top_bks(kData + "bks.csv");
  const auto txt = read_top_bks(kData + "chaoResults.txt");
  ASSERT_EQ(csv.size(), 3u);
  EXPECT_EQ(csv, txt);
  EXPECT_DOUBLE_EQ(csv.at("p4.4.e"), 183);
  EXPECT_DOUBLE_EQ(csv.at("p5.3.k"), 495);
}

TEST(Top, BadFilesNameTheProblem) {
  const std::string dir = test::temp_dir("top_bad");
  {
    std::ofstream f(dir + "/p9.1.a.txt");
    f << "n 3\nm 1\ntmax 5\n0 0 0\n1 x 3\n2 2 0\n";
  }
  try {
    read_top_instance(dir + "/p9.1.a.txt");
    FAIL() << "expected an error";
  } catch (const Error& e) {
    EXPECT_EQ(e.code(), ExitCode::Data);
    EXPECT_NE(std::string(e.what()).find("line 5"), std::string::npos) << e.what();
  }
  {
    std::ofstream f(dir + "/p9.1.b.txt");
    f << "n 4\nm 1\ntmax 5\n0 0 0\n2 2 0\n";
  }
  EXPECT_THROW(read_top_instance(dir + "/p9.1.b.txt"), Error);
  try {
    read_top_instance(dir + "/missing.txt");
    FAIL();
  } catch (const Error& e) {
    EXPECT_EQ(e.code(), ExitCode::Input);
  }
}

// Best-known score equal to the sum of every point reachable at all: the solver must
// collect all of them.
TEST(Top, SolvesReachableBoundInstancesToTheirBound) {
  for (const char* name : {"p2.2.j", "p4.4.e"}) {
    const TopInstance inst = read_top_instance(kData + name + ".txt");
    double reachable = 0;
    const auto& s = inst.points.front();
    const auto& e = inst.points.back();
    for (size_t i = 1; i + 1 < inst.points.size(); ++i) {
      const auto& q = inst.points[i];
      if (std::hypot(q.x - s.x, q.y - s.y) + std::hypot(e.x - q.x, e.y - q.y) <= inst.tmax) reachable += q.score;
    }
    OrienteeringOptions o;
    o.time_limit_s = 5;  // stops as soon as the bound is reached
    const TopResult r = solve_top(inst, o);
    check_solution(inst, r);
    EXPECT_DOUBLE_EQ(r.score, reachable) << name;
    EXPECT_DOUBLE_EQ(r.score, read_top_bks(kData + "bks.csv").at(name)) << name;
  }
}

TEST(Top, FixedIterationsAreReproducibleAndFeasible) {
  const TopInstance inst = read_top_instance(kData + "p5.3.k.txt");
  OrienteeringOptions o;
  o.time_limit_s = 0;
  o.max_iterations = 300;
  o.seed = 3;
  const TopResult a = solve_top(inst, o);
  const TopResult b = solve_top(inst, o);
  EXPECT_EQ(a.routes, b.routes);
  check_solution(inst, a);
  EXPECT_GE(a.score, 0.95 * 495);
}

// Found by tests/fuzz/FuzzTopInstance: a name ending in '/' gave an empty key.
TEST(Top, BksRefusesEmptyNames) {
  const std::string dir = test::temp_dir("top_bks_bad");
  {
    std::ofstream f(dir + "/bks.txt");
    f << "p4.4.e 183\n6.30/ 7.9\n";
  }
  try {
    read_top_bks(dir + "/bks.txt");
    FAIL() << "expected an error";
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("line 2: empty instance name"), std::string::npos) << e.what();
  }
}

// Found by tests/fuzz/FuzzTopInstance: 'm 50800' asked for a 10^10-entry distance matrix.
TEST(Top, RefusesHugeFleetsAndPointCounts) {
  const std::string dir = test::temp_dir("top_huge");
  for (const std::string header : {"n 3\nm 50800\ntmax 5\n", "n 900000\nm 1\ntmax 5\n"}) {
    {
      std::ofstream f(dir + "/p9.1.a.txt");
      f << header << "0 0 0\n1 1 3\n2 2 0\n";
    }
    try {
      read_top_instance(dir + "/p9.1.a.txt");
      FAIL() << "expected an error for " << header;
    } catch (const Error& e) {
      EXPECT_NE(std::string(e.what()).find("line "), std::string::npos) << e.what();
    }
  }
}
