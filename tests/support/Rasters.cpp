#include "support/Rasters.hpp"

#include <cpl_string.h>
#include <gdal_priv.h>
#include <ogr_spatialref.h>

#include <algorithm>
#include <fstream>
#include <stdexcept>

#include "geo/Gdal.hpp"

namespace heatcover::test {

void make_raster(const std::string& path, const RasterSpec& s) {
  geo::init_gdal();
  GDALDriver* drv = GetGDALDriverManager()->GetDriverByName("GTiff");
  CPLStringList opts;
  for (const auto& o : s.options) opts.AddString(o.c_str());
  geo::DatasetPtr ds(drv->Create(path.c_str(), s.width, s.height, s.bands, GDALGetDataTypeByName(s.type.c_str()),
                                 opts.List()));
  if (!ds) throw std::runtime_error("cannot create " + path);
  if (s.set_geotransform) {
    double gt[6];
    std::copy(s.geotransform.begin(), s.geotransform.end(), gt);
    ds->SetGeoTransform(gt);
  }
  if (!s.srs.empty()) {
    OGRSpatialReference srs;
    srs.SetFromUserInput(s.srs.c_str());
    ds->SetSpatialRef(&srs);
  }
  for (int b = 1; b <= s.bands; ++b) {
    GDALRasterBand* band = ds->GetRasterBand(b);
    if (s.has_nodata) band->SetNoDataValue(s.nodata);
    if (s.fill != 0) band->Fill(s.fill);
  }
}

void make_heat(const std::string& path, int rows, int cols, const std::vector<float>& heat,
               const std::vector<double>& geotransform, const std::string& srs_text) {
  geo::init_gdal();
  GDALDriver* drv = GetGDALDriverManager()->GetDriverByName("GTiff");
  geo::DatasetPtr ds(drv->Create(path.c_str(), cols, rows, 1, GDT_Float32, nullptr));
  if (!ds) throw std::runtime_error("cannot create " + path);
  double gt[6];
  std::copy(geotransform.begin(), geotransform.end(), gt);
  ds->SetGeoTransform(gt);
  if (!srs_text.empty()) {
    OGRSpatialReference srs;
    srs.SetFromUserInput(srs_text.c_str());
    ds->SetSpatialRef(&srs);
  }
  GDALRasterBand* band = ds->GetRasterBand(1);
  band->SetNoDataValue(-1);
  std::vector<float> buf(heat);
  if (band->RasterIO(GF_Write, 0, 0, cols, rows, buf.data(), cols, rows, GDT_Float32, 0, 0) != CE_None)
    throw std::runtime_error("cannot write " + path);
}

void make_good_heat(const std::string& path, int rows, int cols) {
  std::vector<float> h(size_t(rows) * cols);
  const float levels[] = {0.2f, 0.4f, 0.6f, 0.8f, 1.0f};
  for (int r = 0; r < rows; ++r)
    for (int c = 0; c < cols; ++c) h[size_t(r) * cols + c] = levels[(r * 7 + c * 3) % 5];
  make_heat(path, rows, cols, h);
}

void write_text(const std::string& path, const std::string& text) {
  std::ofstream out(path, std::ios::binary | std::ios::trunc);
  out << text;
}

}  // namespace heatcover::test
