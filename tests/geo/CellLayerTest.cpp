#include "geo/CellLayer.hpp"

#include <gtest/gtest.h>

#include "core/Error.hpp"
#include "geo/Gdal.hpp"
#include "support/Grids.hpp"
#include "support/TestSupport.hpp"

using namespace heatcover;
using namespace heatcover::geo;

namespace {
CellGrid utm_grid() {
  init_gdal();
  return test::utm_grid(2, 3, 793000, 2050000);
}
}  // namespace

TEST(CellLayer, ExtraFieldsOfEveryTypeAndNulls) {
  const std::string dir = test::temp_dir("celllayer");
  CellLayerOptions o;
  o.path = dir + "/classes.gpkg";
  o.layer_name = "classes";
  CellLayerWriter w(o, utm_grid(),
                    {{"class", CellFieldDef::Type::String},
                     {"class_index", CellFieldDef::Type::Integer},
                     {"heat", CellFieldDef::Type::Real}});
  EXPECT_FALSE(test::file_exists(o.path));  // nothing at the target before commit
  w.write_cell(0, 0, {std::string("rubble"), 3LL, 0.9});
  w.write_cell(1, 2, {std::monostate{}, std::monostate{}, std::monostate{}});
  w.commit();
  EXPECT_EQ(w.cells_written(), 2);
  DatasetPtr ds = open_vector(o.path);
  OGRLayer* layer = ds->GetLayerByName("classes");
  ASSERT_NE(layer, nullptr);
  FeaturePtr a(layer->GetNextFeature()), b(layer->GetNextFeature());
  ASSERT_TRUE(a && b);
  EXPECT_STREQ(a->GetFieldAsString("class"), "rubble");
  EXPECT_EQ(a->GetFieldAsInteger64("class_index"), 3);
  EXPECT_DOUBLE_EQ(a->GetFieldAsDouble("heat"), 0.9);
  EXPECT_DOUBLE_EQ(a->GetFieldAsDouble("center_x"), 793020);
  EXPECT_TRUE(b->IsFieldNull(b->GetFieldIndex("class")));
  EXPECT_TRUE(b->IsFieldNull(b->GetFieldIndex("heat")));
  EXPECT_EQ(b->GetFieldAsInteger("row"), 1);
  EXPECT_EQ(b->GetFieldAsInteger("col"), 2);
  EXPECT_DOUBLE_EQ(b->GetFieldAsDouble("center_y"), 2050000 - 60);
}

TEST(CellLayer, DriverFromExtensionOrFormat) {
  EXPECT_EQ(cell_layer_driver("a.gpkg", ""), "GPKG");
  EXPECT_EQ(cell_layer_driver("a.GeoJSON", ""), "GeoJSON");
  EXPECT_EQ(cell_layer_driver("-", ""), "GeoJSON");
  EXPECT_EQ(cell_layer_driver("a.dat", "fgb"), "FlatGeobuf");
  EXPECT_EQ(cell_layer_driver("a.dat", "GPKG"), "GPKG");
  EXPECT_THROW(cell_layer_driver("a.dat", ""), Error);
  EXPECT_THROW(cell_layer_driver("a.dat", "GTiff"), Error);  // raster only
  EXPECT_THROW(cell_layer_driver("-", "GPKG"), Error);
}

TEST(CellLayer, UncommittedWriterLeavesNothing) {
  const std::string dir = test::temp_dir("celllayer");
  {
    CellLayerOptions o;
    o.path = dir + "/cells.geojson";
    CellLayerWriter w(o, utm_grid(), {});
    w.write_cell(0, 0, {});
  }
  EXPECT_TRUE(test::list_dir(dir).empty());
}
