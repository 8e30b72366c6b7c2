// The range checks of geo::GridOptions and geo::PixelReadOptions (geo/Raster.hpp): every
// library caller gets the errors the command line gives.
#include <cmath>

#include "core/Error.hpp"
#include "core/Units.hpp"
#include "geo/PixelSampling.hpp"
#include "geo/Raster.hpp"

namespace heatcover::geo {

void validate(const GridOptions& o) {
  const double m = o.cell_size_m;
  if (!(m > 0) || !std::isfinite(m))
    fail(ExitCode::Usage, "", "--cell-size must be positive, got " + format_length(m));
  // A search cell is what one UAV pass sees; beyond 10 km it is a unit typo (10km for 10m),
  // and the cell corners leave the grid CRS's area of use.
  if (m > kMaxCellSizeM)
    fail(ExitCode::Usage, "", "--cell-size " + format_length(m) + " is more than 10 km; cells are search cells (default 40m)");
}

void validate(const PixelReadOptions& o) {
  if (o.max_pixels_per_cell < 0 || o.max_pixels_per_cell > kMaxPixelsPerCell)
    fail(ExitCode::Usage, "", "--max-pixels-per-cell must be from 1 to 128, or 0 for the default");
  if (o.src_nodata && !std::isfinite(*o.src_nodata))
    fail(ExitCode::Usage, "", "--src-nodata must be a finite number");
}

}  // namespace heatcover::geo
