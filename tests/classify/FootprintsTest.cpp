// The footprint-to-cell rule (classify/Footprints.hpp) on synthetic polygons in /vsimem/.
#include "classify/Footprints.hpp"

#include <gtest/gtest.h>

#include <cpl_string.h>

#include <fstream>

#include "classify/Labels.hpp"
#include "core/Error.hpp"
#include "geo/Gdal.hpp"
#include "support/TestSupport.hpp"
#include "support/Vectors.hpp"

using namespace heatcover;
using namespace heatcover::classify;

namespace {

constexpr double kX0 = 500000, kY0 = 5000000, kS = 40;

geo::CellGrid grid() {
  geo::init_gdal();
  OGRSpatialReference s = test::epsg(32633);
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

// A rectangle in cell units: columns c0..c1, rows r0..r1 from the grid's top-left.
std::string box(double c0, double r0, double c1, double r1) {
  return test::rectangle_wkt(kX0 + c0 * kS, kY0 - r1 * kS, kX0 + c1 * kS, kY0 - r0 * kS);
}

// Footprints with an xBD-like `subtype` field, written as GeoJSON in /vsimem/ (WGS84, 7
// decimals), or with utm as a GeoPackage in the grid's CRS (areas exact).
std::string footprints(const std::string& name, const std::vector<std::pair<std::string, std::string>>& polys,
                       const std::string& field = "subtype", bool utm = false) {
  test::VectorLayerSpec spec;
  spec.driver = utm ? "GPKG" : "GeoJSON";
  spec.srs = test::epsg(utm ? 32633 : 4326);
  spec.geometry_srs = test::epsg(32633);
  spec.fields = {{field, OFTString}};
  std::vector<test::VectorFeature> f;
  for (const auto& [cls, wkt] : polys) f.push_back({wkt, cls.empty() ? decltype(test::VectorFeature::values){} : decltype(test::VectorFeature::values){{field, cls}}});
  const std::string path = "/vsimem/footprints-" + name + (utm ? ".gpkg" : ".geojson");
  test::write_vector(path, spec, f);
  return path;
}

LabelOptions footprint_options(const std::string& open_class = "open", double min_share = 0.1) {
  LabelOptions o;
  o.class_field = "subtype";
  o.footprints.enabled = true;
  o.footprints.min_share = min_share;
  o.footprints.open_class = open_class;
  return o;
}

// The scene: buildings in columns 0-3 only (the extent ends at 3.6 columns), none in column 4.
std::vector<std::pair<std::string, std::string>> scene() {
  return {
      {"collapsed", box(0.1, 0.1, 0.8, 0.8)},   // (0,0): 49 % collapsed
      {"collapsed", box(1.1, 0.1, 1.5, 0.6)},   // (0,1): 20 % collapsed ...
      {"intact", box(1.5, 0.1, 1.95, 0.9)},     //        ... and 36 % intact
      {"intact", box(0.1, 1.1, 0.3, 1.35)},     // (1,0): 5 %, under the share
      {"", box(1.2, 1.2, 1.7, 1.8)},            // (1,1): unclassified only
      {"damaged", box(0.5, 3.3, 1.5, 3.6)},     // (3,0) and (3,1): 15 % each
      {"intact", box(3.2, 4.2, 3.6, 4.9)},      // (4,3): inside column 3, the extent's edge
  };
}

}  // namespace

TEST(Footprints, AreaWeightedGradeShareAndOpenCells) {
  const HeatProfile p = load_profile("damage");
  const CellLabels l = read_labels(footprints("scene", scene()), grid(), p, footprint_options());
  auto at = [&](int r, int c) { return l.cell_class[size_t(r * 5 + c)]; };
  EXPECT_EQ(at(0, 0), p.index_of("collapsed"));
  // Area-weighted mean heat (0.2 x 1.0 + 0.36 x 0.6) / 0.56 = 0.74: nearest present class intact.
  EXPECT_EQ(at(0, 1), p.index_of("intact"));
  EXPECT_EQ(at(1, 0), -1);  // 5 % < 10 %
  EXPECT_EQ(at(1, 1), -1);  // only an unclassified building
  EXPECT_EQ(at(3, 0), p.index_of("damaged"));
  EXPECT_EQ(at(3, 1), p.index_of("damaged"));
  EXPECT_EQ(at(2, 2), p.index_of("open"));  // no building, inside the extent
  EXPECT_EQ(at(2, 3), p.index_of("open"));  // its centre is inside the extent
  for (int r = 0; r < 5; ++r) EXPECT_EQ(at(r, 4), -1) << r;  // outside the extent
  const FootprintCounts& n = l.footprints;
  EXPECT_TRUE(n.used);
  EXPECT_EQ(n.buildings, 6);
  EXPECT_EQ(n.buildings_without_class, 1);
  EXPECT_EQ(n.building_cells, 5);  // (0,0) (0,1) (3,0) (3,1) (4,3)
  EXPECT_EQ(n.dropped_small_share, 1);
  EXPECT_EQ(n.dropped_unclassified, 1);
  EXPECT_EQ(n.open_cells + n.dropped_small_share + n.dropped_unclassified + n.building_cells + n.outside_extent, 25);
  EXPECT_EQ(n.open_cells, l.labelled_cells() - n.building_cells);
  EXPECT_EQ(n.outside_extent, 5);  // column 4
  EXPECT_EQ(n.open_cells, 13);
  // Regions: blocks of 3 x 3 cells (labelled cells only).
  EXPECT_EQ(l.cell_area[size_t(0 * 5 + 0)], l.cell_area[size_t(0 * 5 + 1)]);
  EXPECT_NE(l.cell_area[size_t(2 * 5 + 2)], l.cell_area[size_t(2 * 5 + 3)]);
  EXPECT_EQ(l.cell_area[size_t(1 * 5 + 0)], -1);
}

TEST(Footprints, TieGoesToTheHigherGradeAndShareIsAnOption) {
  const HeatProfile p = load_profile("damage");
  // 24 % collapsed and 24 % intact: mean 0.8 is as near to both; the higher wins.
  const std::string path = footprints("tie", {{"collapsed", box(0.1, 0.1, 0.4, 0.9)}, {"intact", box(0.5, 0.1, 0.8, 0.9)},
                                              {"intact", box(2.1, 2.1, 2.15, 2.5)}},
                                     "subtype", true);
  const CellLabels l = read_labels(path, grid(), p, footprint_options(""));
  EXPECT_EQ(l.cell_class[0], p.index_of("collapsed"));
  EXPECT_EQ(l.cell_class[size_t(2 * 5 + 2)], -1);  // 2 % of the cell
  EXPECT_EQ(l.footprints.open_cells, 0);           // no --open-class: no open cells
  EXPECT_GT(l.footprints.empty_cells, 0);
  const CellLabels low = read_labels(path, grid(), p, footprint_options("", 0.01));
  EXPECT_EQ(low.cell_class[size_t(2 * 5 + 2)], p.index_of("intact"));
}

TEST(Footprints, ClassMapGivesTheGrade) {
  const HeatProfile p = load_profile("damage");
  const std::string map = test::temp_dir("footprints-map") + "/grades.csv";
  std::ofstream(map) << "field,value,class\nsubtype,destroyed,collapsed\nsubtype,no-damage,intact\nsubtype,un-classified,-\n";
  const std::string path = footprints("map", {{"destroyed", box(0.1, 0.1, 0.9, 0.9)}, {"un-classified", box(1.1, 0.1, 1.9, 0.9)},
                                              {"no-damage", box(2.1, 2.1, 2.9, 2.9)}});
  LabelOptions o = footprint_options();
  o.class_field = LabelOptions{}.class_field;
  o.class_map = map;
  const CellLabels l = read_labels(path, grid(), p, o);
  EXPECT_EQ(l.cell_class[0], p.index_of("collapsed"));
  EXPECT_EQ(l.cell_class[1], -1);
  EXPECT_EQ(l.footprints.dropped_unclassified, 1);
  EXPECT_EQ(l.cell_class[size_t(2 * 5 + 2)], p.index_of("intact"));
  EXPECT_EQ(l.cell_class[size_t(1 * 5 + 1)], p.index_of("open"));
}

TEST(Footprints, BadInputIsOneLine) {
  const HeatProfile p = load_profile("damage");
  auto code_of = [&](const std::string& path, const LabelOptions& o) {
    try {
      read_labels(path, grid(), p, o);
    } catch (const Error& e) {
      EXPECT_EQ(std::string(e.what()).find('\n'), std::string::npos) << e.what();
      return e.code();
    }
    return ExitCode::Ok;
  };
  const std::string other_field = footprints("field", {{"collapsed", box(0.1, 0.1, 0.9, 0.9)}}, "grade");
  EXPECT_EQ(code_of(other_field, footprint_options()), ExitCode::Data);  // no field 'subtype'
  const std::string ok = footprints("ok", {{"collapsed", box(0.1, 0.1, 0.9, 0.9)}});
  EXPECT_EQ(code_of(ok, footprint_options("meadow")), ExitCode::Data);  // not a class of the profile
  const std::string unknown = footprints("unknown", {{"flattened", box(0.1, 0.1, 0.9, 0.9)}});
  EXPECT_EQ(code_of(unknown, footprint_options()), ExitCode::Data);
  const std::string far = footprints("far", {{"collapsed", box(50, 50, 51, 51)}});
  EXPECT_EQ(code_of(far, footprint_options()), ExitCode::Data);  // outside the grid
  EXPECT_EQ(code_of("/vsimem/none.geojson", footprint_options()), ExitCode::Input);
}
