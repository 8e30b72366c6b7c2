#pragma once
// --cells: reuse the cell grid written by `heatcover tile` (GeoPackage in the grid CRS, or
// RFC 7946 GeoJSON in WGS84). The grid is rebuilt from the cells' row/col fields and their
// polygons; for a layer in geographic coordinates the grid CRS is the one heatcover would
// choose for the image (fallback_crs_wkt), so the rebuilt cells are the tile's cells.
#include <string>

#include "geo/CellGrid.hpp"

namespace heatcover::classify {

// Throws Error(Input) when unreadable, Error(Data) when the layer has no row/col fields
// or its cells are not a regular square grid.
geo::CellGrid read_cell_grid(const std::string& path, const std::string& fallback_crs_wkt,
                             const std::string& stage = "classify");

}  // namespace heatcover::classify
