#include "classify/ClassMap.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cstdio>
#include <fstream>

#include "classify/Labels.hpp"
#include "core/Error.hpp"
#include "geo/Gdal.hpp"
#include "geo/Raster.hpp"
#include "support/TestSupport.hpp"

using namespace heatcover;
using namespace heatcover::classify;

namespace {

const char* kOsmMap =
    "field,value,class\n"
    "# OSM tags\n"
    "building,no,-\n"
    "building,*,building   # any building=...\n"
    "highway,footway,-\n"
    "highway,*,road\n"
    "natural,water,water\n"
    "landuse,\"forest\",tree\n";

std::string error_of(const std::string& text) {
  try {
    parse_class_map_csv(text, "map.csv");
  } catch (const Error& e) {
    EXPECT_EQ(e.code(), ExitCode::Data);
    return e.what();
  }
  return "";
}

std::string write_file(const std::string& path, const std::string& text) {
  std::ofstream(path, std::ios::binary) << text;
  return path;
}

}  // namespace

TEST(ClassMap, ParsesRulesInOrder) {
  const ClassMap m = parse_class_map_csv(kOsmMap, "map.csv");
  ASSERT_EQ(m.rules.size(), 6u);
  EXPECT_EQ(m.rules[0].field, "building");
  EXPECT_EQ(m.rules[0].value, "no");
  EXPECT_EQ(m.rules[0].cls, "-");
  EXPECT_EQ(m.rules[1].value, "*");
  EXPECT_EQ(m.rules[1].cls, "building");  // trailing comment removed
  EXPECT_EQ(m.rules[1].line, 4);
  EXPECT_EQ(m.rules[5].value, "forest");  // quotes removed
  EXPECT_EQ(m.rules[5].cls, "tree");
  EXPECT_NO_THROW(check_class_map(m, load_profile("fire")));
}

TEST(ClassMap, FirstMatchingRuleWins) {
  const ClassMap m = parse_class_map_csv(kOsmMap, "map.csv");
  auto cls = [&](const char* building, const char* highway) -> std::string {
    const ClassMapRule* r = m.match([&](size_t i) -> const char* {
      if (m.rules[i].field == "building") return building;
      if (m.rules[i].field == "highway") return highway;
      return nullptr;
    });
    return r ? r->cls : "none";
  };
  EXPECT_EQ(cls("yes", nullptr), "building");
  EXPECT_EQ(cls(" House ", "residential"), "building");  // building rules come first
  EXPECT_EQ(cls("no", "residential"), "-");              // building=no is ignored, not a road
  EXPECT_EQ(cls(nullptr, "residential"), "road");
  EXPECT_EQ(cls(nullptr, "FOOTWAY"), "-");                // values match case-insensitively
  EXPECT_EQ(cls("", "primary"), "road");                  // * needs a non-empty value
  EXPECT_EQ(cls("", ""), "none");
  EXPECT_EQ(cls(nullptr, nullptr), "none");
}

TEST(ClassMap, BadMapsNameTheLine) {
  EXPECT_NE(error_of("").find("empty class map"), std::string::npos);
  EXPECT_NE(error_of("field,value,class\n").find("no rules"), std::string::npos);
  EXPECT_NE(error_of("building,*,building\n").find("line 1: the class map must start with the header"),
            std::string::npos);
  EXPECT_NE(error_of("field,value,class\nbuilding,*\n").find("line 2: expected 'field,value,class'"),
            std::string::npos);
  EXPECT_NE(error_of("field,value,class\n\nbuilding,*,building,x\n").find("line 3:"), std::string::npos);
  EXPECT_NE(error_of("field,value,class\n,*,building\n").find("line 2: empty field"), std::string::npos);
  EXPECT_NE(error_of("field,value,class\nbuilding,,building\n").find("line 2: empty value"), std::string::npos);
  EXPECT_NE(error_of("field,value,class\nbuilding,*,\n").find("line 2: empty class"), std::string::npos);
  EXPECT_NE(error_of("field,value,class\nbuilding,\"*,building\n").find("line 2: unterminated quote"),
            std::string::npos);
  EXPECT_NE(error_of("field,value,class\nhighway,*,road\nHighway,*,bare\n").find("line 3: the rule"),
            std::string::npos);
  EXPECT_NE(error_of(std::string("field,value,class\nbuil\0ding,*,road\n", 35)).find("line 2: binary"),
            std::string::npos);
  const std::string e = error_of("field,value,class\nbuilding,*\n");
  EXPECT_EQ(e.find('\n'), std::string::npos);
  EXPECT_EQ(e.rfind("classify: map.csv: ", 0), 0u) << e;
}

TEST(ClassMap, UnknownClassNamesTheLineAndTheKnownClasses) {
  const ClassMap m = parse_class_map_csv("field,value,class\nhighway,*,road\nnatural,water,lake\n", "map.csv");
  try {
    check_class_map(m, load_profile("fire"));
    FAIL() << "no error";
  } catch (const Error& e) {
    EXPECT_EQ(e.code(), ExitCode::Data);
    const std::string w = e.what();
    EXPECT_NE(w.find("map.csv: line 3: unknown class 'lake'"), std::string::npos) << w;
    EXPECT_NE(w.find("water"), std::string::npos) << w;
  }
}

TEST(ClassMap, LoadRefusesMissingAndBinaryFiles) {
  const std::string dir = test::temp_dir("class-map-load");
  try {
    load_class_map(dir + "/missing.csv");
    FAIL() << "no error";
  } catch (const Error& e) {
    EXPECT_EQ(e.code(), ExitCode::Input);
  }
  const std::string bin = write_file(dir + "/bin.csv", std::string("field,value,class\n\0\1\2", 21));
  try {
    load_class_map(bin);
    FAIL() << "no error";
  } catch (const Error& e) {
    EXPECT_EQ(e.code(), ExitCode::Data);
    EXPECT_NE(std::string(e.what()).find("binary"), std::string::npos);
  }
}

// OSM-style layer (tags as attributes, no class field) in UTM 33N over a 5 x 5 grid of 40 m cells.
TEST(ClassMap, OsmTagsBecomeLabels) {
  geo::init_gdal();
  OGRSpatialReference s;
  s.importFromEPSG(32633);
  char* wkt = nullptr;
  s.exportToWkt(&wkt);
  geo::CellGrid g;
  g.crs_wkt = wkt;
  CPLFree(wkt);
  g.origin_x = 500000;
  g.origin_y = 5000000;
  g.cell_size_m = 40;
  g.rows = g.cols = 5;
  const std::string dir = test::temp_dir("class-map-osm");
  const std::string labels = write_file(dir + "/osm.geojson", R"({"type":"FeatureCollection",
 "crs":{"type":"name","properties":{"name":"urn:ogc:def:crs:EPSG::32633"}},
 "features":[
  {"type":"Feature","properties":{"building":"yes","highway":null},
   "geometry":{"type":"Polygon","coordinates":[[[500000,5000000],[500040,5000000],[500040,4999960],[500000,4999960],[500000,5000000]]]}},
  {"type":"Feature","properties":{"building":null,"highway":"residential"},
   "geometry":{"type":"LineString","coordinates":[[500020,4999900],[500180,4999900]]}},
  {"type":"Feature","properties":{"building":null,"highway":"footway"},
   "geometry":{"type":"LineString","coordinates":[[500020,4999820],[500180,4999820]]}},
  {"type":"Feature","properties":{"building":"no","highway":null},
   "geometry":{"type":"Point","coordinates":[500180,4999980]}},
  {"type":"Feature","properties":{"building":null,"highway":null},
   "geometry":{"type":"Point","coordinates":[500100,4999980]}}
 ]})");
  const std::string map = write_file(dir + "/osm.csv", kOsmMap);
  const HeatProfile fire = load_profile("fire");
  LabelOptions o;
  o.class_map = map;
  const CellLabels l = read_labels(labels, g, fire, o);
  auto at = [&](int r, int c) { return l.cell_class[size_t(r) * 5 + c]; };
  EXPECT_EQ(at(0, 0), fire.index_of("building"));
  for (int c = 0; c < 5; ++c) EXPECT_EQ(at(2, c), fire.index_of("road")) << c;  // the residential way
  EXPECT_EQ(l.labelled_cells(), 6);       // the footway, building=no and the untagged point label nothing
  EXPECT_EQ(l.features_without_class, 3);

  // A map none of whose fields is in the layer is refused, naming the fields.
  const std::string other = write_file(dir + "/other.csv", "field,value,class\nfclass,*,road\n");
  o.class_map = other;
  try {
    read_labels(labels, g, fire, o);
    FAIL() << "no error";
  } catch (const Error& e) {
    EXPECT_EQ(e.code(), ExitCode::Data);
    const std::string w = e.what();
    EXPECT_NE(w.find("none of the class map's fields (fclass)"), std::string::npos) << w;
    EXPECT_NE(w.find("building"), std::string::npos) << w;
  }
}

// The OSM roads and buildings clipped to the Swellendam scene (copies in tests/data):
// highway=* ways label the cells they cross as road, building=* polygons label building.
TEST(ClassMap, SwellendamOsmRoadsAndBuildings) {
  const std::string dir = std::string(HEATCOVER_TEST_DATA) + "/imagery/swellendam_aerial_qgis";
  const std::string image = dir + "/3420B_2010_328_RGB_LATLNG.tif";
  ASSERT_TRUE(std::ifstream(image).good()) << "no " << image;
  geo::init_gdal();
  const geo::RasterInfo info = geo::describe_raster(image, geo::GridOptions{});
  const std::string map = write_file(test::temp_dir("class-map-swellendam") + "/osm.csv", kOsmMap);
  const HeatProfile fire = load_profile("fire");
  LabelOptions o;
  o.class_map = map;
  const CellLabels roads = read_labels(dir + "/roads_clip_3420B.geojson", info.grid, fire, o);
  const CellLabels buildings = read_labels(dir + "/buildings_clip_3420B.geojson", info.grid, fire, o);
  const int road = fire.index_of("road"), building = fire.index_of("building");
  const auto count = [](const CellLabels& l, int cls) {
    return std::count(l.cell_class.begin(), l.cell_class.end(), cls);
  };
  EXPECT_EQ(roads.features_without_class, 0);  // every way has a highway tag
  EXPECT_GT(count(roads, road), 200);
  EXPECT_EQ(count(roads, road), roads.labelled_cells());
  // Footprints are mostly far smaller than half a 40 m cell (min_cover), so few cells.
  EXPECT_EQ(buildings.features_without_class, 0);
  EXPECT_EQ(buildings.features, 20);
  EXPECT_GE(count(buildings, building), 1);
  EXPECT_EQ(count(buildings, building), buildings.labelled_cells());
  std::printf("swellendam: %d road cells, %d building cells of %d\n", roads.labelled_cells(),
              buildings.labelled_cells(), info.grid.rows * info.grid.cols);
}
