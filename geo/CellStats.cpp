#include "geo/CellStats.hpp"

#include <cmath>

namespace heatcover::geo {

CellStats cell_stats(const CellRowPixels& px, int col) {
  CellStats s;
  const int ppc = px.ppc;
  for (int y = 0; y < ppc; ++y)
    for (int x = 0; x < ppc; ++x) s.valid_count += px.is_valid(col, y, x) ? 1 : 0;
  s.valid_fraction = ppc > 0 ? static_cast<double>(s.valid_count) / (double(ppc) * ppc) : 0;
  if (s.valid_count == 0) return s;
  s.mean.assign(px.bands, 0);
  s.stddev.assign(px.bands, 0);
  for (int b = 0; b < px.bands; ++b) {
    // Two passes (mean, then squared deviations): exact enough for 16-bit and float data.
    double sum = 0;
    for (int y = 0; y < ppc; ++y)
      for (int x = 0; x < ppc; ++x)
        if (px.is_valid(col, y, x)) sum += px.value(b, col, y, x);
    const double mean = sum / s.valid_count;
    double sq = 0;
    for (int y = 0; y < ppc; ++y)
      for (int x = 0; x < ppc; ++x)
        if (px.is_valid(col, y, x)) {
          const double d = px.value(b, col, y, x) - mean;
          sq += d * d;
        }
    s.mean[b] = mean;
    s.stddev[b] = std::sqrt(sq / s.valid_count);
  }
  return s;
}

}  // namespace heatcover::geo
