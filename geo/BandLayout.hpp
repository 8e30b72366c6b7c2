#pragma once
// How the bands of an image are used: which are colour bands (everything but alpha),
// which colour band is red, green, blue, NIR or gray, and how validity is known.
// Shared by describe_raster (what `info` reports) and CellPixelReader (what is read).
#include <gdal_priv.h>

#include <string>
#include <vector>

#include "geo/Raster.hpp"

namespace heatcover::geo {

struct BandLayout {
  std::vector<int> colour_bands;  // 1-based GDAL band numbers, alpha excluded
  int alpha_band = 0;             // 1-based, 0 when there is none
  BandRoles roles;                // 0-based indices into colour_bands (alpha: GDAL band - 1)
  std::string roles_reason;       // "colour interpretation", "untagged: 4 bands as R,G,B,NIR"...
  std::string mask_kind;          // "alpha band 4", "no-data value 0", "all pixels valid", ...
};

BandLayout band_layout(GDALDataset& ds);

// Factor that maps the image's values to [0, 1]: 1/255 for Byte, 1/(2^NBITS-1) when the
// band declares NBITS, otherwise 1/max of the colour bands (approximate statistics).
double value_scale(GDALDataset& ds, const BandLayout& layout);

}  // namespace heatcover::geo
