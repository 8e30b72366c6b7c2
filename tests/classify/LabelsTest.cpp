#include "classify/Labels.hpp"

#include <gtest/gtest.h>

#include <cpl_string.h>

#include "core/Error.hpp"
#include "geo/Gdal.hpp"
#include "support/TestSupport.hpp"
#include "support/Vectors.hpp"

using namespace heatcover;
using namespace heatcover::classify;

namespace {

constexpr double kX0 = 500000, kY0 = 5000000, kS = 40;

geo::CellGrid utm_grid() {
  geo::init_gdal();
  OGRSpatialReference s;
  s.importFromEPSG(32633);
  char* wkt = nullptr;
  s.exportToWkt(&wkt);
  geo::CellGrid g;
  g.crs_wkt = wkt;
  CPLFree(wkt);
  g.origin_x = kX0;
  g.origin_y = kY0;
  g.cell_size_m = kS;
  g.rows = 5;
  g.cols = 5;
  return g;
}

struct Label {
  std::string cls;
  std::string wkt;  // in UTM 33N
};

std::string rect(double x0, double y0, double x1, double y1) { return test::rectangle_wkt(x0, y0, x1, y1); }
// Cell-relative coordinates (col, row in cell units from the grid's top-left).
double X(double col) { return kX0 + col * kS; }
double Y(double row) { return kY0 - row * kS; }

// Writes labels with OGR in a format/CRS of choice; GeoJSON output is RFC 7946 (WGS84).
std::string write_labels(const std::string& path, const std::string& driver, int epsg,
                         const std::vector<Label>& labels, const std::string& field = "class") {
  test::VectorLayerSpec spec;
  spec.driver = driver;
  spec.layer = "labels";
  spec.srs = test::epsg(epsg);
  spec.geometry_srs = test::epsg(32633);
  spec.fields = {{field, OFTString}};
  std::vector<test::VectorFeature> features;
  for (const Label& l : labels) features.push_back({l.wkt, {{field, l.cls}}});
  test::write_vector(path, spec, features);
  return path;
}

std::vector<Label> standard_labels() {
  return {
      {"building", rect(X(1), Y(1), X(1.6), Y(2))},        // covers 60% of cell (1,1)
      {"road", rect(X(2), Y(2), X(2.4), Y(3))},            // covers 40% of cell (2,2): ignored
      {"building", rect(X(-0.5), Y(3.05), X(2.95), Y(3.95))},  // cells (3,0)..(3,2), 87-90% each
      {"water", CPLSPrintf("POINT (%.3f %.3f)", X(4.5), Y(0.5))},
      {"tree", CPLSPrintf("POINT (%.3f %.3f)", X(1.2), Y(3.5))},  // disagrees with (3,1)
      {"tree", rect(X(10), Y(10), X(11), Y(11))},                 // outside the grid
  };
}

int at(const CellLabels& l, int r, int c) { return l.cell_class[size_t(r) * 5 + c]; }

}  // namespace

class LabelsInAnyCrs : public ::testing::TestWithParam<std::pair<std::string, int>> {};

TEST_P(LabelsInAnyCrs, PolygonsCoveringHalfAndPointsLabelCells) {
  const auto [driver, epsg] = GetParam();
  const std::string ext = driver == "GeoJSON" ? ".geojson" : ".gpkg";
  const std::string path =
      write_labels(test::temp_dir("labels") + "/l" + std::to_string(epsg) + ext, driver, epsg, standard_labels());
  const HeatProfile fire = load_profile("fire");
  const CellLabels l = read_labels(path, utm_grid(), fire, LabelOptions{});
  const int building = fire.index_of("building"), water = fire.index_of("water");
  EXPECT_EQ(at(l, 1, 1), building);
  EXPECT_EQ(at(l, 2, 2), -1);      // 40% cover is not enough
  EXPECT_EQ(at(l, 3, 0), building);
  EXPECT_EQ(at(l, 3, 2), building);
  EXPECT_EQ(at(l, 3, 1), -1);      // building polygon and tree point disagree
  EXPECT_EQ(at(l, 0, 4), water);   // point label
  EXPECT_EQ(at(l, 1, 2), -1);      // the 60% polygon does not spill over
  EXPECT_EQ(l.labelled_cells(), 4);
  EXPECT_EQ(l.conflicting_cells, 1);
  EXPECT_EQ(l.features, 6);
  EXPECT_EQ(l.features_outside, 1);
  // The polygon of each cell (feature number in reading order); points and lines: -1.
  ASSERT_EQ(l.cell_area.size(), l.cell_class.size());
  EXPECT_EQ(l.cell_area[size_t(1) * 5 + 1], 0);
  EXPECT_EQ(l.cell_area[size_t(3) * 5 + 0], 2);
  EXPECT_EQ(l.cell_area[size_t(3) * 5 + 2], 2);
  EXPECT_EQ(l.cell_area[size_t(3) * 5 + 1], -1);  // dropped (conflict)
  EXPECT_EQ(l.cell_area[size_t(0) * 5 + 4], -1);  // the water point
  EXPECT_EQ(l.cell_area[size_t(2) * 5 + 2], -1);  // unlabelled
}

// Same labels stored in WGS84 GeoJSON, Web Mercator and UTM zone 32 (a neighbouring zone).
INSTANTIATE_TEST_SUITE_P(Crs, LabelsInAnyCrs,
                         ::testing::Values(std::make_pair(std::string("GeoJSON"), 4326),
                                           std::make_pair(std::string("GPKG"), 3857),
                                           std::make_pair(std::string("GPKG"), 32632),
                                           std::make_pair(std::string("GPKG"), 32633)));

TEST(Labels, MissingClassFieldListsTheFields) {
  const std::string path = write_labels(test::temp_dir("labels-field") + "/l.gpkg", "GPKG", 32633,
                                        {{"building", rect(X(0), Y(0), X(1), Y(1))}}, "kind");
  try {
    read_labels(path, utm_grid(), load_profile("fire"), LabelOptions{});
    FAIL() << "no error";
  } catch (const Error& e) {
    EXPECT_EQ(e.code(), ExitCode::Data);
    const std::string w = e.what();
    EXPECT_NE(w.find("field 'class' not found"), std::string::npos) << w;
    EXPECT_NE(w.find("kind"), std::string::npos) << w;
  }
  LabelOptions o;
  o.class_field = "kind";
  EXPECT_EQ(read_labels(path, utm_grid(), load_profile("fire"), o).labelled_cells(), 1);
}

TEST(Labels, UnknownClassesListTheKnownOnes) {
  const std::string path = write_labels(test::temp_dir("labels-unknown") + "/l.gpkg", "GPKG", 32633,
                                        {{"house", rect(X(0), Y(0), X(1), Y(1))},
                                         {"lava", rect(X(1), Y(0), X(2), Y(1))},
                                         {"tree", rect(X(2), Y(0), X(3), Y(1))}});
  try {
    read_labels(path, utm_grid(), load_profile("fire"), LabelOptions{});
    FAIL() << "no error";
  } catch (const Error& e) {
    EXPECT_EQ(e.code(), ExitCode::Data);
    const std::string w = e.what();
    EXPECT_NE(w.find("'house', 'lava'"), std::string::npos) << w;
    EXPECT_NE(w.find("building, road, bare, grass, tree, water"), std::string::npos) << w;
  }
}

TEST(Labels, AllOutsideTheGridIsAnError) {
  const std::string path = write_labels(test::temp_dir("labels-out") + "/l.geojson", "GeoJSON", 4326,
                                        {{"tree", rect(X(20), Y(20), X(21), Y(21))},
                                         {"tree", CPLSPrintf("POINT (%.3f %.3f)", X(-3), Y(2))}});
  try {
    read_labels(path, utm_grid(), load_profile("fire"), LabelOptions{});
    FAIL() << "no error";
  } catch (const Error& e) {
    EXPECT_EQ(e.code(), ExitCode::Data);
    EXPECT_NE(std::string(e.what()).find("no label falls inside"), std::string::npos) << e.what();
  }
}

TEST(Labels, LinesLabelTheCellsTheyCross) {
  // A road drawn as a line along row 2 from column 0.5 to 3.5, and a diagonal one; in WGS84.
  const std::string path = write_labels(test::temp_dir("labels-lines") + "/l.geojson", "GeoJSON", 4326,
                                        {{"road", CPLSPrintf("LINESTRING (%.3f %.3f, %.3f %.3f)", X(0.5), Y(2.5), X(3.5), Y(2.5))},
                                         {"water", CPLSPrintf("MULTILINESTRING ((%.3f %.3f, %.3f %.3f))", X(4.5), Y(0.2),
                                                              X(4.5), Y(0.8))}});
  const CellLabels l = read_labels(path, utm_grid(), load_profile("fire"), LabelOptions{});
  const int road = load_profile("fire").index_of("road"), water = load_profile("fire").index_of("water");
  for (int c = 0; c < 4; ++c) EXPECT_EQ(l.cell_class[size_t(2 * 5 + c)], road) << c;
  EXPECT_EQ(l.cell_class[size_t(2 * 5 + 4)], -1);
  EXPECT_EQ(l.cell_class[size_t(0 * 5 + 4)], water);
  EXPECT_EQ(l.labelled_cells(), 5);
}
