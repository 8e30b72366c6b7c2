#pragma once
// QGIS default styles for heatcover's outputs, generated from the quick look's palette
// (export/Palette.hpp) so QGIS shows what quicklook.png shows:
// - heat rasters get a side file <name>.qml (QGIS loads it with the raster): band 1 as a
//   pseudocolour ramp (YlOrRd, no-data transparent), and <name>.class.qml for the class
//   band (paletted, one entry per class name; QGIS does not load it by itself: the QGIS
//   project and the Processing provider add the class band as its own layer with it);
// - GeoPackages get QGIS's `layer_styles` table (the schema QGIS itself creates through
//   OGR), one default style per layer, which QGIS applies when the layer is loaded.
#include <string>
#include <vector>

class GDALDataset;

namespace heatcover::out {

// One row of `layer_styles`.
struct LayerStyle {
  std::string table;            // f_table_name (layer name)
  std::string geometry_column;  // f_geometry_column; empty: the layer's own
  std::string name;             // styleName
  std::string qml;              // styleQML
  std::string description;
  bool use_as_default = true;
};

// The QML documents (QGIS 3.x format).
std::string heat_band_qml();                                                 // heat raster band 1
std::string class_band_qml(const std::vector<std::string>& class_names);     // heat raster band 2
// Routes coloured per UAV, dark casing, direction arrows. `uavs` empty: any UAV number
// (data-defined colour; for the record's shared tables), else one legend entry per UAV.
std::string routes_qml(const std::vector<int>& uavs);
std::string waypoints_qml();  // by kind: launch triangles, cover dots, transit small grey
std::string cells_heat_qml(const std::string& heat_field = "heat");  // heat ramp, covered outlined
std::string classes_qml(const std::vector<std::string>& class_names);  // by class
std::string grid_qml();    // tile's cell grid: outlines only
std::string no_fly_qml();  // red, hatched
std::string suggestions_qml();  // classify --suggest-out: thick yellow outlines, no fill

// Quick-look colours of the classes (qualitative, none close to the heat ramp's ends).
std::string class_colour_text(size_t index);  // "r,g,b,255"
// By class name for the usual land-cover names (water blue, tree dark green, unknown
// magenta, ...), else by index.
std::string class_colour_text(const std::string& name, size_t index);

// Adds the styles to an open GeoPackage (creating `layer_styles` as QGIS does when it is
// missing). Throws Error(Output) naming `path`.
void add_layer_styles(GDALDataset* ds, const std::vector<LayerStyle>& styles,
                      const std::string& path);
// Opens the GeoPackage at `path` for update and adds the styles.
void add_layer_styles(const std::string& path, const std::vector<LayerStyle>& styles);

// The default styles of the GeoPackages heatcover writes.
std::vector<LayerStyle> grid_styles(const std::string& layer = "cells");
std::vector<LayerStyle> classes_styles(const std::vector<std::string>& class_names,
                                       const std::string& layer = "classes");
std::vector<LayerStyle> suggestions_styles(const std::string& layer = "suggestions");
// export -o x.gpkg: routes, waypoints, no_fly, cells (those present).
std::vector<LayerStyle> export_gpkg_styles(const std::vector<int>& uavs, bool with_no_fly, bool with_cells);

// heat.tif -> heat.qml (the name QGIS looks for) and heat.class.qml.
std::string raster_qml_path(const std::string& raster_path);
std::string class_qml_path(const std::string& raster_path);
// Writes heat.qml (and heat.class.qml when the raster has class names) beside a heat
// raster, each atomically. Nothing for "-". Without overwrite an existing style file is
// kept (the raster is written before its styles; a command must not fail after it).
void write_heat_styles(const std::string& raster_path, const std::vector<std::string>& class_names,
                       bool overwrite);

}  // namespace heatcover::out
