#pragma once
// Heat from an existing land-cover raster (e.g. ESA WorldCover): the land-cover raster is
// warped (nearest neighbour, so codes stay codes) onto a k x k sub-grid of every cell of
// the cell grid, the codes inside each cell are reduced (majority, heat-weighted mean or
// max) and mapped to heat by a table. No training needed.
#include <string>

#include "classify/HeatProfile.hpp"
#include "core/Progress.hpp"
#include "geo/CellGrid.hpp"
#include "geo/HeatRaster.hpp"

namespace heatcover::classify {

enum class Reduce { Majority, Mean, Max };
Reduce parse_reduce(const std::string& text);  // throws Error(Usage)
const char* reduce_name(Reduce r);

struct LandCoverOptions {
  Reduce reduce = Reduce::Majority;
  double min_valid_fraction = 0.5;  // cells with fewer valid samples get no-data
  int samples_per_cell = 0;         // k; 0 = from the land-cover pixel size (1..16)
};

// Heat raster on grid from the land-cover raster at path. Throws Error(Input) when it
// cannot be read, Error(Data) when it holds codes that are not in the table (listed),
// Error(Crs) when it cannot be warped to the grid CRS.
geo::HeatRaster heat_from_landcover(const std::string& path, const geo::CellGrid& grid,
                                    const LandCoverTable& table, const LandCoverOptions& options,
                                    const ProgressFn& progress = no_progress());

}  // namespace heatcover::classify
