#pragma once
// Small rasters with known geotransforms written to GDAL's /vsimem/ for unit tests.
#include <gdal_priv.h>

#include <array>
#include <functional>
#include <string>
#include <vector>

namespace heatcover::test {

struct SyntheticRaster {
  std::string path;                   // /vsimem/... .tif
  int width = 10, height = 10, bands = 1;
  GDALDataType type = GDT_Byte;
  std::array<double, 6> gt{0, 1, 0, 0, 0, -1};
  bool set_geotransform = true;
  std::string srs = "EPSG:32633";     // empty = no CRS
  std::vector<GDALColorInterp> colour;  // per band; empty = GDAL's defaults
  std::vector<std::string> creation_options;  // e.g. PHOTOMETRIC=RGB, ALPHA=YES
  bool has_nodata = false;
  double nodata = 0;
  // value(band 0-based, x, y)
  std::function<double(int, int, int)> value = [](int, int, int) { return 100.0; };
};

// Writes the raster (GTiff in /vsimem/) and returns its path.
std::string write_raster(const SyntheticRaster& r);
void remove_raster(const std::string& path);

}  // namespace heatcover::test
