// plan: bad options and bad heat rasters.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <limits>

#include "RobustnessSupport.hpp"

namespace fs = std::filesystem;
using namespace heatcover::test;

namespace {

class BadPlan : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = temp_dir("bad-plan");
    make_good_heat(dir_ + "/heat.tif");
  }
  ::testing::AssertionResult refuses(std::vector<std::string> extra, int code, const std::vector<std::string>& words,
                                     const std::string& heat = "heat.tif") {
    std::vector<std::string> args = {"plan", heat, "-o", "routes.geojson"};
    args.insert(args.end(), extra.begin(), extra.end());
    return refused_without_trace(dir_, args, code, words);
  }
  std::string dir_;
};

TEST_F(BadPlan, EnduranceZeroNegativeMissing) {
  EXPECT_TRUE(refuses({"--endurance=0"}, 2, {"--endurance"}));
  EXPECT_TRUE(refuses({"--endurance=-5km"}, 2, {"--endurance"}));
  EXPECT_TRUE(refuses({"--endurance=-10min"}, 2, {"--endurance"}));
  EXPECT_TRUE(refuses({}, 2, {"--endurance"}));
}

// --sorties / --turnaround: usage errors (exit 2), nothing written, on plan and run.
TEST_F(BadPlan, SortiesAndTurnaround) {
  EXPECT_TRUE(refuses({"--endurance", "2km", "--sorties", "0"}, 2, {"--sorties", "1 or more"}));
  EXPECT_TRUE(refuses({"--endurance", "2km", "--sorties=-1"}, 2, {"--sorties"}));
  EXPECT_TRUE(refuses({"--endurance", "2km", "--sorties", "two"}, 2, {"--sorties"}));
  EXPECT_TRUE(refuses({"--endurance", "2km", "--sorties", "3", "--turnaround=-5min"}, 2, {"--turnaround", "negative"}));
  EXPECT_TRUE(refuses({"--endurance", "2km", "--sorties", "3", "--turnaround", "5mni"}, 2, {"--turnaround"}));
  EXPECT_TRUE(refuses({"--endurance", "2km", "--sorties", "3", "--no-return"}, 2, {"--sorties", "--no-return"}));
  // --resume re-plans the sortie in flight; later sorties are planned with --covered.
  write_text(dir_ + "/positions.csv", "uav,lon,lat\n1,-72.33,18.54\n");
  EXPECT_TRUE(refuses({"--endurance", "2km", "--sorties", "2", "--resume", dir_ + "/positions.csv"}, 2,
                      {"--resume", "--covered", "--sorties"}));
  EXPECT_TRUE(refused_without_trace(dir_, {"run", sample_image(), "--labels", sample_labels(), "-o", "out",
                                           "--endurance", "2km", "--sorties", "0"},
                                    2, {"--sorties"}));
  EXPECT_TRUE(refused_without_trace(dir_, {"run", sample_image(), "--labels", sample_labels(), "-o", "out",
                                           "--endurance", "2km", "--sorties", "2", "--no-return"},
                                    2, {"--sorties", "--no-return"}));
}

TEST_F(BadPlan, UnitTypos) {
  EXPECT_TRUE(refuses({"--endurance", "10kmm"}, 2, {"--endurance", "kmm"}));
  EXPECT_TRUE(refuses({"--endurance", "10 k m"}, 2, {"--endurance"}));
  EXPECT_TRUE(refuses({"--endurance", "5km", "--speed", "15kph/"}, 2, {"--speed"}));
  EXPECT_TRUE(refuses({"--endurance", "5km", "--hover", "2ss"}, 2, {"--hover"}));
  EXPECT_TRUE(refuses({"--endurance", "1e999"}, 2, {"--endurance"}));
  EXPECT_TRUE(refuses({"--endurance", "nan"}, 2, {"--endurance"}));
}

TEST_F(BadPlan, SpeedZeroNegative) {
  EXPECT_TRUE(refuses({"--endurance", "5km", "--speed", "0"}, 2, {"--speed"}));
  EXPECT_TRUE(refuses({"--endurance", "5km", "--speed=-3"}, 2, {"--speed"}));
}

TEST_F(BadPlan, UavCountZeroNegativeHuge) {
  EXPECT_TRUE(refuses({"--endurance", "5km", "--uavs", "0"}, 2, {"--uavs"}));
  EXPECT_TRUE(refuses({"--endurance", "5km", "--uavs=-2"}, 2, {"--uavs"}));
  EXPECT_TRUE(refuses({"--endurance", "5km", "--uavs", "99999999999"}, 2, {"--uavs"}));
  EXPECT_TRUE(refuses({"--endurance", "5km", "--uavs", "three"}, 2, {"--uavs"}));
}

TEST_F(BadPlan, ThreadsZeroNegativeNotANumber) {
  EXPECT_TRUE(refuses({"--endurance", "5km", "--threads", "0"}, 2, {"--threads", "'0'"}));
  EXPECT_TRUE(refuses({"--endurance", "5km", "--threads=-2"}, 2, {"--threads"}));
  EXPECT_TRUE(refuses({"--endurance", "5km", "--threads", "abc"}, 2, {"--threads", "abc"}));
  EXPECT_TRUE(refuses({"--endurance", "5km", "--threads", "2.5"}, 2, {"--threads"}));
}

TEST_F(BadPlan, MoreUavsThanCells) {
  make_good_heat(dir_ + "/small.tif", 3, 3);
  EXPECT_TRUE(refuses({"--endurance", "5km", "--uavs", "10"}, 6, {"small.tif", "10 UAVs", "9 cells"}, "small.tif"));
}

TEST_F(BadPlan, EnduranceTooShortForOneStep) {
  EXPECT_TRUE(refuses({"--endurance", "30m"}, 6, {"heat.tif", "too short"}));
  EXPECT_TRUE(refuses({"--endurance", "2s", "--hover", "2s"}, 6, {"heat.tif", "too short"}));
}

TEST_F(BadPlan, LaunchOutsideGrid) {
  EXPECT_TRUE(refuses({"--endurance", "5km", "--launch", "2.35,48.85"}, 6, {"heat.tif", "outside"}));
  EXPECT_TRUE(refuses({"--endurance", "5km", "--launch", "200,10"}, 2, {"--launch"}));
  EXPECT_TRUE(refuses({"--endurance", "5km", "--start-cell", "100,100"}, 6, {"heat.tif", "outside"}));
  EXPECT_TRUE(refuses({"--endurance", "5km", "--start-cell", "-1,3"}, 2, {"--start-cell"}));
}

TEST_F(BadPlan, LaunchOnNoDataCell) {
  std::vector<float> h(400, 0.6f);
  h[0] = -1;  // top-left cell is no-data
  make_heat(dir_ + "/holes.tif", 20, 20, h);
  EXPECT_TRUE(refuses({"--endurance", "5km", "--start-cell", "0,0"}, 6, {"holes.tif", "no-data"}, "holes.tif"));
}

TEST_F(BadPlan, UnknownAlgorithmAndOrder) {
  EXPECT_TRUE(refuses({"--endurance", "5km", "--algorithm", "dijkstra"}, 2, {"dijkstra"}));
  EXPECT_TRUE(refuses({"--endurance", "5km", "--order", "random"}, 2, {"--order"}));
  EXPECT_TRUE(refuses({"--endurance", "5km", "--box", "4"}, 2, {"--box"}));
  EXPECT_TRUE(refuses({"--endurance", "5km", "--no-such-option"}, 2, {"no-such-option"}));
}

TEST_F(BadPlan, OutputFolderMissing) {
  EXPECT_TRUE(refused_without_trace(dir_, {"plan", "heat.tif", "-o", "nowhere/routes.geojson", "--endurance", "5km"}, 7,
                                    {"nowhere"}));
}

// --- heat rasters -------------------------------------------------------------------------

TEST_F(BadPlan, HeatOutsideZeroOne) {
  std::vector<float> h(400, 0.5f);
  h[17] = 3.5f;
  make_heat(dir_ + "/hot.tif", 20, 20, h);
  EXPECT_TRUE(refuses({"--endurance", "5km"}, 4, {"hot.tif", "[0"}, "hot.tif"));
  h[17] = -0.5f;
  make_heat(dir_ + "/cold.tif", 20, 20, h);
  EXPECT_TRUE(refuses({"--endurance", "5km"}, 4, {"cold.tif"}, "cold.tif"));
}

TEST_F(BadPlan, HeatNaN) {
  std::vector<float> h(400, 0.5f);
  h[5] = std::numeric_limits<float>::quiet_NaN();
  make_heat(dir_ + "/nan.tif", 20, 20, h);
  EXPECT_TRUE(refuses({"--endurance", "5km"}, 4, {"nan.tif", "NaN"}, "nan.tif"));
}

TEST_F(BadPlan, HeatAllNoData) {
  make_heat(dir_ + "/void.tif", 20, 20, std::vector<float>(400, -1.0f));
  EXPECT_TRUE(refuses({"--endurance", "5km"}, 4, {"void.tif", "no-data"}, "void.tif"));
}

TEST_F(BadPlan, HeatNonSquarePixel) {
  make_heat(dir_ + "/rect.tif", 20, 20, std::vector<float>(400, 0.5f), {792988, 40, 0, 2050382, 0, -30});
  EXPECT_TRUE(refuses({"--endurance", "5km"}, 4, {"rect.tif", "square"}, "rect.tif"));
}

TEST_F(BadPlan, HeatGeographicCrs) {
  make_heat(dir_ + "/deg.tif", 20, 20, std::vector<float>(400, 0.5f), {-72.22, 0.0004, 0, 18.52, 0, -0.0004}, "EPSG:4326");
  EXPECT_TRUE(refuses({"--endurance", "5km"}, 5, {"deg.tif"}, "deg.tif"));
}

TEST_F(BadPlan, HeatIsAnRgbImage) {
  EXPECT_TRUE(refused_without_trace(dir_, {"plan", sample_image(), "-o", "routes.geojson", "--endurance", "5km"}, 4,
                                    {"rgbn.tif"}));
}

TEST_F(BadPlan, HeatMissingTruncatedGarbage) {
  EXPECT_TRUE(refuses({"--endurance", "5km"}, 3, {"gone.tif", "no such file"}, "gone.tif"));
  write_text(dir_ + "/junk.tif", "II*\0garbage");
  EXPECT_TRUE(refuses({"--endurance", "5km"}, 3, {"junk.tif"}, "junk.tif"));
  make_good_heat(dir_ + "/big.tif", 300, 300);
  fs::resize_file(dir_ + "/big.tif", fs::file_size(dir_ + "/big.tif") / 2);
  EXPECT_TRUE(refuses({"--endurance", "5km"}, 3, {"big.tif"}, "big.tif"));
}

TEST_F(BadPlan, PreviousRoutesKeptOnFailureWithOverwrite) {
  write_text(dir_ + "/routes.geojson", "{\"previous\":true}\n");
  EXPECT_TRUE(refuses({"--overwrite", "--endurance", "5km", "--launch", "2.35,48.85"}, 6, {"outside"}));
  EXPECT_EQ(read_file(dir_ + "/routes.geojson"), "{\"previous\":true}\n");
}

}  // namespace
