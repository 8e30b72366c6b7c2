#pragma once
// Vector layers for tests (labels, launch sites, no-fly zones, empty layers to style),
// written with OGR in any driver and CRS: geometries are given as WKT in one CRS and
// written in the layer's, so a test says what it means in grid coordinates and gets the
// file an analyst would have (a GeoPackage in Web Mercator, RFC 7946 GeoJSON, ...).
#include <ogr_core.h>
#include <ogr_spatialref.h>

#include <string>
#include <utility>
#include <vector>

namespace heatcover::test {

struct VectorFeature {
  std::string wkt;  // in VectorLayerSpec::geometry_srs (the layer's CRS when that is empty)
  // Field values as text (converted by OGR to the field's type); a field not named stays null.
  std::vector<std::pair<std::string, std::string>> values;
};

struct VectorLayerSpec {
  std::string driver = "GPKG";
  std::string layer = "layer";
  OGRSpatialReference srs;           // the layer's CRS (GIS axis order is set here)
  OGRSpatialReference geometry_srs;  // the CRS the WKT is in; empty: srs
  OGRwkbGeometryType type = wkbUnknown;
  std::vector<std::pair<std::string, OGRFieldType>> fields;
  std::vector<std::string> layer_options;  // NAME=VALUE (RFC7946=YES is added for GeoJSON)
};

// An EPSG CRS with the GIS axis order (x = easting or longitude).
OGRSpatialReference epsg(int code);

// Writes one layer with the features to path (replaced if it exists); throws
// std::runtime_error naming path on any OGR failure.
void write_vector(const std::string& path, const VectorLayerSpec& spec, const std::vector<VectorFeature>& features);

// A launch-site layer as --launch-file reads it: points with an integer `uavs` field, in
// layer_srs, their WKT in geometry_srs.
VectorLayerSpec launch_sites_layer(const OGRSpatialReference& layer_srs, const OGRSpatialReference& geometry_srs);

// "POLYGON ((x0 y0, x0 y1, x1 y1, x1 y0, x0 y0))" of an axis-aligned rectangle.
std::string rectangle_wkt(double x0, double y0, double x1, double y1);

}  // namespace heatcover::test
