#pragma once
// Per-cell statistics over the valid samples of a cell (tile writes them; classify can
// use them as features): valid fraction and, per colour band, mean and standard
// deviation in the image's units.
#include <vector>

#include "geo/Raster.hpp"

namespace heatcover::geo {

struct CellStats {
  double valid_fraction = 0;   // valid samples / ppc^2
  long long valid_count = 0;
  std::vector<double> mean;    // per colour band; empty when valid_count == 0
  std::vector<double> stddev;  // population standard deviation
};

CellStats cell_stats(const CellRowPixels& pixels, int col);

}  // namespace heatcover::geo
