#include "geo/HeatRaster.hpp"

#include <gtest/gtest.h>

#include <cmath>

#include "core/Error.hpp"
#include "core/Version.hpp"
#include "geo/Gdal.hpp"
#include "support/Grids.hpp"
#include "support/TestSupport.hpp"

using namespace heatcover;
using namespace heatcover::geo;

namespace {
HeatRaster small_heat() {
  HeatRaster h = test::heat_on_grid(test::utm_grid(3, 4, 780000, 2050000),
                                    {1.0f, 0.8f, 0.6f, 0.4f, 0.2f, kHeatNoData, 0.6f, 0.6f, 1.0f, 1.0f, 0.2f, 0.4f});
  h.class_index = {0, 1, 2, 4, 5, kClassNoData, 2, 3, 0, 0, 5, 4};
  h.class_names = {"building", "road", "bare", "grass", "tree", "water"};
  return h;
}
}  // namespace

TEST(HeatRaster, WriteThenReadGivesTheSameGridHeatAndClasses) {
  const std::string dir = test::temp_dir("heat");
  const HeatRaster h = small_heat();
  write_heat_raster(h, dir + "/heat.tif", {});
  const HeatRaster back = read_heat_raster(dir + "/heat.tif");
  EXPECT_EQ(back.grid.rows, 3);
  EXPECT_EQ(back.grid.cols, 4);
  EXPECT_DOUBLE_EQ(back.grid.origin_x, 780000);
  EXPECT_DOUBLE_EQ(back.grid.origin_y, 2050000);
  EXPECT_DOUBLE_EQ(back.grid.cell_size_m, 40);
  EXPECT_EQ(back.heat, h.heat);
  EXPECT_EQ(back.class_index, h.class_index);
  EXPECT_EQ(back.class_names, h.class_names);
  // gdalinfo (what QGIS uses underneath) reads it and sees the no-data value.
  auto info = test::run_shell("gdalinfo " + test::shell_quote(dir + "/heat.tif"));
  EXPECT_EQ(info.exit_code, 0);
  EXPECT_NE(info.out.find("NoData Value=-1"), std::string::npos) << info.out;
  EXPECT_NE(info.out.find("UTM zone 18N"), std::string::npos);
  EXPECT_NE(info.out.find("Categories:"), std::string::npos) << info.out;
  EXPECT_NE(info.out.find("building"), std::string::npos);
  // The TIFF's Software tag names the heatcover that wrote it.
  EXPECT_NE(info.out.find("TIFFTAG_SOFTWARE=heatcover " + version_string() + "\n"), std::string::npos) << info.out;
}

TEST(HeatRaster, StreamsThroughAPipe) {
  const std::string dir = test::temp_dir("heat");
  write_heat_raster(small_heat(), dir + "/heat.tif", {});
  // gdal_translate to a streamable GeoTIFF on stdout, read back by heatcover's reader
  // through /vsistdin/ is exercised by the CLI pipe tests; here: the stdout path itself.
  auto r = test::run_shell("cat " + test::shell_quote(dir + "/heat.tif") +
                           " | gdalinfo /vsistdin/ >/dev/null && echo ok");
  EXPECT_NE(r.out.find("ok"), std::string::npos) << r.err;
}

TEST(HeatRaster, RefusesValuesOutsideZeroOne) {
  const std::string dir = test::temp_dir("heat");
  HeatRaster h = small_heat();
  h.heat[0] = 1.5f;
  write_heat_raster(h, dir + "/bad.tif", {});
  try {
    read_heat_raster(dir + "/bad.tif");
    FAIL();
  } catch (const Error& e) {
    EXPECT_EQ(e.code(), ExitCode::Data);
    EXPECT_NE(std::string(e.what()).find("outside [0, 1]"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("bad.tif"), std::string::npos);
  }
}

TEST(HeatRaster, RefusesGeographicAndNonSquarePixels) {
  init_gdal();
  const std::string dir = test::temp_dir("heat");
  auto make = [&](const std::string& name, int epsg, double px, double py) {
    GDALDriver* drv = GetGDALDriverManager()->GetDriverByName("GTiff");
    DatasetPtr ds(drv->Create((dir + "/" + name).c_str(), 4, 3, 1, GDT_Float32, nullptr));
    double gt[6] = {500000, px, 0, 4000000, 0, -py};
    ds->SetGeoTransform(gt);
    OGRSpatialReference s;
    s.importFromEPSG(epsg);
    ds->SetSpatialRef(&s);
    std::vector<float> v(12, 0.5f);
    EXPECT_EQ(ds->GetRasterBand(1)->RasterIO(GF_Write, 0, 0, 4, 3, v.data(), 4, 3, GDT_Float32, 0, 0, nullptr),
              CE_None);
    return dir + "/" + name;
  };
  EXPECT_THROW(read_heat_raster(make("geo.tif", 4326, 0.001, 0.001)), Error);
  EXPECT_THROW(read_heat_raster(make("rect.tif", 32618, 40, 30)), Error);
  EXPECT_NO_THROW(read_heat_raster(make("ok.tif", 32618, 40, 40)));
}

TEST(HeatRaster, ExistingOutputIsKeptWithoutOverwrite) {
  const std::string dir = test::temp_dir("heat");
  write_heat_raster(small_heat(), dir + "/heat.tif", {});
  const std::string before = test::read_file(dir + "/heat.tif");
  EXPECT_THROW(write_heat_raster(small_heat(), dir + "/heat.tif", {}), Error);
  EXPECT_EQ(test::read_file(dir + "/heat.tif"), before);
  HeatWriteOptions o;
  o.overwrite = true;
  EXPECT_NO_THROW(write_heat_raster(small_heat(), dir + "/heat.tif", o));
  // heat.tif and its category side file, no temporaries.
  EXPECT_EQ(test::list_dir(dir), (std::vector<std::string>{"heat.tif", "heat.tif.aux.xml"}));
}
