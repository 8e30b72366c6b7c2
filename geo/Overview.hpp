#pragma once
// Which resolution of the image the cell reader reads. Statistics and features use ppc x ppc
// samples per cell side (geo/PixelSampling.hpp, capped by --max-pixels-per-cell); an image
// with overviews (a Cloud-Optimized GeoTIFF has them inside) is read from the coarsest
// overview that still has at least ppc pixels per cell side on both axes, so a 40 m cell
// of 0.25 m imagery read at 32 samples per side reads the overview of 1/4 of the pixels
// per side (1.25 m pixels: 32 per cell) instead of 160 x 160 full-resolution pixels.
//
// heatcover chooses the level itself (GDAL open option OVERVIEW_LEVEL=<k> only, or NONE)
// instead of leaving it to RasterIO: GDAL 3.6 picks, for a read whose buffer is smaller
// than its window, an overview up to 1.2 times coarser than the buffer asks for (fewer
// samples per cell than --max-pixels-per-cell), and its choice depends on the GDAL version.
// The same level serves every window, so a shard reads the pixels the one-shot run reads.
#include <gdal_priv.h>

#include <string>
#include <vector>

#include "geo/PixelSampling.hpp"

namespace heatcover::geo {

struct OverviewChoice {
  int level = -1;        // -1: full resolution
  int count = 0;         // overviews of band 1
  double factor_x = 1, factor_y = 1;  // full-resolution pixels per pixel of the level
};

// The coarsest overview of ds (band 1) with native_x / factor_x >= ppc and
// native_y / factor_y >= ppc; level -1 when none qualifies or ds has none.
OverviewChoice choose_overview(GDALDataset& ds, const PixelSampling& sampling);

// GDAL open options that make a dataset read exactly this choice (empty without overviews).
std::vector<std::string> overview_open_options(const OverviewChoice& choice);

}  // namespace heatcover::geo
