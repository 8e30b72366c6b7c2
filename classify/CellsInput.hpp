#pragma once
// --cells: reuse the cell grid written by `heatcover tile` (GeoPackage in the grid CRS, or
// RFC 7946 GeoJSON in WGS84). The grid is rebuilt from the cells' row/col fields and their
// polygons. For a layer in geographic coordinates the grid CRS is the one heatcover would
// choose for the image (image_grid), and a rebuilt grid within 0.5 m of image_grid's
// origin and 1 mm of its cell size snaps to it (GeoJSON keeps coordinates to about 1 cm).
#include <string>

#include "geo/CellGrid.hpp"

namespace heatcover::classify {

// Throws Error(Input) when unreadable, Error(Data) when the layer has no row/col fields
// or its cells are not a regular square grid.
geo::CellGrid read_cell_grid(const std::string& path, const geo::CellGrid& image_grid);

}  // namespace heatcover::classify
