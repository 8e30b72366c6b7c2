#pragma once
// How many pixels per cell side the cell reader uses, and whether it reads the image
// directly (image CRS == grid CRS) or through GDAL's warper.
#include <gdal_priv.h>
#include <ogr_spatialref.h>

#include <string>

#include "geo/CellGrid.hpp"

namespace heatcover::geo {

// Cap on pixels per cell side: keeps one row of cells bounded in memory (and cells of
// very fine imagery are averaged down to this many samples per side).
constexpr int kMaxPixelsPerCell = 128;

struct PixelSampling {
  bool same_crs = true;
  double native_x = 1, native_y = 1;  // image pixels per cell side (grid units / pixel size)
  int ppc = 1;                        // samples per cell side actually read
};

// grid_srs: the grid CRS (from grid.crs_wkt). Uses GDALSuggestedWarpOutput2 to get the
// image's native resolution in the grid CRS when the CRSs differ.
PixelSampling plan_sampling(GDALDataset& ds, const OGRSpatialReference& image_srs,
                            const OGRSpatialReference& grid_srs, const CellGrid& grid,
                            const std::string& path);

}  // namespace heatcover::geo
