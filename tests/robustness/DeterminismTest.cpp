// The same inputs, options and seed give byte-identical heat rasters and routes.
#include <gtest/gtest.h>

#include <filesystem>

#include "RobustnessSupport.hpp"
#include "support/HaitiFixture.hpp"

using namespace heatcover::test;

namespace {

// The second run is the CTest fixture's (support/HaitiFixture.hpp): the same command in
// another process, earlier, so one training here is compared with another.
TEST(Determinism, ClassifyGivesIdenticalHeatRaster) {
  const HaitiFixture& f = haiti();
  const std::string a = temp_dir("det-a");
  std::vector<std::string> args = {"classify", f.image, "--labels", f.labels};
  for (const auto& x : haiti_classify_outputs(a)) args.push_back(x);
  ASSERT_TRUE(succeeds(args));
  const std::string ha = read_file(a + "/heat.tif"), hb = read_file(f.heat);
  ASSERT_GT(ha.size(), 1000u);
  EXPECT_TRUE(ha == hb) << "heat.tif differs between two identical runs";
  EXPECT_EQ(read_file(a + "/classes.geojson"), read_file(f.classes));
  EXPECT_EQ(read_file(a + "/model.yml"), read_file(f.model));
  EXPECT_TRUE(read_file(a + "/probabilities.tif") == read_file(f.probabilities));
}

// A fold seed of the user's (--seed) gives one answer too (fewer labels: cheap to train twice).
TEST(Determinism, ClassifyWithAnotherFoldSeedIsIdenticalToo) {
  const HaitiFixture& f = haiti();
  const std::string a = temp_dir("det-seed");
  for (const char* n : {"1", "2"})
    ASSERT_TRUE(succeeds({"classify", "-q", f.image, "--labels", f.small_labels, "-o", a + "/h" + n + ".tif",
                          "--classes-out", a + "/c" + n + ".geojson", "--seed", "11"}));
  EXPECT_TRUE(read_file(a + "/h1.tif") == read_file(a + "/h2.tif"));
  EXPECT_EQ(read_file(a + "/c1.geojson"), read_file(a + "/c2.geojson"));
}

TEST(Determinism, PlanGivesIdenticalRoutesForEveryAlgorithm) {
  const std::string dir = temp_dir("det-plan");
  std::filesystem::copy_file(haiti().heat, dir + "/heat.tif");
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
