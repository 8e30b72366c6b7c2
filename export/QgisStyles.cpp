// QML templates for QGIS 3.x (the format QGIS 3.22 writes: symbol layer properties as
// <Option> maps), filled from the quick look's palette. tests/qgis loads every output in
// real QGIS and checks the renderers these produce.
#include "export/QgisStyles.hpp"

#include <cpl_string.h>
#include <gdal_priv.h>

#include <array>
#include <cmath>
#include <cstdio>
#include <ctime>
#include <filesystem>
#include <fstream>
#include <map>

#include "core/CheckedFile.hpp"
#include "core/AtomicOutput.hpp"
#include "core/OutputBatch.hpp"
#include "core/Error.hpp"
#include "core/Text.hpp"
#include "export/Palette.hpp"
#include "geo/Gdal.hpp"

namespace heatcover::out {
namespace {

std::string xml(const std::string& s) {
  std::string o;
  for (char c : s) {
    switch (c) {
      case '&': o += "&amp;"; break;
      case '<': o += "&lt;"; break;
      case '>': o += "&gt;"; break;
      case '"': o += "&quot;"; break;
      case '\'': o += "&apos;"; break;
      default: o += c;
    }
  }
  return o;
}

std::string rgba(Rgb c, int alpha = 255) {
  return std::to_string(c.r) + "," + std::to_string(c.g) + "," + std::to_string(c.b) + "," + std::to_string(alpha);
}

std::string hex(Rgb c) {
  char buf[8];
  std::snprintf(buf, sizeof buf, "#%02x%02x%02x", c.r, c.g, c.b);
  return buf;
}

std::string num(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%g", v);
  return buf;
}

using Props = std::vector<std::pair<std::string, std::string>>;

std::string options(const Props& props) {
  std::string o = "<Option type=\"Map\">";
  for (const auto& [k, v] : props) o += "<Option type=\"QString\" name=\"" + k + "\" value=\"" + xml(v) + "\"/>";
  return o + "</Option>";
}

// Data-defined properties: name -> expression.
std::string data_defined(const Props& exprs) {
  std::string o = "<data_defined_properties><Option type=\"Map\"><Option type=\"QString\" name=\"name\" value=\"\"/>";
  if (exprs.empty()) {
    o += "<Option name=\"properties\"/>";
  } else {
    o += "<Option type=\"Map\" name=\"properties\">";
    for (const auto& [k, e] : exprs)
      o += "<Option type=\"Map\" name=\"" + k + "\"><Option type=\"bool\" name=\"active\" value=\"true\"/>"
           "<Option type=\"QString\" name=\"expression\" value=\"" + xml(e) + "\"/>"
           "<Option type=\"int\" name=\"type\" value=\"3\"/></Option>";
    o += "</Option>";
  }
  return o + "<Option type=\"QString\" name=\"type\" value=\"collection\"/></Option></data_defined_properties>";
}

std::string layer(const std::string& cls, const Props& props, const Props& exprs = {},
                  const std::string& sub = "") {
  return "<layer class=\"" + cls + "\" enabled=\"1\" locked=\"0\" pass=\"0\">" + options(props) + data_defined(exprs) +
         sub + "</layer>";
}

std::string symbol(const std::string& type, const std::string& name, const std::string& layers) {
  return "<symbol type=\"" + type + "\" name=\"" + name + "\" alpha=\"1\" clip_to_extent=\"1\" force_rhr=\"0\">" +
         data_defined({}) + layers + "</symbol>";
}

std::string document(const std::string& body, int geometry_type) {
  std::string o =
      "<!DOCTYPE qgis PUBLIC 'http://mrcc.com/qgis.dtd' 'SYSTEM'>\n"
      "<qgis version=\"3.22.16\" styleCategories=\"Symbology\">\n" + body + "\n";
  if (geometry_type >= 0) {
    o += "<blendMode>0</blendMode>\n<featureBlendMode>0</featureBlendMode>\n";
    o += "<layerGeometryType>" + std::to_string(geometry_type) + "</layerGeometryType>\n";
  }
  return o + "</qgis>\n";
}

// The UAV colour as a QGIS expression over "uav" (any UAV number). QGIS 3.22 has only the
// searched CASE WHEN ... form.
std::string uav_colour_expression() {
  std::string e = "CASE";
  for (int k = 0; k < 10; ++k)
    e += " WHEN ((\"uav\" - 1) % 10 + 10) % 10 = " + std::to_string(k) + " THEN '" + rgba(uav_colour(k + 1)) + "'";
  return e + " ELSE '0,0,0,255' END";
}

// A route: dark casing, white halo, the UAV colour, arrowheads along the line.
std::string route_symbol(const std::string& name, const std::string& colour, bool data_defined_colour) {
  const Props dd = data_defined_colour ? Props{{"outlineColor", uav_colour_expression()}} : Props{};
  const Props dd_fill = data_defined_colour ? Props{{"fillColor", uav_colour_expression()}} : Props{};
  auto line = [](const std::string& c, const std::string& w) {
    return Props{{"line_color", c}, {"line_width", w}, {"line_width_unit", "MM"}, {"line_style", "solid"},
                 {"capstyle", "round"}, {"joinstyle", "round"}};
  };
  const std::string arrow = symbol(
      "marker", "@" + name + "@3",
      layer("SimpleMarker",
            {{"name", "filled_arrowhead"}, {"color", colour}, {"outline_color", "255,255,255,255"},
             {"outline_width", "0.2"}, {"outline_width_unit", "MM"}, {"size", "3"}, {"size_unit", "MM"},
             {"angle", "0"}, {"joinstyle", "miter"}, {"outline_style", "solid"}, {"scale_method", "diameter"},
             {"horizontal_anchor_point", "1"}, {"vertical_anchor_point", "1"}},
            dd_fill));
  return symbol("line", name,
                layer("SimpleLine", line("0,0,0,255", "1.6")) + layer("SimpleLine", line("255,255,255,255", "1.1")) +
                    layer("SimpleLine", line(colour, "0.7"), dd) +
                    layer("MarkerLine",
                          {{"placement", "interval"}, {"interval", "12"}, {"interval_unit", "MM"},
                           {"offset_along_line", "6"}, {"offset_along_line_unit", "MM"}, {"rotate", "1"}},
                          {}, arrow));
}

std::string marker(const std::string& name, const std::string& shape, const std::string& colour, double size_mm,
                   const std::string& outline, double outline_mm, bool data_defined_colour) {
  return symbol("marker", name,
                layer("SimpleMarker",
                      {{"name", shape}, {"color", colour}, {"outline_color", outline},
                       {"outline_width", num(outline_mm)}, {"outline_width_unit", "MM"}, {"size", num(size_mm)},
                       {"size_unit", "MM"}, {"angle", "0"}, {"joinstyle", "miter"}, {"outline_style", "solid"},
                       {"scale_method", "diameter"}, {"horizontal_anchor_point", "1"},
                       {"vertical_anchor_point", "1"}},
                      data_defined_colour ? Props{{"fillColor", uav_colour_expression()}} : Props{}));
}

std::string fill(const std::string& name, const std::string& colour, const std::string& outline, double outline_mm,
                 const Props& dd = {}) {
  return symbol("fill", name,
                layer("SimpleFill",
                      {{"color", colour}, {"style", "solid"}, {"outline_color", outline},
                       {"outline_style", outline_mm > 0 ? "solid" : "no"}, {"outline_width", num(outline_mm)},
                       {"outline_width_unit", "MM"}, {"joinstyle", "miter"}},
                      dd));
}

const std::array<double, 5> kStopValues = {0, 0.25, 0.5, 0.75, 1};
const char* kStopLabels[5] = {"0.0  none", "0.25", "0.5", "0.75", "1.0  highest"};

std::string gradient_ramp() {
  std::string stops;
  for (int k = 1; k < 4; ++k)
    stops += (stops.empty() ? "" : ":") + num(kStopValues[k]) + ";" + rgba(heat_colour(kStopValues[k]));
  return "<colorramp type=\"gradient\" name=\"[source]\">" +
         options({{"color1", rgba(heat_colour(0))}, {"color2", rgba(heat_colour(1))}, {"discrete", "0"},
                  {"rampType", "gradient"}, {"stops", stops}}) +
         "</colorramp>";
}

std::string min_max_origin() {
  return "<minMaxOrigin><limits>None</limits><extent>WholeRaster</extent><statAccuracy>Estimated</statAccuracy>"
         "<cumulativeCutLower>0.02</cumulativeCutLower><cumulativeCutUpper>0.98</cumulativeCutUpper>"
         "<stdDevFactor>2</stdDevFactor></minMaxOrigin>";
}

std::string raster_document(const std::string& renderer) {
  return document(
      "<pipe>\n"
      "<provider><resampling enabled=\"false\" maxOversampling=\"2\" zoomedInResamplingMethod=\"nearestNeighbour\" "
      "zoomedOutResamplingMethod=\"nearestNeighbour\"/></provider>\n" +
          renderer +
          "\n<brightnesscontrast brightness=\"0\" contrast=\"0\" gamma=\"1\"/>"
          "<huesaturation saturation=\"0\" grayscaleMode=\"0\" colorizeOn=\"0\" colorizeRed=\"255\" "
          "colorizeGreen=\"128\" colorizeBlue=\"128\" colorizeStrength=\"100\" invertColors=\"0\"/>"
          "<rasterresampler maxOversampling=\"2\"/>\n"
          "</pipe>\n<blendMode>0</blendMode>",
      -1);
}

void write_text_atomically(const std::string& path, const std::string& text, bool overwrite) {
  AtomicOutput out(path, overwrite);
  write_file_checked(out.temp_path(), text, path);
  out.commit();
}

}  // namespace

std::string class_colour_text(size_t index) {
  // Qualitative (Tableau-like), away from the YlOrRd heat ramp's hues where possible.
  static const std::array<Rgb, 10> kClasses = {{{166, 86, 40}, {153, 153, 153}, {77, 175, 74}, {55, 126, 184},
                                               {152, 78, 163}, {255, 127, 0}, {31, 120, 180}, {178, 223, 138},
                                               {251, 154, 153}, {202, 178, 214}}};
  return rgba(kClasses[index % kClasses.size()]);
}

std::string class_colour_text(const std::string& name, size_t index) {
  // The land-cover colours an analyst reads without a legend (water blue, trees dark
  // green, grass light green, bare ground tan, roads grey, buildings brick); `unknown`
  // (terrain no label resembles) magenta, so it stands out; other classes by index.
  static const std::array<std::pair<const char*, Rgb>, 13> kNamed = {{
      {"building", {178, 34, 34}}, {"road", {128, 128, 128}}, {"bare", {210, 180, 140}}, {"grass", {144, 238, 144}},
      {"tree", {34, 139, 34}}, {"forest", {34, 139, 34}}, {"water", {30, 144, 255}}, {"crop", {238, 232, 170}},
      {"cropland", {238, 232, 170}}, {"wetland", {0, 150, 160}}, {"snow", {240, 240, 240}}, {"shrub", {150, 160, 60}},
      {"unknown", {255, 0, 255}}}};
  for (const auto& [n, c] : kNamed)
    if (name == n) return rgba(c);
  return class_colour_text(index);
}

std::string heat_band_qml() {
  std::string items;
  for (int k = 0; k < 5; ++k)
    items += "<item alpha=\"255\" value=\"" + num(kStopValues[k]) + "\" label=\"" + xml(kStopLabels[k]) +
             "\" color=\"" + hex(heat_colour(kStopValues[k])) + "\"/>";
  // No <rasterTransparency> pixels and nodataColor empty: no-data is transparent.
  return raster_document(
      "<rasterrenderer type=\"singlebandpseudocolor\" band=\"1\" opacity=\"1\" alphaBand=\"-1\" "
      "classificationMin=\"0\" classificationMax=\"1\" nodataColor=\"\">"
      "<rasterTransparency/>" + min_max_origin() +
      "<rastershader><colorrampshader colorRampType=\"INTERPOLATED\" classificationMode=\"1\" clip=\"0\" "
      "minimumValue=\"0\" maximumValue=\"1\" labelPrecision=\"2\">" + gradient_ramp() + items +
      "</colorrampshader></rastershader></rasterrenderer>");
}

std::string class_band_qml(const std::vector<std::string>& class_names) {
  std::string entries;
  for (size_t k = 0; k < class_names.size(); ++k) {
    const std::string c = class_colour_text(class_names[k], k);
    int r = 0, g = 0, b = 0;
    std::sscanf(c.c_str(), "%d,%d,%d", &r, &g, &b);
    char h[8];
    std::snprintf(h, sizeof h, "#%02x%02x%02x", r, g, b);
    entries += "<paletteEntry value=\"" + std::to_string(k) + "\" color=\"" + h + "\" alpha=\"255\" label=\"" +
               xml(class_names[k]) + "\"/>";
  }
  return raster_document("<rasterrenderer type=\"paletted\" band=\"2\" opacity=\"1\" alphaBand=\"-1\" nodataColor=\"\">"
                         "<rasterTransparency/>" + min_max_origin() + "<colorPalette>" + entries +
                         "</colorPalette></rasterrenderer>");
}

std::string routes_qml(const std::vector<int>& uavs) {
  std::string r;
  if (uavs.empty()) {
    r = "<renderer-v2 type=\"singleSymbol\" forceraster=\"0\" symbollevels=\"0\" enableorderby=\"0\" "
        "referencescale=\"-1\"><symbols>" + route_symbol("0", rgba(uav_colour(1)), true) +
        "</symbols><rotation/><sizescale/></renderer-v2>";
  } else {
    std::string cats, syms;
    for (size_t k = 0; k < uavs.size(); ++k) {
      const std::string id = std::to_string(k);
      cats += "<category render=\"true\" value=\"" + std::to_string(uavs[k]) + "\" symbol=\"" + id +
              "\" label=\"UAV " + std::to_string(uavs[k]) + "\"/>";
      syms += route_symbol(id, rgba(uav_colour(uavs[k])), false);
    }
    r = "<renderer-v2 type=\"categorizedSymbol\" attr=\"uav\" forceraster=\"0\" symbollevels=\"0\" "
        "enableorderby=\"0\" referencescale=\"-1\"><categories>" + cats + "</categories><symbols>" + syms +
        "</symbols><source-symbol>" + route_symbol("0", rgba(uav_colour(1)), false) +
        "</source-symbol><rotation/><sizescale/></renderer-v2>";
  }
  return document(r, 1);
}

std::string waypoints_qml() {
  // As in the quick look: launch = a white-bordered triangle in the UAV colour; cover = a small
  // white dot (where the UAV hovers); transit = a tiny grey dot.
  // Symbol levels: launch triangles (pass 2) over cover dots (pass 1) over transit (pass 0).
  auto on_pass = [](std::string sym, const char* pass) {
    const std::string from = "pass=\"0\"";
    sym.replace(sym.find(from), from.size(), std::string("pass=\"") + pass + "\"");
    return sym;
  };
  const std::string syms = on_pass(marker("0", "triangle", rgba(uav_colour(1)), 4.2, "0,0,0,255", 0.4, true), "2") +
                           on_pass(marker("1", "circle", "255,255,255,255", 0.9, "0,0,0,160", 0.15, false), "1") +
                           marker("2", "circle", "90,90,90,200", 0.5, "255,255,255,0", 0, false);
  const std::string r =
      "<renderer-v2 type=\"categorizedSymbol\" attr=\"kind\" forceraster=\"0\" symbollevels=\"1\" "
      "enableorderby=\"0\" referencescale=\"-1\"><categories>"
      "<category render=\"true\" value=\"launch\" symbol=\"0\" label=\"launch\"/>"
      "<category render=\"true\" value=\"cover\" symbol=\"1\" label=\"cover (hover)\"/>"
      "<category render=\"true\" value=\"transit\" symbol=\"2\" label=\"transit\"/>"
      "</categories><symbols>" + syms + "</symbols><source-symbol>" +
      marker("0", "circle", "255,255,255,255", 0.9, "0,0,0,160", 0.15, false) + "</source-symbol><rotation/><sizescale/></renderer-v2>";
  return document(r, 0);
}

std::string cells_heat_qml(const std::string& heat_field) {
  // Ten heat ranges coloured at their middle (the legend), covered cells outlined in black.
  const Props outline = {
      {"outlineColor", "CASE WHEN \"covered_by\" IS NOT NULL AND \"covered_by\" > 0 THEN '0,0,0,255' ELSE "
                       "'0,0,0,0' END"},
      {"outlineWidth", "CASE WHEN \"covered_by\" IS NOT NULL AND \"covered_by\" > 0 THEN 0.35 ELSE 0 END"}};
  std::string ranges, syms;
  for (int k = 0; k < 10; ++k) {
    const double lo = k / 10.0, hi = (k + 1) / 10.0;
    const std::string id = std::to_string(k);
    char label[48];
    std::snprintf(label, sizeof label, "%.1f - %.1f%s", lo, hi, k == 0 ? "  none" : (k == 9 ? "  highest" : ""));
    ranges += "<range render=\"true\" lower=\"" + num(lo) + "\" upper=\"" + num(hi) + "\" symbol=\"" + id +
              "\" label=\"" + label + "\"/>";
    syms += fill(id, rgba(heat_colour((lo + hi) / 2), 200), "0,0,0,0", 0.35, outline);
  }
  const std::string r = "<renderer-v2 type=\"graduatedSymbol\" attr=\"" + xml(heat_field) +
                        "\" graduatedMethod=\"GraduatedColor\" forceraster=\"0\" symbollevels=\"0\" "
                        "enableorderby=\"0\" referencescale=\"-1\"><ranges>" + ranges + "</ranges><symbols>" + syms +
                        "</symbols><source-symbol>" + fill("0", rgba(heat_colour(0.5)), "0,0,0,0", 0) +
                        "</source-symbol>" + gradient_ramp() +
                        "<classificationMethod id=\"EqualInterval\"><symmetricMode enabled=\"0\" symmetrypoint=\"0\" "
                        "astride=\"0\"/><labelFormat format=\"%1 - %2\" labelprecision=\"1\" trimtrailingzeroes=\"1\"/>"
                        "<extraInformation/></classificationMethod><rotation/><sizescale/></renderer-v2>";
  return document(r, 2);
}

std::string classes_qml(const std::vector<std::string>& class_names) {
  std::string cats, syms;
  for (size_t k = 0; k < class_names.size(); ++k) {
    const std::string id = std::to_string(k);
    cats += "<category render=\"true\" value=\"" + xml(class_names[k]) + "\" symbol=\"" + id + "\" label=\"" +
            xml(class_names[k]) + "\"/>";
    syms += fill(id, class_colour_text(class_names[k], k), "0,0,0,60", 0.1);
  }
  const std::string r = "<renderer-v2 type=\"categorizedSymbol\" attr=\"class\" forceraster=\"0\" symbollevels=\"0\" "
                        "enableorderby=\"0\" referencescale=\"-1\"><categories>" + cats + "</categories><symbols>" +
                        syms + "</symbols><source-symbol>" + fill("0", "200,200,200,255", "0,0,0,60", 0.1) +
                        "</source-symbol><rotation/><sizescale/></renderer-v2>";
  return document(r, 2);
}

std::string grid_qml() {
  const std::string r = "<renderer-v2 type=\"singleSymbol\" forceraster=\"0\" symbollevels=\"0\" enableorderby=\"0\" "
                        "referencescale=\"-1\"><symbols>" + fill("0", "0,0,0,0", "60,60,60,160", 0.15) +
                        "</symbols><rotation/><sizescale/></renderer-v2>";
  return document(r, 2);
}

std::string no_fly_qml() {
  const std::string hatch_line =
      symbol("line", "@0@1",
             layer("SimpleLine", {{"line_color", "220,0,0,255"}, {"line_width", "0.35"}, {"line_width_unit", "MM"},
                                  {"line_style", "solid"}, {"capstyle", "square"}, {"joinstyle", "bevel"}}));
  const std::string sym = symbol(
      "fill", "0",
      layer("SimpleFill", {{"color", "255,0,0,40"}, {"style", "solid"}, {"outline_color", "220,0,0,255"},
                           {"outline_style", "solid"}, {"outline_width", "0.6"}, {"outline_width_unit", "MM"},
                           {"joinstyle", "miter"}}) +
          layer("LinePatternFill", {{"angle", "45"}, {"distance", "2"}, {"distance_unit", "MM"},
                                    {"line_width", "0.35"}, {"line_width_unit", "MM"}, {"color", "220,0,0,255"}},
                {}, hatch_line));
  const std::string r = "<renderer-v2 type=\"singleSymbol\" forceraster=\"0\" symbollevels=\"0\" enableorderby=\"0\" "
                        "referencescale=\"-1\"><symbols>" + sym + "</symbols><rotation/><sizescale/></renderer-v2>";
  return document(r, 2);
}

std::string suggestions_qml() {
  // The cells to look at next stand out over the imagery and leave it visible.
  const std::string r = "<renderer-v2 type=\"singleSymbol\" forceraster=\"0\" symbollevels=\"0\" enableorderby=\"0\" "
                        "referencescale=\"-1\"><symbols>" + fill("0", "0,0,0,0", "255,215,0,255", 0.8) +
                        "</symbols><rotation/><sizescale/></renderer-v2>";
  return document(r, 2);
}

void add_layer_styles(GDALDataset* ds, const std::vector<LayerStyle>& styles,
                      const std::string& path) {
  auto fail_output = [&](const std::string& what) {
    fail(ExitCode::Output, path, what + (geo::last_gdal_error().empty() ? "" : ": " + geo::last_gdal_error()));
  };
  geo::clear_gdal_error();
  OGRLayer* l = ds->GetLayerByName("layer_styles");
  if (!l) {
    // The table exactly as QGIS creates it (QgsOgrProviderMetadata::saveStyle): through OGR,
    // so GDAL registers it in gpkg_contents as an attributes table.
    CPLStringList lco;
    lco.SetNameValue("FID", "id");
    l = ds->CreateLayer("layer_styles", nullptr, wkbNone, lco.List());
    if (!l) fail_output("cannot create the QGIS styles table");
    auto field = [&](const char* name, OGRFieldType t, int width, OGRFieldSubType sub = OFSTNone,
                     const char* def = nullptr) {
      OGRFieldDefn f(name, t);
      if (width) f.SetWidth(width);
      f.SetSubType(sub);
      if (def) f.SetDefault(def);
      if (l->CreateField(&f) != OGRERR_NONE) fail_output(std::string("cannot create field ") + name);
    };
    field("f_table_catalog", OFTString, 256);
    field("f_table_schema", OFTString, 256);
    field("f_table_name", OFTString, 256);
    field("f_geometry_column", OFTString, 256);
    field("styleName", OFTString, 30);
    field("styleQML", OFTString, 0);
    field("styleSLD", OFTString, 0);
    field("useAsDefault", OFTInteger, 0, OFSTBoolean);
    field("description", OFTString, 0);
    field("owner", OFTString, 30);
    field("ui", OFTString, 30);
    field("update_time", OFTDateTime, 0, OFSTNone, "CURRENT_TIMESTAMP");
  }
  const std::string now = utc_timestamp_now();
  for (const auto& s : styles) {
    std::string geom = s.geometry_column;
    if (geom.empty()) {
      OGRLayer* target = ds->GetLayerByName(s.table.c_str());
      if (!target) continue;  // a layer this file does not have
      geom = target->GetGeometryColumn();
    }
    geo::FeaturePtr f(OGRFeature::CreateFeature(l->GetLayerDefn()));
    f->SetField("f_table_catalog", "");
    f->SetField("f_table_schema", "");
    f->SetField("f_table_name", s.table.c_str());
    f->SetField("f_geometry_column", geom.c_str());
    f->SetField("styleName", s.name.c_str());
    f->SetField("styleQML", s.qml.c_str());
    f->SetField("styleSLD", "");
    f->SetField("useAsDefault", s.use_as_default ? 1 : 0);
    f->SetField("description", s.description.c_str());
    f->SetField("owner", "");
    f->SetField("ui", "");
    f->SetField("update_time", now.c_str());
    if (l->CreateFeature(f.get()) != OGRERR_NONE) fail_output("cannot write the QGIS style of " + s.table);
  }
}

void add_layer_styles(const std::string& path, const std::vector<LayerStyle>& styles) {
  geo::init_gdal();
  const char* gpkg_only[] = {"GPKG", nullptr};
  geo::clear_gdal_error();
  // A file the command has written but not yet moved into place (core/OutputBatch.hpp).
  const std::string file = pending_path(path);
  geo::DatasetPtr ds(GDALDataset::Open(file.c_str(), GDAL_OF_VECTOR | GDAL_OF_UPDATE, gpkg_only));
  if (!ds) fail(ExitCode::Output, path, "cannot open to add QGIS styles: " + geo::last_gdal_error());
  if (ds->StartTransaction() != OGRERR_NONE)
    fail(ExitCode::Output, path, "cannot start a transaction: " + geo::last_gdal_error());
  add_layer_styles(ds.get(), styles, path);
  if (ds->CommitTransaction() != OGRERR_NONE)
    fail(ExitCode::Output, path, "cannot commit the QGIS styles: " + geo::last_gdal_error());
  geo::clear_gdal_error();
  ds.reset();
  if (!geo::last_gdal_error().empty())
    fail(ExitCode::Output, path, "cannot finish the QGIS styles: " + geo::last_gdal_error());
}

std::vector<LayerStyle> grid_styles(const std::string& layer_name) {
  return {{layer_name, "", "heatcover grid", grid_qml(), "heatcover: cell grid outlines", true}};
}

std::vector<LayerStyle> suggestions_styles(const std::string& layer) {
  return {{layer, "", "heatcover suggestions", suggestions_qml(), "heatcover: cells to label next", true}};
}

std::vector<LayerStyle> classes_styles(const std::vector<std::string>& class_names, const std::string& layer_name) {
  return {{layer_name, "", "heatcover heat", cells_heat_qml(), "heatcover: cells by heat (quick-look ramp)", true},
          {layer_name, "", "heatcover class", classes_qml(class_names), "heatcover: cells by class", false}};
}

std::vector<LayerStyle> export_gpkg_styles(const std::vector<int>& uavs, bool with_no_fly, bool with_cells) {
  std::vector<LayerStyle> s = {
      {"routes", "", "heatcover routes", routes_qml(uavs), "heatcover: one colour per UAV, direction arrows", true},
      {"waypoints", "", "heatcover waypoints", waypoints_qml(), "heatcover: waypoints by kind", true}};
  if (with_no_fly) s.push_back({"no_fly", "", "heatcover no-fly", no_fly_qml(), "heatcover: no-fly zones", true});
  if (with_cells) s.push_back({"cells", "", "heatcover heat", cells_heat_qml(), "heatcover: cells by heat", true});
  return s;
}

std::string raster_qml_path(const std::string& raster_path) {
  return std::filesystem::path(raster_path).replace_extension(".qml").string();
}

std::string class_qml_path(const std::string& raster_path) {
  return std::filesystem::path(raster_path).replace_extension(".class.qml").string();
}

void write_heat_styles(const std::string& raster_path, const std::vector<std::string>& class_names, bool overwrite) {
  if (raster_path.empty() || raster_path == "-") return;
  // Called after the raster is in place: an existing style (perhaps the analyst's own) is
  // kept rather than failing a command whose raster is already written.
  std::error_code ec;
  auto write = [&](const std::string& path, const std::string& qml) {
    if (!overwrite && std::filesystem::exists(path, ec)) return;
    write_text_atomically(path, qml, overwrite);
  };
  write(raster_qml_path(raster_path), heat_band_qml());
  if (!class_names.empty()) write(class_qml_path(raster_path), class_band_qml(class_names));
}

}  // namespace heatcover::out
