#include "geo/Raster.hpp"

#include <gtest/gtest.h>

#include <cmath>

#include "core/Error.hpp"
#include "core/ErrorContext.hpp"
#include "geo/Gdal.hpp"
#include "support/SyntheticRaster.hpp"

using namespace heatcover;
using namespace heatcover::geo;
using heatcover::test::SyntheticRaster;
using heatcover::test::write_raster;
using heatcover::test::remove_raster;

namespace {

SyntheticRaster utm(const std::string& name, int w, int h, double px) {
  SyntheticRaster r;
  r.path = "/vsimem/raster_test_" + name + ".tif";
  r.width = w;
  r.height = h;
  r.gt = {500000, px, 0, 4000000, 0, -px};
  r.srs = "EPSG:32633";
  return r;
}

void expect_error(const std::string& path, ExitCode code, const std::string& fragment,
                  GridOptions opt = {}) {
  try {
    describe_raster(path, opt);
    FAIL() << "accepted " << path;
  } catch (const Error& e) {
    EXPECT_EQ(e.code(), code) << e.what();
    EXPECT_NE(std::string(e.what()).find(fragment), std::string::npos) << e.what();
    if (code != ExitCode::Usage) {
      EXPECT_NE(std::string(e.what()).find(path), std::string::npos) << e.what();
    }
  }
}

}  // namespace

TEST(Raster, ExactGridInImageCrs) {
  const std::string p = write_raster(utm("exact", 100, 50, 4.0));
  const RasterInfo info = describe_raster(p, {});
  EXPECT_EQ(info.width, 100);
  EXPECT_EQ(info.height, 50);
  EXPECT_EQ(info.data_type, "Byte");
  EXPECT_TRUE(info.crs_is_metric);
  EXPECT_FALSE(info.warped);
  EXPECT_EQ(info.grid_crs_id, "EPSG:32633");
  EXPECT_EQ(info.grid.cols, 10);  // 400 m / 40 m
  EXPECT_EQ(info.grid.rows, 5);   // 200 m / 40 m
  EXPECT_DOUBLE_EQ(info.grid.origin_x, 500000);
  EXPECT_DOUBLE_EQ(info.grid.origin_y, 4000000);
  EXPECT_EQ(info.pixels_per_cell, 10);
  const XY c = info.grid.center(4, 9);
  EXPECT_DOUBLE_EQ(c.x, 500000 + 9.5 * 40);
  EXPECT_DOUBLE_EQ(c.y, 4000000 - 4.5 * 40);
  // 4 m pixels of a UTM CRS at 15 deg E, 36 deg N: ground size = 4 m / 0.9996.
  EXPECT_NEAR(info.pixel_size_x_m, 4.0 / 0.9996, 0.01);
  EXPECT_NEAR(info.center_lon, 15.0, 0.01);
  EXPECT_NEAR(info.center_lat, 36.14, 0.01);
  remove_raster(p);
}

TEST(Raster, PartialEdgeCellsAreKept) {
  const std::string p = write_raster(utm("partial", 105, 52, 4.0));  // 420 x 208 m
  const RasterInfo info = describe_raster(p, {});
  EXPECT_EQ(info.grid.cols, 11);
  EXPECT_EQ(info.grid.rows, 6);
  remove_raster(p);
}

TEST(Raster, CellSizeOption) {
  const std::string p = write_raster(utm("cellsize", 100, 50, 4.0));
  GridOptions o;
  o.cell_size_m = 100;
  const RasterInfo info = describe_raster(p, o);
  EXPECT_EQ(info.grid.cols, 4);  // 400 / 100
  EXPECT_EQ(info.grid.rows, 2);  // 200 / 100
  EXPECT_EQ(info.pixels_per_cell, 25);
  o.cell_size_m = 0;
  expect_error(p, ExitCode::Usage, "cell-size", o);
  o.cell_size_m = -40;
  expect_error(p, ExitCode::Usage, "cell-size", o);
  remove_raster(p);
}

TEST(Raster, DegreesGoToUtmWithFootprintBbox) {
  SyntheticRaster r;
  r.path = "/vsimem/raster_test_degrees.tif";
  r.width = 200;
  r.height = 400;
  r.gt = {20.5, 0.000025, 0, -34.0, 0, -0.000025};
  r.srs = "EPSG:4326";
  const std::string p = write_raster(r);
  const RasterInfo info = describe_raster(p, {});
  EXPECT_FALSE(info.crs_is_metric);
  EXPECT_TRUE(info.warped);
  EXPECT_EQ(info.grid_crs_id, "EPSG:32734");
  // The grid's top-left is the footprint bbox's top-left: min x and max y of the
  // transformed image corners (edges are nearly straight at this size).
  OGRSpatialReference ll = wgs84(), zone;
  zone.importFromEPSG(32734);
  zone.SetAxisMappingStrategy(OAMS_TRADITIONAL_GIS_ORDER);
  TransformPtr t = make_transform(ll, zone);
  double xs[4] = {20.5, 20.505, 20.5, 20.505}, ys[4] = {-34.0, -34.0, -34.01, -34.01};
  ASSERT_TRUE(t->Transform(4, xs, ys));
  const double minx = std::min({xs[0], xs[1], xs[2], xs[3]}), maxx = std::max({xs[0], xs[1], xs[2], xs[3]});
  const double miny = std::min({ys[0], ys[1], ys[2], ys[3]}), maxy = std::max({ys[0], ys[1], ys[2], ys[3]});
  EXPECT_NEAR(info.grid.origin_x, minx, 0.01);
  EXPECT_NEAR(info.grid.origin_y, maxy, 0.01);
  EXPECT_EQ(info.grid.cols, static_cast<int>(std::ceil((maxx - minx) / 40 - 1e-6)));
  EXPECT_EQ(info.grid.rows, static_cast<int>(std::ceil((maxy - miny) / 40 - 1e-6)));
  // 0.000025 deg at 34 S: about 2.31 m east-west, 2.77 m north-south.
  EXPECT_NEAR(info.pixel_size_x_m, 2.306, 0.01);
  EXPECT_NEAR(info.pixel_size_y_m, 2.772, 0.01);
  remove_raster(p);
}

TEST(Raster, WorldMercatorFarFromEquatorGoesToUtm) {
  SyntheticRaster r;
  r.path = "/vsimem/raster_test_mercator.tif";
  r.width = 100;
  r.height = 100;
  r.gt = {13467532, 2, 0, 1632020, 0, -2};  // Manila
  r.srs = "EPSG:3395";
  const std::string p = write_raster(r);
  const RasterInfo info = describe_raster(p, {});
  EXPECT_FALSE(info.crs_is_metric);
  EXPECT_NEAR(info.scale_error, 0.033, 0.002);
  EXPECT_TRUE(info.warped);
  EXPECT_EQ(info.grid_crs_id, "EPSG:32651");
  // 200 map metres are 200 / 1.033 = 193.6 ground metres: 5 cells, not 5 map-metre cells
  // that would be 3.3% too small.
  EXPECT_EQ(info.grid.cols, 5);
  EXPECT_NEAR(info.pixel_size_x_m, 2 / 1.0331, 0.005);
  remove_raster(p);
}

TEST(Raster, TargetSrs) {
  const std::string p = write_raster(utm("tsrs", 100, 50, 4.0));
  GridOptions o;
  o.target_srs = "EPSG:32634";
  const RasterInfo info = describe_raster(p, o);
  EXPECT_EQ(info.grid_crs_id, "EPSG:32634");
  EXPECT_TRUE(info.warped);
  o.target_srs = "EPSG:32633";
  EXPECT_FALSE(describe_raster(p, o).warped);
  remove_raster(p);
}

TEST(Raster, RotatedGeotransformRejected) {
  SyntheticRaster r = utm("rotated", 20, 20, 4.0);
  r.gt = {500000, 4, 0.5, 4000000, 0.5, -4};
  expect_error(write_raster(r), ExitCode::Data, "rotated geotransform");
}

TEST(Raster, SouthUpGeotransformRejected) {
  SyntheticRaster r = utm("southup", 20, 20, 4.0);
  r.gt = {500000, 4, 0, 3990000, 0, 4};
  expect_error(write_raster(r), ExitCode::Data, "south-up");
}

TEST(Raster, NoGeoreferencingRejected) {
  SyntheticRaster r = utm("nogt", 20, 20, 4.0);
  r.set_geotransform = false;
  r.srs = "";
  expect_error(write_raster(r), ExitCode::Data, "no georeferencing");
}

TEST(Raster, NoCrsRejected) {
  SyntheticRaster r = utm("nocrs", 20, 20, 4.0);
  r.srs = "";
  expect_error(write_raster(r), ExitCode::Data, "no CRS");
}

TEST(Raster, MissingAndNonRasterFiles) {
  expect_error("/nonexistent/dir/a.tif", ExitCode::Input, "no such file");
  const std::string txt = "/vsimem/raster_test_not_a_raster.tif";
  VSILFILE* f = VSIFOpenL(txt.c_str(), "wb");
  VSIFWriteL("hello\n", 1, 6, f);
  VSIFCloseL(f);
  expect_error(txt, ExitCode::Input, "not a raster");
  VSIUnlink(txt.c_str());
}

TEST(Raster, BandRolesFromTagsAndCounts) {
  SyntheticRaster r = utm("rgba", 20, 20, 4.0);
  r.bands = 4;
  r.creation_options = {"PHOTOMETRIC=RGB", "ALPHA=YES"};
  RasterInfo info = describe_raster(write_raster(r), {});
  EXPECT_EQ(info.roles.red, 0);
  EXPECT_EQ(info.roles.green, 1);
  EXPECT_EQ(info.roles.blue, 2);
  EXPECT_EQ(info.roles.nir, -1);
  EXPECT_EQ(info.roles.alpha, 3);
  EXPECT_NE(info.mask_kind.find("alpha"), std::string::npos);

  r = utm("untagged4", 20, 20, 4.0);
  r.bands = 4;
  r.creation_options = {"PHOTOMETRIC=MINISBLACK", "ALPHA=UNSPECIFIED"};
  info = describe_raster(write_raster(r), {});
  EXPECT_EQ(info.roles.red, 0);
  EXPECT_EQ(info.roles.nir, 3);
  EXPECT_EQ(info.roles.alpha, -1);
  EXPECT_NE(info.band_roles_reason.find("R,G,B,NIR"), std::string::npos);

  r = utm("untagged3", 20, 20, 4.0);
  r.bands = 3;
  info = describe_raster(write_raster(r), {});
  EXPECT_EQ(info.roles.blue, 2);
  EXPECT_EQ(info.roles.nir, -1);
  EXPECT_EQ(info.roles.gray, -1);

  r = utm("gray", 20, 20, 4.0);
  r.type = GDT_UInt16;
  r.has_nodata = true;
  info = describe_raster(write_raster(r), {});
  EXPECT_EQ(info.data_type, "UInt16");
  EXPECT_EQ(info.roles.gray, 0);
  EXPECT_EQ(info.roles.red, -1);
  EXPECT_TRUE(info.has_nodata);
  EXPECT_NE(info.mask_kind.find("no-data"), std::string::npos);
}

// describe_raster names "tile" for a caller that opened no stage (its default), and the
// caller's stage otherwise (info, classify describe rasters too).
TEST(Raster, ErrorsNameTileUnlessTheCallerOpenedAStage) {
  const std::string missing = "/vsimem/raster_test_no_such.tif";
  auto stage_of = [&] {
    try {
      describe_raster(missing, GridOptions{});
    } catch (const Error& e) {
      return e.stage();
    }
    return std::string("(accepted)");
  };
  EXPECT_EQ(stage_of(), "tile");
  const ScopedStage scope("info");
  EXPECT_EQ(stage_of(), "info");
}
