// export/QgisStyles: the QML documents are well-formed QGIS documents with the renderer each
// layer needs, filled from the quick look's palette; layer_styles is created with QGIS's
// schema and registered in gpkg_contents; heat.qml is written atomically beside a raster.
// (tests/qgis loads all of it in real QGIS.)
#include <gtest/gtest.h>

#include <cpl_minixml.h>

#include <filesystem>
#include <fstream>

#include "support/Exports.hpp"
#include "core/Error.hpp"
#include "export/Export.hpp"
#include "export/Palette.hpp"
#include "export/QgisStyles.hpp"
#include "geo/Gdal.hpp"
#include "support/TestSupport.hpp"
#include "support/Vectors.hpp"

using namespace heatcover;
using namespace heatcover::out;

namespace {

struct Xml {
  CPLXMLNode* root;
  explicit Xml(const std::string& text) : root(CPLParseXMLString(text.c_str())) {}
  ~Xml() { CPLDestroyXMLNode(root); }
  const CPLXMLNode* qgis() const { return root ? CPLSearchXMLNode(root, "=qgis") : nullptr; }
};

std::string renderer_attr(const std::string& qml, const char* path, const char* attr) {
  Xml x(qml);
  const CPLXMLNode* q = x.qgis();
  if (!q) return "<unparsed>";
  return CPLGetXMLValue(q, (std::string(path) + "." + attr).c_str(), "");
}

std::string scalar(GDALDataset* ds, const std::string& sql) {
  OGRLayer* r = ds->ExecuteSQL(sql.c_str(), nullptr, nullptr);
  if (!r) return "<no result>";
  geo::FeaturePtr f(r->GetNextFeature());
  const std::string v = f ? f->GetFieldAsString(0) : "<no row>";
  ds->ReleaseResultSet(r);
  return v;
}

TEST(QgisStyles, EveryDocumentIsWellFormedWithTheRightRenderer) {
  EXPECT_EQ(renderer_attr(heat_band_qml(), "pipe.rasterrenderer", "type"), "singlebandpseudocolor");
  EXPECT_EQ(renderer_attr(heat_band_qml(), "pipe.rasterrenderer", "band"), "1");
  EXPECT_EQ(renderer_attr(class_band_qml({"building", "road"}), "pipe.rasterrenderer", "type"), "paletted");
  EXPECT_EQ(renderer_attr(class_band_qml({"building", "road"}), "pipe.rasterrenderer", "band"), "2");
  EXPECT_EQ(renderer_attr(routes_qml({1, 2}), "renderer-v2", "type"), "categorizedSymbol");
  EXPECT_EQ(renderer_attr(routes_qml({1, 2}), "renderer-v2", "attr"), "uav");
  EXPECT_EQ(renderer_attr(routes_qml({}), "renderer-v2", "type"), "singleSymbol");
  EXPECT_EQ(renderer_attr(waypoints_qml(), "renderer-v2", "attr"), "kind");
  EXPECT_EQ(renderer_attr(cells_heat_qml(), "renderer-v2", "type"), "graduatedSymbol");
  EXPECT_EQ(renderer_attr(classes_qml({"a&b", "<c>"}), "renderer-v2", "type"), "categorizedSymbol");
  EXPECT_EQ(renderer_attr(grid_qml(), "renderer-v2", "type"), "singleSymbol");
  EXPECT_EQ(renderer_attr(no_fly_qml(), "renderer-v2", "type"), "singleSymbol");
  EXPECT_NE(no_fly_qml().find("LinePatternFill"), std::string::npos);
  EXPECT_NE(routes_qml({1}).find("filled_arrowhead"), std::string::npos);
}

TEST(QgisStyles, ColoursComeFromTheQuickLookPalette) {
  // Heat ramp stops: ColorBrewer YlOrRd as in Palette.hpp, labelled like the quick look.
  const std::string heat = heat_band_qml();
  EXPECT_NE(heat.find("color=\"#ffffcc\""), std::string::npos);
  EXPECT_NE(heat.find("color=\"#800026\""), std::string::npos);
  EXPECT_NE(heat.find("label=\"1.0  highest\""), std::string::npos);
  // UAV 2's route colour.
  const Rgb c = uav_colour(2);
  const std::string rgb = std::to_string(c.r) + "," + std::to_string(c.g) + "," + std::to_string(c.b) + ",255";
  EXPECT_NE(routes_qml({2}).find(rgb), std::string::npos);
  // Class names are escaped, not pasted into the XML.
  Xml x(classes_qml({"a&b", "<c>"}));
  ASSERT_NE(x.qgis(), nullptr);
  EXPECT_STREQ(CPLGetXMLValue(x.qgis(), "renderer-v2.categories.category.label", ""), "a&b");
}

TEST(QgisStyles, LayerStylesTableAsQgisCreatesIt) {
  geo::init_gdal();
  const std::string path = test::temp_dir("qgis-styles") + "/x.gpkg";
  test::VectorLayerSpec routes;
  routes.layer = "routes";
  routes.srs = geo::wgs84();
  routes.type = wkbLineString;
  test::write_vector(path, routes, {});
  add_layer_styles(path, export_gpkg_styles({1, 2}, true, true));
  geo::DatasetPtr ds(GDALDataset::Open(path.c_str(), GDAL_OF_VECTOR));
  ASSERT_TRUE(ds);
  OGRLayer* l = ds->GetLayerByName("layer_styles");
  ASSERT_NE(l, nullptr);
  for (const char* f : {"f_table_catalog", "f_table_schema", "f_table_name", "f_geometry_column", "styleName",
                        "styleQML", "styleSLD", "useAsDefault", "description", "owner", "ui", "update_time"})
    EXPECT_GE(l->GetLayerDefn()->GetFieldIndex(f), 0) << f;
  // Only the layers this file has get a style (no waypoints/no_fly/cells here).
  EXPECT_EQ(l->GetFeatureCount(), 1);
  EXPECT_EQ(scalar(ds.get(), "SELECT f_table_name || '/' || f_geometry_column || '/' || useAsDefault FROM layer_styles"),
            "routes/geom/1");
  EXPECT_EQ(scalar(ds.get(), "SELECT data_type FROM gpkg_contents WHERE table_name = 'layer_styles'"), "attributes");
}

TEST(QgisStyles, HeatStylesBesideTheRasterAndNeverOverAnExistingFile) {
  const std::string dir = test::temp_dir("qgis-heat-styles");
  EXPECT_EQ(raster_qml_path(dir + "/heat.tif"), dir + "/heat.qml");
  EXPECT_EQ(class_qml_path(dir + "/heat.tif"), dir + "/heat.class.qml");
  write_heat_styles(dir + "/heat.tif", {"building", "road"}, false);
  EXPECT_TRUE(std::filesystem::exists(dir + "/heat.qml"));
  EXPECT_TRUE(std::filesystem::exists(dir + "/heat.class.qml"));
  // Without overwrite an existing style (the analyst's own) is kept; with it, replaced.
  { std::ofstream(dir + "/heat.class.qml") << "mine"; }
  write_heat_styles(dir + "/heat.tif", {"building"}, false);
  EXPECT_EQ(test::list_dir(dir).size(), 2u);
  std::string text;
  { std::ifstream in(dir + "/heat.class.qml"); std::getline(in, text); }
  EXPECT_EQ(text, "mine");
  write_heat_styles(dir + "/heat.tif", {"building"}, true);
  { std::ifstream in(dir + "/heat.class.qml"); std::getline(in, text); }
  EXPECT_NE(text, "mine");
  EXPECT_EQ(test::list_dir(dir).size(), 2u);
  // No class names: no class style. stdout: nothing.
  const std::string dir2 = test::temp_dir("qgis-heat-styles-1band");
  write_heat_styles(dir2 + "/h.tif", {}, false);
  EXPECT_EQ(test::list_dir(dir2), std::vector<std::string>{"h.qml"});
  write_heat_styles("-", {"a"}, false);
}

}  // namespace

// Usual land-cover names get the colours an analyst expects; other names the palette by
// index; the class band's palette uses them, unknown terrain included.
TEST(QgisStyles, ClassColoursFollowTheNames) {
  using heatcover::out::class_colour_text;
  EXPECT_EQ(class_colour_text("water", 0), "30,144,255,255");
  EXPECT_EQ(class_colour_text("tree", 5), "34,139,34,255");
  EXPECT_EQ(class_colour_text("unknown", 6), "255,0,255,255");
  EXPECT_EQ(class_colour_text("lava", 3), class_colour_text(3));
  const std::string qml = heatcover::out::class_band_qml({"building", "water", "unknown"});
  EXPECT_NE(qml.find("value=\"1\" color=\"#1e90ff\""), std::string::npos) << qml;
  EXPECT_NE(qml.find("value=\"2\" color=\"#ff00ff\" alpha=\"255\" label=\"unknown\""), std::string::npos) << qml;
}
