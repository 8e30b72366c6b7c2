#pragma once
// --classes-out: the cell grid with the classification, for QGIS. One polygon per cell
// with row, col, class, class_index, heat, reward (the paper's r), labelled (the cell was
// a training label), valid_fraction and confidence (calibrated probability of the class;
// class `unknown` marks cells whose features no label resembles). GeoJSON is written in WGS84 (RFC 7946), other
// formats (GeoPackage, Shapefile, FlatGeobuf...) keep the grid CRS.
#include <cstdint>
#include <string>
#include <vector>

#include "geo/CellGrid.hpp"

namespace heatcover::classify {

// The layer name of --classes-out (and run's classes.gpkg); tile's cell grid is `cells`.
inline constexpr const char* kClassesLayerName = "classes";

struct CellClasses {
  geo::CellGrid grid;
  std::vector<std::string> class_names;
  std::vector<uint8_t> class_index;   // rows*cols, 255 = no data
  std::vector<float> heat;            // rows*cols, -1 = no data
  std::vector<uint8_t> labelled;      // rows*cols
  std::vector<float> valid_fraction;  // rows*cols
  std::vector<float> confidence;      // rows*cols or empty; -1 = no data (field `confidence`)
};

struct ClassesLayerOptions {
  std::string format;  // OGR driver name; empty = from the extension (.gpkg, .geojson, .shp, .fgb)
  bool overwrite = false;
  std::vector<std::string> creation_options;
};

// The OGR driver for a path ("-" = GeoJSON on stdout). Throws Error(Usage).
std::string classes_driver_for(const std::string& path, const std::string& format);

// Writes atomically. Throws Error(Output).
void write_cell_classes(const CellClasses& cells, const std::string& path, const ClassesLayerOptions& options);
// Writes to temp_path (an AtomicOutput's temporary file, committed by the caller together
// with the other outputs); path decides the format and names the target in errors.
void write_cell_classes_to(const CellClasses& cells, const std::string& temp_path,
                           const std::string& path, const ClassesLayerOptions& options);

}  // namespace heatcover::classify
