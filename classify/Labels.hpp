#pragma once
// Hand labels: any OGR vector layer (GeoPackage, GeoJSON, Shapefile, KML...) in any CRS,
// with points, lines or polygons and a class field. A cell is labelled by a point inside
// it, a line that crosses it (roads drawn as lines, OSM ways) or a polygon that covers at
// least half of it (min_cover). Cells that two labels give
// different classes are dropped with a warning. With a class map (--class-map) the class
// comes from the map's rules over the layer's attributes instead of one class field.
#include <string>
#include <vector>

#include "classify/Footprints.hpp"
#include "classify/HeatProfile.hpp"
#include "geo/CellGrid.hpp"

namespace heatcover::classify {

struct LabelOptions {
  std::string class_field = "class";
  std::string class_map;     // --class-map MAP.csv (classify/ClassMap.hpp); replaces class_field
  std::string layer;         // layer name; empty = the first layer
  double min_cover = 0.5;    // share of a cell a polygon must cover
  FootprintOptions footprints;  // --footprints: the building-footprint rule (classify/Footprints.hpp)
};

struct CellLabels {
  std::vector<int> cell_class;   // rows*cols; profile class index, -1 = unlabelled
  // rows*cols; the polygon that labels the cell (its feature's number in reading order, from
  // 0), -1 for cells labelled by points or lines and for unlabelled cells. Two adjacent
  // polygons of one class are two labelled regions (classify's region folds).
  std::vector<int> cell_area;
  int features = 0;              // features read
  int features_outside = 0;      // features touching no cell of the grid
  int features_without_class = 0;
  int conflicting_cells = 0;     // cells dropped because labels disagreed
  FootprintCounts footprints;    // with LabelOptions::footprints: what the rule kept and dropped
  int labelled_cells() const;
};

// Reads the labels and assigns them to the cells of grid. Throws Error(Input) when the
// file cannot be read, Error(Data) when the class field is missing (the message lists the
// fields), a class is not in the profile (lists the known classes), or no label falls
// inside the grid, the class map is invalid (file and line named) or none of its fields is in
// the layer; Error(Crs) when the labels cannot be transformed to the grid CRS.
CellLabels read_labels(const std::string& path, const geo::CellGrid& grid,
                       const HeatProfile& profile, const LabelOptions& options);

}  // namespace heatcover::classify
