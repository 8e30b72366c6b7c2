// The global lattice, shard windows (geo/GridPlacement.hpp) and the overview choice
// (geo/Overview.hpp) on synthetic /vsimem/ rasters with known geotransforms.
#include <gtest/gtest.h>

#include <cmath>

#include "core/Error.hpp"
#include "geo/Gdal.hpp"
#include "geo/GridPlacement.hpp"
#include "geo/Overview.hpp"
#include "geo/Raster.hpp"
#include "support/SyntheticRaster.hpp"

using namespace heatcover;
using namespace heatcover::geo;

namespace {
CellGrid grid_10x8() {
  CellGrid g;
  g.origin_x = 1000;
  g.origin_y = 5000;
  g.cell_size_m = 40;
  g.cols = 10;
  g.rows = 8;
  return g;
}
}  // namespace

TEST(GridPlacement, SrcwinIsClippedToTheGrid) {
  GridPlacement p;
  p.srcwin = std::array<long long, 4>{8, 6, 5, 5};
  const GridWindow w = window_of(grid_10x8(), p, "x.tif");
  EXPECT_EQ(w.col_off, 8);
  EXPECT_EQ(w.row_off, 6);
  EXPECT_EQ(w.cols, 2);
  EXPECT_EQ(w.rows, 2);
  const CellGrid s = sub_grid(grid_10x8(), w);
  EXPECT_DOUBLE_EQ(s.origin_x, 1000 + 8 * 40);
  EXPECT_DOUBLE_EQ(s.origin_y, 5000 - 6 * 40);
  p.srcwin = std::array<long long, 4>{10, 0, 5, 5};
  EXPECT_THROW(window_of(grid_10x8(), p, "x.tif"), Error);
}

TEST(GridPlacement, AdjacentProjwinsShareNoCell) {
  // Two boxes meeting at x = 1200 (a cell edge) and at x = 1190 (inside a cell): each cell
  // goes to exactly one of them, by its centre.
  for (double seam : {1200.0, 1190.0, 1219.999}) {
    GridPlacement a, b;
    a.projwin = std::array<double, 4>{1000, 5000, seam, 4680};
    b.projwin = std::array<double, 4>{seam, 5000, 1400, 4680};
    const GridWindow wa = window_of(grid_10x8(), a, ""), wb = window_of(grid_10x8(), b, "");
    EXPECT_EQ(wa.col_off + wa.cols, wb.col_off) << seam;
    EXPECT_EQ(wa.col_off, 0);
    EXPECT_EQ(wb.col_off + wb.cols, 10);
    EXPECT_EQ(wa.rows, 8);
  }
  GridPlacement bad;
  bad.projwin = std::array<double, 4>{1200, 5000, 1100, 4680};
  EXPECT_THROW(window_of(grid_10x8(), bad, ""), Error);
}

TEST(GridPlacement, HaloIsClippedToTheFullGrid) {
  const GridWindow g = grow_window(grid_10x8(), GridWindow{0, 3, 4, 2}, 2);
  EXPECT_EQ(g.col_off, 0);
  EXPECT_EQ(g.cols, 6);
  EXPECT_EQ(g.row_off, 1);
  EXPECT_EQ(g.rows, 6);
}

TEST(GridPlacement, LatticeOriginSnapsTheImageGrid) {
  init_gdal();
  test::SyntheticRaster r;
  r.path = "/vsimem/lattice.tif";
  r.width = r.height = 100;
  r.gt = {500013, 5, 0, 4000007, 0, -5};  // 500 m x 500 m, corner off the 40 m lattice
  const std::string path = test::write_raster(r);
  GridOptions o;
  o.placement.grid_crs = "EPSG:32633";
  const RasterInfo i = describe_raster(path, o);
  EXPECT_DOUBLE_EQ(i.grid.origin_x, 500000);   // 12500 cells of 40 m from x = 0
  EXPECT_DOUBLE_EQ(i.grid.origin_y, 4000040);  // the lattice line at or above the top
  EXPECT_EQ(i.grid.cols, 13);                  // 500000 .. 500520 covers 500013 .. 500513
  EXPECT_EQ(i.grid.rows, 14);                  // 4000040 .. 3999480 covers 4000007 .. 3999507
  o.placement.origin = XY{10, 20};
  const RasterInfo j = describe_raster(path, o);
  EXPECT_DOUBLE_EQ(std::fmod(j.grid.origin_x - 10, 40), 0);
  EXPECT_DOUBLE_EQ(std::fmod(j.grid.origin_y - 20, 40), 0);
  test::remove_raster(path);
}

TEST(Overview, CoarsestLevelWithEnoughSamplesPerCell) {
  init_gdal();
  test::SyntheticRaster r;
  r.path = "/vsimem/ovr.tif";
  r.width = r.height = 160;
  r.gt = {500000, 0.25, 0, 4000000, 0, -0.25};  // 0.25 m: 160 px per 40 m cell
  const std::string path = test::write_raster(r);
  {
    DatasetPtr ds(GDALDataset::Open(path.c_str(), GDAL_OF_RASTER | GDAL_OF_UPDATE));
    ASSERT_TRUE(ds);
    const int levels[] = {2, 4, 8, 16};
    ASSERT_EQ(ds->BuildOverviews("AVERAGE", 4, levels, 0, nullptr, nullptr, nullptr), CE_None);
  }
  DatasetPtr ds(GDALDataset::Open(path.c_str(), GDAL_OF_RASTER | GDAL_OF_READONLY));
  PixelSampling s;
  s.native_x = s.native_y = 160;
  for (const auto& [ppc, level] : {std::pair<int, int>{128, -1}, {80, 0}, {40, 1}, {32, 1}, {20, 2}, {10, 3}, {4, 3}}) {
    s.ppc = ppc;
    const OverviewChoice c = choose_overview(*ds, s);
    EXPECT_EQ(c.level, level) << ppc;
    EXPECT_EQ(c.count, 4);
    if (level >= 0) {
      EXPECT_GE(s.native_x / c.factor_x, ppc);
    }
  }
  s.ppc = 32;
  EXPECT_EQ(overview_open_options(choose_overview(*ds, s)), std::vector<std::string>{"OVERVIEW_LEVEL=1 only"});
  s.ppc = 128;
  EXPECT_EQ(overview_open_options(choose_overview(*ds, s)), std::vector<std::string>{"OVERVIEW_LEVEL=NONE"});
  ds.reset();
  test::remove_raster(path);
}
