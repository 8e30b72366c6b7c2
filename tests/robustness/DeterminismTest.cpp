// The same inputs, options and seed give byte-identical heat rasters and routes.
#include <gtest/gtest.h>

#include "RobustnessSupport.hpp"

using namespace heatcover::test;

namespace {

TEST(Determinism, ClassifyGivesIdenticalHeatRaster) {
  const std::string a = temp_dir("det-a"), b = temp_dir("det-b");
  for (const auto& d : {a, b})
    ASSERT_TRUE(succeeds({"classify", "-q", sample_image(), "--labels", sample_labels(), "-o", d + "/heat.tif",
                          "--classes-out", d + "/classes.geojson", "--seed", "11"}));
  const std::string ha = read_file(a + "/heat.tif"), hb = read_file(b + "/heat.tif");
  ASSERT_GT(ha.size(), 1000u);
  EXPECT_TRUE(ha == hb) << "heat.tif differs between two identical runs";
  EXPECT_EQ(read_file(a + "/classes.geojson"), read_file(b + "/classes.geojson"));
}

TEST(Determinism, PlanGivesIdenticalRoutesForEveryAlgorithm) {
  const std::string dir = temp_dir("det-plan");
  ASSERT_TRUE(succeeds({"classify", "-q", sample_image(), "--labels", sample_labels(), "-o", dir + "/heat.tif"}));
  const RunResult algos = run_heatcover({"plan", "--help"});
  for (const std::string algo : {"zigzag", "greedy", "heuristic-greedy", "svrec"}) {
    std::string first;
    for (int run = 0; run < 2; ++run) {
      const std::string out = dir + "/" + algo + std::to_string(run) + ".geojson";
      ASSERT_TRUE(succeeds({"plan", "-q", dir + "/heat.tif", "-o", out, "--uavs", "6", "--endurance", "4km",
                            "--seed", "5", "--algorithm", algo}));
      const std::string text = read_file(out);
      ASSERT_NE(text.find("\"uav\""), std::string::npos);
      if (run == 0) first = text;
      else EXPECT_TRUE(first == text) << algo << ": routes differ between two identical runs";
    }
  }
  // A different seed gives different random starts (the seed is really used).
  ASSERT_TRUE(succeeds({"plan", "-q", dir + "/heat.tif", "-o", dir + "/other.geojson", "--uavs", "6", "--endurance",
                        "4km", "--seed", "6", "--algorithm", "svrec"}));
  EXPECT_NE(read_file(dir + "/other.geojson"), read_file(dir + "/svrec0.geojson"));
}

}  // namespace
