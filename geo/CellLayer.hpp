#pragma once
// Writes a cell grid as a polygon layer (one square per cell) with the fields every cell
// layer of heatcover carries -- row, col, center_x, center_y (grid CRS), lon, lat (WGS84
// centre) -- plus any per-cell fields the caller declares (tile: valid_fraction and band
// statistics; classify: class, heat, ...). GeoPackage and other formats keep the grid CRS;
// GeoJSON is RFC 7946 (WGS84 lon/lat, no crs member). Written atomically.
#include <memory>
#include <string>
#include <variant>
#include <vector>

#include "geo/CellGrid.hpp"

class OGRPolygon;

namespace heatcover::geo {

// The square of cell (row, col) in the grid CRS, its exterior ring counter-clockwise
// (RFC 7946 right-hand rule): top-left, bottom-left, bottom-right, top-right.
std::unique_ptr<OGRPolygon> cell_polygon(const CellGrid& grid, int row, int col);

struct CellFieldDef {
  enum class Type { Integer, Real, String };
  std::string name;
  Type type = Type::Real;
};

// std::monostate = null (e.g. the mean of a cell without valid pixels).
using CellValue = std::variant<std::monostate, long long, double, std::string>;

struct CellLayerOptions {
  std::string path;                            // .gpkg, .geojson/.json, ..., "-" = GeoJSON on stdout
  std::string format;                          // -of: OGR driver name or extension; empty = from path
  std::vector<std::string> creation_options;   // -co NAME=VALUE: layer creation options
  std::string layer_name = "cells";
  bool overwrite = false;
};

// The OGR driver for a path/format pair ("GPKG", "GeoJSON", ...); throws Error(Usage).
std::string cell_layer_driver(const std::string& path, const std::string& format);

class CellLayerWriter {
 public:
  // Checks the target (exists without overwrite -> Error(Output)) and creates the
  // layer in a temporary file; nothing appears at path before commit().
  CellLayerWriter(const CellLayerOptions& options, const CellGrid& grid,
                  std::vector<CellFieldDef> extra_fields);
  ~CellLayerWriter();
  CellLayerWriter(const CellLayerWriter&) = delete;
  CellLayerWriter& operator=(const CellLayerWriter&) = delete;

  // extra has one value per declared extra field, in order.
  void write_cell(int row, int col, const std::vector<CellValue>& extra);
  // Closes the dataset and renames it into place (or copies it to stdout).
  void commit();

  const std::string& driver() const;
  bool is_wgs84() const;  // true when geometries are written in WGS84 (GeoJSON)
  long long cells_written() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace heatcover::geo
