// Bad shard and grid options (docs/large-imagery.md, "Sharded runs") given to info, tile, classify and run:
// exit 2 (3 or 4 for a --grid-from file that is unreadable or not a grid), one ERROR line
// naming the problem, and nothing written.
#include <gtest/gtest.h>

#include "RobustnessSupport.hpp"
#include "support/HaitiFixture.hpp"

using namespace heatcover::test;

namespace {

std::vector<std::string> command_with(const std::string& command, const std::vector<std::string>& extra) {
  std::vector<std::string> a;
  if (command == "info") a = {"info", sample_image()};
  if (command == "tile") a = {"tile", sample_image(), "-o", "cells.gpkg"};
  if (command == "classify") a = {"classify", sample_image(), "--model", haiti().model, "-o", "heat.tif"};
  if (command == "run") a = {"run", sample_image(), "--model", haiti().model, "--start-cell", "1,1", "--endurance", "2km", "-o", "out"};
  a.insert(a.end(), extra.begin(), extra.end());
  return a;
}

}  // namespace

class BadShard : public ::testing::TestWithParam<std::string> {
 protected:
  void SetUp() override { dir_ = temp_dir("bad-shard-" + GetParam()); }
  ::testing::AssertionResult refuses(const std::vector<std::string>& extra, int code,
                                     const std::vector<std::string>& words) {
    return refused_without_trace(dir_, command_with(GetParam(), extra), code, words);
  }
  std::string dir_;
};

namespace {

TEST_P(BadShard, SrcwinOutsideTheGrid) {
  EXPECT_TRUE(refuses({"--srcwin", "100", "0", "5", "5"}, 2, {"--srcwin 100 0 5 5", "outside the grid", "65 columns"}));
  EXPECT_TRUE(refuses({"--srcwin", "0", "51", "5", "5"}, 2, {"outside the grid"}));
}

TEST_P(BadShard, SrcwinWithoutSize) {
  EXPECT_TRUE(refuses({"--srcwin", "0", "0", "0", "5"}, 2, {"--srcwin", "positive"}));
  EXPECT_TRUE(refuses({"--srcwin=0,0,5,-3"}, 2, {"--srcwin", "positive"}));
  EXPECT_TRUE(refuses({"--srcwin", "0", "0", "5"}, 2, {"--srcwin", "4 values"}));
  EXPECT_TRUE(refuses({"--srcwin", "0", "0", "5.5", "5"}, 2, {"--srcwin", "whole number"}));
}

TEST_P(BadShard, ProjwinUpsideDown) {
  EXPECT_TRUE(refuses({"--projwin", "794000", "2050000", "793000", "2049000"}, 2, {"--projwin", "ULX", "less than LRX"}));
  EXPECT_TRUE(refuses({"--projwin", "793000", "2049000", "794000", "2050000"}, 2, {"--projwin", "ULY", "greater"}));
  // Inside one cell, between two centres: no cell.
  EXPECT_TRUE(refuses({"--projwin", "793000", "2050380", "793001", "2050379"}, 2, {"--projwin", "no cell"}));
  EXPECT_TRUE(refuses({"--projwin", "0", "100", "50", "0"}, 2, {"--projwin", "outside the grid"}));
}

TEST_P(BadShard, GridOriginNeedsGridCrs) {
  EXPECT_TRUE(refuses({"--grid-origin", "0,0"}, 2, {"--grid-origin", "--grid-crs"}));
  EXPECT_TRUE(refuses({"--grid-origin", "0;0", "--grid-crs", "EPSG:32618"}, 2, {"--grid-origin", "X,Y"}));
}

TEST_P(BadShard, ConflictingOptions) {
  EXPECT_TRUE(refuses({"--srcwin", "0", "0", "5", "5", "--projwin", "793000", "2050000", "794000", "2049000"}, 2,
                      {"--srcwin", "--projwin", "not both"}));
  EXPECT_TRUE(refuses({"--grid-crs", "EPSG:32618", "-t_srs", "EPSG:32618"}, 2, {"--grid-crs", "-t_srs"}));
  EXPECT_TRUE(refuses({"--grid-from", sample_image(), "--cell-size", "50m"}, 2, {"--grid-from", "--cell-size"}));
}

TEST_P(BadShard, GridFromThatIsNotAGrid) {
  // Not a raster at all; a raster with 5 x 10 m pixels; one without a CRS.
  const std::string base = temp_dir("bad-shard-refs-" + GetParam());
  write_text(base + "/notes.tif", "not a raster\n");
  RasterSpec tall;
  tall.geotransform = {792988, 5, 0, 2050382, 0, -10};
  make_raster(base + "/tall.tif", tall);
  RasterSpec nocrs;
  nocrs.srs = "";
  make_raster(base + "/nocrs.tif", nocrs);
  EXPECT_TRUE(refuses({"--grid-from", base + "/notes.tif"}, 3, {"notes.tif", "not a raster"}));
  EXPECT_TRUE(refuses({"--grid-from", base + "/tall.tif"}, 4, {"tall.tif", "not a cell grid", "square"}));
  EXPECT_TRUE(refuses({"--grid-from", base + "/nocrs.tif"}, 4, {"nocrs.tif", "not a cell grid", "CRS"}));
}

INSTANTIATE_TEST_SUITE_P(Commands, BadShard, ::testing::Values("tile", "classify"));

// info and run parse the same options (pipeline/GridCli.cpp): one case of each kind.
TEST(BadShardInfoRun, RefusedAsByTile) {
  for (const std::string command : {"info", "run"}) {
    const std::string dir = temp_dir("bad-shard-" + command);
    EXPECT_TRUE(refused_without_trace(dir, command_with(command, {"--srcwin", "100", "0", "5", "5"}), 2,
                                      {"--srcwin 100 0 5 5", "outside the grid"}));
    EXPECT_TRUE(refused_without_trace(dir, command_with(command, {"--grid-origin", "0,0"}), 2, {"--grid-crs"}));
    EXPECT_TRUE(refused_without_trace(dir, command_with(command, {"--projwin", "794000", "2050000", "793000", "2049000"}),
                                      2, {"less than LRX"}));
  }
}

TEST(BadShardClassify, CellsBringTheirOwnGrid) {
  const std::string cells = temp_dir("bad-shard-cells-grid") + "/cells.gpkg";
  ASSERT_TRUE(succeeds({"tile", sample_image(), "-q", "-o", cells}));
  const std::string dir = temp_dir("bad-shard-cells");
  EXPECT_TRUE(refused_without_trace(dir, {"classify", sample_image(), "--model", haiti().model, "--cells",
                                          cells, "--srcwin", "0", "0", "5", "5", "-o", "heat.tif"},
                                    2, {"--cells", "--srcwin"}));
}

}  // namespace
