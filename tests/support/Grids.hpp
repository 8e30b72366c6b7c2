#pragma once
// Cell grids and in-memory heat rasters in UTM zone 18N (EPSG:32618, the CRS of the bundled
// Haiti sample), for library tests that need a georeferenced grid but no file.
#include <ogr_spatialref.h>

#include <string>
#include <vector>

#include "geo/CellGrid.hpp"
#include "geo/HeatRaster.hpp"

namespace heatcover::test {

// EPSG:32618 with the GIS axis order (x = easting, y = northing).
OGRSpatialReference utm18n();
// Its WKT (WKT1 as GDAL exports by default, or WKT2).
std::string utm18n_wkt(bool wkt2 = false);

// rows x cols cells of cell_size_m in UTM 18N; (origin_x, origin_y) is the top-left corner.
// The default origin lies near Port-au-Prince, south-west of the bundled sample.
geo::CellGrid utm_grid(int rows, int cols, double origin_x = 780000, double origin_y = 2040000,
                       double cell_size_m = 40, bool wkt2 = false);

// A heat raster on `grid` with one value per cell, row-major (geo::kHeatNoData for none).
geo::HeatRaster heat_on_grid(const geo::CellGrid& grid, std::vector<float> heat);

}  // namespace heatcover::test
