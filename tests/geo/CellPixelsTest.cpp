#include <gtest/gtest.h>

#include <cmath>

#include "core/Error.hpp"
#include "geo/CellStats.hpp"
#include "geo/Gdal.hpp"
#include "geo/GridCrs.hpp"
#include "geo/Raster.hpp"
#include "support/SyntheticRaster.hpp"

using namespace heatcover;
using namespace heatcover::geo;
using heatcover::test::SyntheticRaster;
using heatcover::test::write_raster;

namespace {
SyntheticRaster utm(const std::string& name, int w, int h, double px) {
  SyntheticRaster r;
  r.path = "/vsimem/cellpixels_test_" + name + ".tif";
  r.width = w;
  r.height = h;
  r.gt = {500000, px, 0, 4000000, 0, -px};
  r.srs = "EPSG:32633";
  return r;
}
}  // namespace

TEST(CellPixels, ExactWindowsCarryThePixels) {
  SyntheticRaster r = utm("exact", 100, 50, 4.0);
  r.bands = 2;
  r.value = [](int b, int x, int y) { return b == 0 ? x : y; };
  const std::string p = write_raster(r);
  const RasterInfo info = describe_raster(p, {});
  CellPixelReader reader(p, info.grid);
  ASSERT_EQ(reader.pixels_per_cell(), 10);
  ASSERT_EQ(reader.band_count(), 2);
  EXPECT_DOUBLE_EQ(reader.scale(), 1.0 / 255);
  for (int row = 0; row < info.grid.rows; ++row) {
    const CellRowPixels px = reader.read_row(row);
    ASSERT_EQ(px.cols, 10);
    ASSERT_EQ(px.bands, 2);
    for (int col = 0; col < px.cols; ++col)
      for (int y = 0; y < 10; y += 3)
        for (int x = 0; x < 10; x += 3) {
          EXPECT_EQ(px.value(0, col, y, x), col * 10 + x);
          EXPECT_EQ(px.value(1, col, y, x), row * 10 + y);
          EXPECT_TRUE(px.is_valid(col, y, x));
        }
    EXPECT_DOUBLE_EQ(cell_stats(px, 3).valid_fraction, 1.0);
    // Mean of x in cell 3: pixels 30..39 -> 34.5; std of 10 consecutive integers.
    EXPECT_DOUBLE_EQ(cell_stats(px, 3).mean[0], 34.5);
    EXPECT_NEAR(cell_stats(px, 3).stddev[0], std::sqrt(99.0 / 12), 1e-9);
  }
}

TEST(CellPixels, EdgeCellsHaveTheirValidFraction) {
  const std::string p = write_raster(utm("edges", 105, 52, 4.0));  // 420 x 208 m
  const RasterInfo info = describe_raster(p, {});
  ASSERT_EQ(info.grid.cols, 11);
  ASSERT_EQ(info.grid.rows, 6);
  CellPixelReader reader(p, info.grid);
  const CellRowPixels top = reader.read_row(0);
  EXPECT_DOUBLE_EQ(cell_stats(top, 0).valid_fraction, 1.0);
  EXPECT_DOUBLE_EQ(cell_stats(top, 10).valid_fraction, 0.5);   // 20 of 40 m
  const CellRowPixels bottom = reader.read_row(5);
  EXPECT_DOUBLE_EQ(cell_stats(bottom, 0).valid_fraction, 0.2);  // 8 of 40 m
  EXPECT_DOUBLE_EQ(cell_stats(bottom, 10).valid_fraction, 0.1);
  EXPECT_DOUBLE_EQ(cell_stats(bottom, 10).mean[0], 100.0);
}

TEST(CellPixels, ResamplesWhenPixelSizeDoesNotDivideCellSize) {
  SyntheticRaster r = utm("resample", 100, 40, 3.0);  // 300 x 120 m, 13.3 px per cell
  r.value = [](int, int x, int) { return x; };
  const std::string p = write_raster(r);
  const RasterInfo info = describe_raster(p, {});
  ASSERT_EQ(info.grid.cols, 8);  // 300 / 40 = 7.5
  ASSERT_EQ(info.grid.rows, 3);
  CellPixelReader reader(p, info.grid);
  EXPECT_EQ(reader.pixels_per_cell(), 13);
  const CellRowPixels px = reader.read_row(0);
  // Cell 2 covers x in [80, 120) m = pixels [26.67, 40): mean of the ramp about 33.
  EXPECT_NEAR(cell_stats(px, 2).mean[0], (26.67 + 40) / 2 - 0.5, 0.8);
  EXPECT_DOUBLE_EQ(cell_stats(px, 2).valid_fraction, 1.0);
  // Last column: 20 of 40 m inside, 6 or 7 of 13 samples per line.
  EXPECT_NEAR(cell_stats(px, 7).valid_fraction, 0.5, 1.0 / 13 + 1e-9);
}

TEST(CellPixels, NoDataMakesPixelsInvalid) {
  SyntheticRaster r = utm("nodata", 80, 40, 1.0);
  r.bands = 3;
  r.has_nodata = true;
  r.nodata = 0;
  // Left half of cell (0,0) is no-data in every band; elsewhere band 2 is 0 (a real
  // zero in one band only is not no-data).
  r.value = [](int b, int x, int) { return x < 20 ? 0.0 : (b == 1 ? 0.0 : 50.0); };
  const std::string p = write_raster(r);
  const RasterInfo info = describe_raster(p, {});
  CellPixelReader reader(p, info.grid);
  const CellRowPixels px = reader.read_row(0);
  EXPECT_DOUBLE_EQ(cell_stats(px, 0).valid_fraction, 0.5);
  EXPECT_DOUBLE_EQ(cell_stats(px, 0).mean[0], 50.0);
  EXPECT_DOUBLE_EQ(cell_stats(px, 1).valid_fraction, 1.0);
}

TEST(CellPixels, AlphaMakesPixelsInvalidAndIsNotAColourBand) {
  SyntheticRaster r = utm("alpha", 80, 40, 1.0);
  r.bands = 4;
  r.creation_options = {"PHOTOMETRIC=RGB", "ALPHA=YES"};
  r.value = [](int b, int, int y) { return b == 3 ? (y < 10 ? 0 : 255) : 7; };
  const std::string p = write_raster(r);
  const RasterInfo info = describe_raster(p, {});
  CellPixelReader reader(p, info.grid);
  EXPECT_EQ(reader.band_count(), 3);
  EXPECT_EQ(reader.roles().red, 0);
  EXPECT_EQ(reader.roles().alpha, -1);
  const CellStats s = cell_stats(reader.read_row(0), 1);
  EXPECT_DOUBLE_EQ(s.valid_fraction, 0.75);
  ASSERT_EQ(s.mean.size(), 3u);
  EXPECT_DOUBLE_EQ(s.mean[2], 7.0);
  EXPECT_DOUBLE_EQ(s.stddev[2], 0.0);
}

TEST(CellPixels, ScaleOfSixteenBitAndFloat) {
  SyntheticRaster r = utm("u16", 40, 40, 1.0);
  r.type = GDT_UInt16;
  r.value = [](int, int x, int) { return x * 100.0; };  // max 3900
  std::string p = write_raster(r);
  {
    CellPixelReader reader(p, describe_raster(p, {}).grid);
    EXPECT_NEAR(reader.scale(), 1.0 / 3900, 1e-12);
    EXPECT_EQ(reader.read_row(0).value(0, 0, 0, 39), 3900.0f);
  }
  r = utm("f32", 40, 40, 1.0);
  r.type = GDT_Float32;
  r.value = [](int, int x, int) { return x / 100.0; };
  p = write_raster(r);
  CellPixelReader reader(p, describe_raster(p, {}).grid);
  EXPECT_DOUBLE_EQ(reader.scale(), 1.0);
}

TEST(CellPixels, WarpedDegreesCoverTheFootprint) {
  SyntheticRaster r;
  r.path = "/vsimem/cellpixels_test_degrees.tif";
  r.width = 200;
  r.height = 400;
  r.bands = 3;
  r.gt = {20.5, 0.000025, 0, -34.0, 0, -0.000025};
  r.srs = "EPSG:4326";
  r.value = [](int, int, int) { return 120.0; };
  const std::string p = write_raster(r);
  const RasterInfo info = describe_raster(p, {});
  ASSERT_TRUE(info.warped);
  CellPixelReader reader(p, info.grid);
  double covered_m2 = 0;
  int full_cells = 0;
  for (int row = 0; row < info.grid.rows; ++row) {
    const CellRowPixels px = reader.read_row(row);
    for (int col = 0; col < px.cols; ++col) {
      const CellStats s = cell_stats(px, col);
      covered_m2 += s.valid_fraction * 1600;
      if (s.valid_count) {
        EXPECT_NEAR(s.mean[0], 120.0, 1e-3);
      }
      if (s.valid_fraction == 1.0) ++full_cells;
    }
  }
  // The footprint's true area (geodesic, WGS84) vs the valid area of the cells: the
  // cells are 40 ground metres (UTM scale factor ~0.9996-1.0004 here).
  const double lons[] = {20.5, 20.505, 20.505, 20.5};
  const double lats[] = {-34.0, -34.0, -34.01, -34.01};
  const double footprint = geodesic_area_m2(lons, lats, 4);
  EXPECT_NEAR(covered_m2 / footprint, 1.0, 0.02);
  EXPECT_GT(full_cells, 0);
}

TEST(CellPixels, RowOutsideGridIsAnError) {
  const std::string p = write_raster(utm("outside", 40, 40, 1.0));
  CellPixelReader reader(p, describe_raster(p, {}).grid);
  EXPECT_THROW(reader.read_row(1), Error);
  EXPECT_THROW(reader.read_row(-1), Error);
}

TEST(CellPixels, SrcNodataOverrideMarksUntaggedFill) {
  SyntheticRaster r = utm("srcnodata", 80, 40, 1.0);
  r.bands = 3;
  // Untagged black fill in the left 20 columns (as an image warped without no-data).
  r.value = [](int, int x, int) { return x < 20 ? 0.0 : 80.0; };
  const std::string p = write_raster(r);
  const RasterInfo plain = describe_raster(p, {});
  EXPECT_FALSE(plain.has_nodata);
  {
    CellPixelReader reader(p, plain.grid);
    EXPECT_DOUBLE_EQ(cell_stats(reader.read_row(0), 0).valid_fraction, 1.0);
  }
  PixelReadOptions read;
  read.src_nodata = 0.0;
  const RasterInfo info = describe_raster(p, {}, read);
  EXPECT_TRUE(info.has_nodata);
  EXPECT_NE(info.mask_kind.find("no-data value 0"), std::string::npos);
  CellPixelReader reader(p, info.grid, read);
  const CellRowPixels px = reader.read_row(0);
  EXPECT_DOUBLE_EQ(cell_stats(px, 0).valid_fraction, 0.5);
  EXPECT_DOUBLE_EQ(cell_stats(px, 0).mean[1], 80.0);
  EXPECT_DOUBLE_EQ(cell_stats(px, 1).valid_fraction, 1.0);
}

TEST(CellPixels, MaxPixelsPerCellAveragesFinePixels) {
  // 0.5 m pixels: 80 per 40 m cell side; a pixel checkerboard of 0 and 200 averages to 100
  // when read at 20 samples per side (4 x 4 pixels each), and the cell mean is the same.
  SyntheticRaster r = utm("fine", 160, 80, 0.5);
  r.value = [](int, int x, int y) { return ((x + y) % 2) ? 200 : 0; };
  const std::string p = write_raster(r);
  const RasterInfo info = describe_raster(p, {});
  ASSERT_EQ(info.grid.cols, 2);
  CellPixelReader full(p, info.grid);
  EXPECT_EQ(full.pixels_per_cell(), 80);
  PixelReadOptions capped;
  capped.max_pixels_per_cell = 20;
  CellPixelReader reader(p, info.grid, capped);
  ASSERT_EQ(reader.pixels_per_cell(), 20);
  const CellRowPixels px = reader.read_row(0);
  ASSERT_EQ(px.ppc, 20);
  for (int y = 0; y < 20; y += 3)
    for (int x = 0; x < 20; x += 3) EXPECT_NEAR(px.value(0, 1, y, x), 100.0, 1e-6);
  EXPECT_NEAR(cell_stats(px, 0).mean[0], cell_stats(full.read_row(0), 0).mean[0], 1e-6);
  EXPECT_DOUBLE_EQ(cell_stats(px, 0).valid_fraction, 1.0);
}
