#pragma once
// Rasters written as files at test time (GeoTIFF through GDAL), for tests that run the
// binary on them; /vsimem/ rasters for library tests are in SyntheticRaster.hpp.
#include <string>
#include <vector>

namespace heatcover::test {

// Synthetic rasters, made with GDAL at test time.
struct RasterSpec {
  int width = 100, height = 100, bands = 3;
  std::string type = "Byte";                     // GDAL data type name
  std::vector<double> geotransform = {792988, 5, 0, 2050382, 0, -5};  // over the Haiti sample
  std::string srs = "EPSG:32618";               // "" = none
  bool has_nodata = false;
  double nodata = 0;
  double fill = 100;                             // every pixel
  bool set_geotransform = true;
  std::vector<std::string> options;              // creation options
};
void make_raster(const std::string& path, const RasterSpec& spec);

// A heat raster (Float32 band 1, no-data -1) with one value per cell, row-major.
void make_heat(const std::string& path, int rows, int cols, const std::vector<float>& heat,
               const std::vector<double>& geotransform = {792988, 40, 0, 2050382, 0, -40},
               const std::string& srs = "EPSG:32618");
// A valid heat raster over the Haiti sample with a simple pattern.
void make_good_heat(const std::string& path, int rows = 20, int cols = 20);

void write_text(const std::string& path, const std::string& text);

}  // namespace heatcover::test
