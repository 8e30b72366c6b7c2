#include "geo/Tiler.hpp"

#include <gtest/gtest.h>

#include <cmath>

#include "core/Error.hpp"
#include "core/ErrorContext.hpp"
#include "geo/Gdal.hpp"
#include "support/SyntheticRaster.hpp"
#include "support/TestSupport.hpp"

using namespace heatcover;
using namespace heatcover::geo;
using heatcover::test::SyntheticRaster;
using heatcover::test::write_raster;

namespace {
std::string utm_raster(const std::string& name) {
  SyntheticRaster r;
  r.path = "/vsimem/tiler_test_" + name + ".tif";
  r.width = 105;  // 420 m -> 11 cols, the last half inside
  r.height = 52;  // 208 m -> 6 rows
  r.bands = 2;
  r.gt = {500000, 4, 0, 4000000, 0, -4};
  r.srs = "EPSG:32633";
  r.value = [](int b, int x, int) { return b == 0 ? x : 9.0; };
  return write_raster(r);
}
}  // namespace

TEST(Tiler, GeoPackageInGridCrs) {
  const std::string dir = test::temp_dir("tiler");
  TileOptions o;
  o.image = utm_raster("gpkg");
  o.output = dir + "/cells.gpkg";
  const TileResult r = tile_image(o);
  EXPECT_EQ(r.cells, 66);
  EXPECT_EQ(r.cells_with_data, 66);
  EXPECT_EQ(r.driver, "GPKG");

  DatasetPtr ds = open_vector(o.output);
  OGRLayer* layer = ds->GetLayer(0);
  ASSERT_NE(layer, nullptr);
  EXPECT_EQ(layer->GetFeatureCount(), 66);
  const OGRSpatialReference* srs = layer->GetSpatialRef();
  ASSERT_NE(srs, nullptr);
  EXPECT_STREQ(srs->GetAuthorityCode(nullptr), "32633");
  OGRFeatureDefn* defn = layer->GetLayerDefn();
  for (const char* f : {"row", "col", "center_x", "center_y", "lon", "lat", "valid_fraction",
                        "b1_mean", "b1_std", "b2_mean", "b2_std"})
    EXPECT_GE(defn->GetFieldIndex(f), 0) << f;
  int seen = 0;
  for (auto& f : *layer) {
    const int row = f->GetFieldAsInteger("row"), col = f->GetFieldAsInteger("col");
    EXPECT_DOUBLE_EQ(f->GetFieldAsDouble("center_x"), 500000 + (col + 0.5) * 40);
    EXPECT_DOUBLE_EQ(f->GetFieldAsDouble("center_y"), 4000000 - (row + 0.5) * 40);
    const double vf = f->GetFieldAsDouble("valid_fraction");
    const double expect_vf = (col == 10 ? 0.5 : 1.0) * (row == 5 ? 0.2 : 1.0);
    EXPECT_DOUBLE_EQ(vf, expect_vf) << row << "," << col;
    // Band 1 is the pixel column: mean over cell col c = 10 c + 4.5 (or 102 on the edge).
    EXPECT_DOUBLE_EQ(f->GetFieldAsDouble("b1_mean"), col == 10 ? 102.0 : 10 * col + 4.5);
    EXPECT_DOUBLE_EQ(f->GetFieldAsDouble("b2_mean"), 9.0);
    EXPECT_DOUBLE_EQ(f->GetFieldAsDouble("b2_std"), 0.0);
    OGRGeometry* g = f->GetGeometryRef();
    ASSERT_NE(g, nullptr);
    EXPECT_DOUBLE_EQ(g->toPolygon()->get_Area(), 1600.0);
    ++seen;
  }
  EXPECT_EQ(seen, 66);
}

TEST(Tiler, GeoJsonIsWgs84AndLonLatMatchTheCentre) {
  const std::string dir = test::temp_dir("tiler");
  TileOptions o;
  o.image = utm_raster("geojson");
  o.output = dir + "/cells.geojson";
  tile_image(o);
  const std::string text = test::read_file(o.output);
  EXPECT_EQ(text.find("\"crs\""), std::string::npos);
  DatasetPtr ds = open_vector(o.output);
  OGRLayer* layer = ds->GetLayer(0);
  EXPECT_EQ(layer->GetFeatureCount(), 66);
  OGRSpatialReference utm;
  utm.importFromEPSG(32633);
  utm.SetAxisMappingStrategy(OAMS_TRADITIONAL_GIS_ORDER);
  OGRSpatialReference ll = wgs84();
  TransformPtr t = make_transform(utm, ll);
  for (auto& f : *layer) {
    double x = f->GetFieldAsDouble("center_x"), y = f->GetFieldAsDouble("center_y");
    ASSERT_TRUE(t->Transform(1, &x, &y));
    EXPECT_NEAR(f->GetFieldAsDouble("lon"), x, 1e-9);
    EXPECT_NEAR(f->GetFieldAsDouble("lat"), y, 1e-9);
    OGREnvelope env;
    f->GetGeometryRef()->getEnvelope(&env);
    EXPECT_GT(env.MinX, 14.9);  // lon/lat, not UTM metres
    EXPECT_LT(env.MaxY, 36.2);
    EXPECT_TRUE(env.MinX < x && x < env.MaxX && env.MinY < y && y < env.MaxY);
  }
}

TEST(Tiler, RefusesExistingOutputWithoutOverwrite) {
  const std::string dir = test::temp_dir("tiler");
  TileOptions o;
  o.image = utm_raster("exists");
  o.output = dir + "/cells.geojson";
  {
    FILE* f = std::fopen(o.output.c_str(), "w");
    std::fputs("precious", f);
    std::fclose(f);
  }
  try {
    tile_image(o);
    FAIL() << "overwrote without --overwrite";
  } catch (const Error& e) {
    EXPECT_EQ(e.code(), ExitCode::Output);
  }
  EXPECT_EQ(test::read_file(o.output), "precious");
  EXPECT_EQ(test::list_dir(dir).size(), 1u);
  o.overwrite = true;
  EXPECT_EQ(tile_image(o).cells, 66);
  EXPECT_NE(test::read_file(o.output), "precious");
}

TEST(Tiler, UnknownExtensionIsAUsageError) {
  const std::string dir = test::temp_dir("tiler");
  TileOptions o;
  o.image = utm_raster("ext");
  o.output = dir + "/cells.xyz";
  try {
    tile_image(o);
    FAIL();
  } catch (const Error& e) {
    EXPECT_EQ(e.code(), ExitCode::Usage);
  }
  EXPECT_TRUE(test::list_dir(dir).empty());
  o.format = "FlatGeobuf";
  EXPECT_EQ(tile_image(o).driver, "FlatGeobuf");
}

TEST(Tiler, CancelledByProgressLeavesNoFile) {
  const std::string dir = test::temp_dir("tiler");
  TileOptions o;
  o.image = utm_raster("cancel");
  o.output = dir + "/cells.gpkg";
  int calls = 0;
  try {
    tile_image(o, [&](double, const std::string&) { return ++calls < 3; });
    FAIL();
  } catch (const Error& e) {
    EXPECT_EQ(e.code(), ExitCode::Interrupted);
  }
  EXPECT_TRUE(test::list_dir(dir).empty());
}

namespace {
using heatcover::test::usage_error;  // tests/support/TestSupport.hpp
}  // namespace

// The range checks are the library's: a caller of tile_image gets the command line's errors.
TEST(TilerValidate, RangesOfTheGridAndReadOptions) {
  using namespace heatcover;
  geo::TileOptions o;
  o.image = "/nonexistent.tif";
  o.output = "/nonexistent/cells.gpkg";
  const ScopedStage stage("tile");  // the errors name the open stage
  EXPECT_NO_THROW(geo::validate(o));
  o.grid.cell_size_m = 0;
  EXPECT_NE(usage_error([&] { geo::validate(o); }).find("tile: --cell-size must be positive"), std::string::npos);
  o.grid.cell_size_m = 40000;  // 40km for 40m
  EXPECT_NE(usage_error([&] { geo::validate(o); }).find("is more than 10 km"), std::string::npos);
  o.grid.cell_size_m = 10000;
  EXPECT_NO_THROW(geo::validate(o));
  o.read.max_pixels_per_cell = 129;
  EXPECT_NE(usage_error([&] { geo::validate(o); }).find("--max-pixels-per-cell must be from 1 to 128"), std::string::npos);
  o.read.max_pixels_per_cell = -1;
  EXPECT_NE(usage_error([&] { geo::validate(o); }).find("--max-pixels-per-cell"), std::string::npos);
  // tile_image checks before it opens anything: the usage error, not the missing image.
  EXPECT_NE(usage_error([&] { geo::tile_image(o); }).find("--max-pixels-per-cell"), std::string::npos);
  o.read.max_pixels_per_cell = 128;
  EXPECT_NO_THROW(geo::validate(o));
}
