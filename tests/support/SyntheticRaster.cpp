#include "support/SyntheticRaster.hpp"

#include <cpl_string.h>

#include <ogr_spatialref.h>

#include <stdexcept>

#include "geo/Gdal.hpp"

namespace heatcover::test {

std::string write_raster(const SyntheticRaster& r) {
  geo::init_gdal();
  GDALDriver* drv = GetGDALDriverManager()->GetDriverByName("GTiff");
  CPLStringList opts;
  for (const auto& o : r.creation_options) opts.AddString(o.c_str());
  geo::DatasetPtr ds(drv->Create(r.path.c_str(), r.width, r.height, r.bands, r.type, opts.List()));
  if (!ds) throw std::runtime_error("cannot create " + r.path);
  if (r.set_geotransform) {
    std::array<double, 6> gt = r.gt;
    ds->SetGeoTransform(gt.data());
  }
  if (!r.srs.empty()) {
    OGRSpatialReference s;
    s.SetFromUserInput(r.srs.c_str());
    ds->SetSpatialRef(&s);
  }
  std::vector<double> line(r.width);
  for (int b = 0; b < r.bands; ++b) {
    GDALRasterBand* band = ds->GetRasterBand(b + 1);
    if (b < static_cast<int>(r.colour.size())) band->SetColorInterpretation(r.colour[b]);
    if (r.has_nodata) band->SetNoDataValue(r.nodata);
    for (int y = 0; y < r.height; ++y) {
      for (int x = 0; x < r.width; ++x) line[x] = r.value(b, x, y);
      if (band->RasterIO(GF_Write, 0, y, r.width, 1, line.data(), r.width, 1, GDT_Float64, 0, 0,
                         nullptr) != CE_None)
        throw std::runtime_error("cannot write " + r.path);
    }
  }
  return r.path;
}

void remove_raster(const std::string& path) { VSIUnlink(path.c_str()); }

}  // namespace heatcover::test
