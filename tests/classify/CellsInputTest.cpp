#include "classify/CellsInput.hpp"

#include <gtest/gtest.h>

#include "classify/ClassesLayer.hpp"
#include "core/Error.hpp"
#include "geo/Gdal.hpp"
#include "support/Grids.hpp"
#include "support/TestSupport.hpp"

using namespace heatcover;
using namespace heatcover::classify;

namespace {
geo::CellGrid utm_grid() {
  geo::init_gdal();
  return test::utm_grid(7, 9, 792988, 2050382);
}

std::string write_cells(const geo::CellGrid& g, const std::string& path) {
  CellClasses c;
  c.grid = g;
  c.class_names = {"tree"};
  const size_t n = size_t(g.rows) * g.cols;
  c.class_index.assign(n, 0);
  c.heat.assign(n, 0.4f);
  c.labelled.assign(n, 0);
  c.valid_fraction.assign(n, 1.0f);
  write_cell_classes(c, path, ClassesLayerOptions{});
  return path;
}
}  // namespace

class CellsInputFormats : public ::testing::TestWithParam<std::string> {};

TEST_P(CellsInputFormats, GridIsRebuiltExactly) {
  const geo::CellGrid g = utm_grid();
  const std::string path = write_cells(g, test::temp_dir("cells-in") + "/cells." + GetParam());
  // For WGS84 GeoJSON the grid CRS comes from the fallback (what heatcover picks for the image).
  const geo::CellGrid back = read_cell_grid(path, g);
  EXPECT_EQ(back.rows, g.rows);
  EXPECT_EQ(back.cols, g.cols);
  EXPECT_NEAR(back.origin_x, g.origin_x, 1e-3);
  EXPECT_NEAR(back.origin_y, g.origin_y, 1e-3);
  EXPECT_NEAR(back.cell_size_m, 40.0, 1e-3);
  OGRSpatialReference a, b;
  a.importFromWkt(g.crs_wkt.c_str());
  b.importFromWkt(back.crs_wkt.c_str());
  EXPECT_TRUE(a.IsSame(&b));
  // A grid from another image (shifted 10 m) is not snapped onto this one.
  geo::CellGrid other = g;
  other.origin_x += 10;
  EXPECT_NEAR(read_cell_grid(path, other).origin_x, g.origin_x, 0.05);
}

INSTANTIATE_TEST_SUITE_P(Formats, CellsInputFormats, ::testing::Values("gpkg", "geojson"));

TEST(CellsInput, LayerWithoutRowColIsRefused) {
  const std::string path = test::temp_dir("cells-bad") + "/x.geojson";
  test::run_shell("echo '{\"type\":\"FeatureCollection\",\"features\":[{\"type\":\"Feature\",\"properties\":{\"a\":1},"
                  "\"geometry\":{\"type\":\"Point\",\"coordinates\":[0,0]}}]}' > " + test::shell_quote(path));
  try {
    read_cell_grid(path, utm_grid());
    FAIL() << "no error";
  } catch (const Error& e) {
    EXPECT_EQ(e.code(), ExitCode::Data);
    EXPECT_NE(std::string(e.what()).find("no 'row' and 'col' fields"), std::string::npos) << e.what();
  }
}
