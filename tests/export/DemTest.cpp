// DEM sampling: points are transformed into the DEM's own CRS and interpolated bilinearly
// between pixel centres; outside and no-data are errors naming the DEM.
#include "export/Dem.hpp"

#include <gtest/gtest.h>

#include "core/Error.hpp"
#include "geo/Gdal.hpp"

using namespace heatcover;

namespace {

// A geographic DEM (EPSG:4326) in /vsimem/ with z = 1000 * lon + 2000 * lat + offset, so
// that bilinear interpolation is exact; one no-data pixel.
std::string make_dem(const std::string& name) {
  geo::init_gdal();
  const std::string path = "/vsimem/" + name + ".tif";
  GDALDriver* drv = GetGDALDriverManager()->GetDriverByName("GTiff");
  geo::DatasetPtr ds(drv->Create(path.c_str(), 100, 100, 1, GDT_Float64, nullptr));
  const double gt[6] = {-72.40, 0.001, 0, 18.60, 0, -0.001};
  ds->SetGeoTransform(const_cast<double*>(gt));
  OGRSpatialReference s;
  s.importFromEPSG(4326);
  ds->SetSpatialRef(&s);
  std::vector<double> z(100 * 100);
  for (int r = 0; r < 100; ++r)
    for (int c = 0; c < 100; ++c) {
      const double lon = gt[0] + (c + 0.5) * gt[1], lat = gt[3] + (r + 0.5) * gt[5];
      z[r * 100 + c] = 1000 * (lon + 72.40) + 2000 * (lat - 18.50) + 300;
    }
  z[50 * 100 + 50] = -9999;
  ds->GetRasterBand(1)->SetNoDataValue(-9999);
  EXPECT_EQ(ds->GetRasterBand(1)->RasterIO(GF_Write, 0, 0, 100, 100, z.data(), 100, 100, GDT_Float64, 0, 0), CE_None);
  return path;
}

TEST(Dem, BilinearInTheDemCrs) {
  const out::DemSampler dem(make_dem("dem1"));
  for (double lon : {-72.395, -72.3712, -72.3333})
    for (double lat : {18.58, 18.5555, 18.52}) {
      const double expected = 1000 * (lon + 72.40) + 2000 * (lat - 18.50) + 300;
      EXPECT_NEAR(dem.elevation_m(lon, lat), expected, 1e-6) << lon << "," << lat;
    }
}

TEST(Dem, OutsideAndNoDataAreDataErrors) {
  const std::string path = make_dem("dem2");
  const out::DemSampler dem(path);
  for (auto [lon, lat] : {std::pair{-72.5, 18.55}, std::pair{-72.3495, 18.5495}}) {
    try {
      dem.elevation_m(lon, lat);
      FAIL() << lon << "," << lat;
    } catch (const Error& e) {
      EXPECT_EQ(e.code(), ExitCode::Data);
      EXPECT_NE(std::string(e.what()).find(path), std::string::npos);
    }
  }
}

TEST(Dem, UnreadableFile) {
  try {
    out::DemSampler dem("/nonexistent/dem.tif");
    FAIL();
  } catch (const Error& e) {
    EXPECT_EQ(e.code(), ExitCode::Input);
  }
}

}  // namespace
