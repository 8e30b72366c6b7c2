#include "geo/Overview.hpp"

namespace heatcover::geo {

OverviewChoice choose_overview(GDALDataset& ds, const PixelSampling& s) {
  OverviewChoice c;
  if (ds.GetRasterCount() < 1) return c;
  GDALRasterBand* band = ds.GetRasterBand(1);
  c.count = band->GetOverviewCount();
  const double w = ds.GetRasterXSize(), h = ds.GetRasterYSize();
  const double need = s.ppc - 1e-9;
  for (int k = 0; k < c.count; ++k) {
    GDALRasterBand* ov = band->GetOverview(k);
    if (!ov || ov->GetXSize() < 1 || ov->GetYSize() < 1) continue;
    const double fx = w / ov->GetXSize(), fy = h / ov->GetYSize();
    if (s.native_x / fx >= need && s.native_y / fy >= need && fx * fy > c.factor_x * c.factor_y) {
      c.level = k;
      c.factor_x = fx;
      c.factor_y = fy;
    }
  }
  return c;
}

std::vector<std::string> overview_open_options(const OverviewChoice& c) {
  if (c.count == 0) return {};
  if (c.level < 0) return {"OVERVIEW_LEVEL=NONE"};
  return {"OVERVIEW_LEVEL=" + std::to_string(c.level) + " only"};
}

}  // namespace heatcover::geo
