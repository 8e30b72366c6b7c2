#include "export/Dem.hpp"

#include <algorithm>
#include <cmath>
#include <sstream>

#include "core/Error.hpp"
#include "core/ErrorContext.hpp"

namespace heatcover::out {

DemSampler::DemSampler(const std::string& path)
    : path_(path) {
  const DefaultStage stage("export");
  ds_ = geo::open_raster(path);
  if (ds_->GetRasterCount() < 1) fail(ExitCode::Data, path, "DEM has no raster band");
  double gt[6];
  if (ds_->GetGeoTransform(gt) != CE_None)
    fail(ExitCode::Data, path, "DEM has no georeferencing (no geotransform)");
  if (!GDALInvGeoTransform(gt, inv_gt_))
    fail(ExitCode::Data, path, "DEM geotransform cannot be inverted");
  const OGRSpatialReference* srs = ds_->GetSpatialRef();
  if (!srs || srs->IsEmpty()) fail(ExitCode::Crs, path, "DEM has no CRS");
  OGRSpatialReference dem_srs(*srs);
  dem_srs.SetAxisMappingStrategy(OAMS_TRADITIONAL_GIS_ORDER);
  to_dem_ = geo::make_transform(geo::wgs84(), dem_srs);
  width_ = ds_->GetRasterXSize();
  height_ = ds_->GetRasterYSize();
  int ok = 0;
  nodata_ = ds_->GetRasterBand(1)->GetNoDataValue(&ok);
  has_nodata_ = ok != 0;
}

double DemSampler::elevation_m(double lon, double lat) const {
  std::ostringstream where;
  where.precision(9);
  where << lon << "," << lat;
  double x = lon, y = lat;
  if (!to_dem_->Transform(1, &x, &y))
    fail(ExitCode::Crs, path_, "cannot transform " + where.str() + " into the DEM's CRS");
  const double px = inv_gt_[0] + x * inv_gt_[1] + y * inv_gt_[2];
  const double py = inv_gt_[3] + x * inv_gt_[4] + y * inv_gt_[5];
  if (!(px >= 0 && py >= 0 && px <= width_ && py <= height_))
    fail(ExitCode::Data, path_, "point " + where.str() + " is outside the DEM");
  // Bilinear between the centres of the 2x2 pixels around the point (clamped at edges).
  const double fx = std::clamp(px - 0.5, 0.0, static_cast<double>(width_ - 1));
  const double fy = std::clamp(py - 0.5, 0.0, static_cast<double>(height_ - 1));
  const int x0 = static_cast<int>(std::floor(fx)), y0 = static_cast<int>(std::floor(fy));
  const int x1 = std::min(x0 + 1, width_ - 1), y1 = std::min(y0 + 1, height_ - 1);
  const int w = x1 - x0 + 1, h = y1 - y0 + 1;
  double v[4] = {0, 0, 0, 0};
  if (ds_->GetRasterBand(1)->RasterIO(GF_Read, x0, y0, w, h, v, w, h, GDT_Float64, 0, 0) != CE_None)
    fail(ExitCode::Input, path_, "cannot read DEM at " + where.str() + ": " + geo::last_gdal_error());
  auto at = [&](int i, int j) { return v[std::min(j, h - 1) * w + std::min(i, w - 1)]; };
  const double ax = fx - x0, ay = fy - y0;
  const double corners[4] = {at(0, 0), at(1, 0), at(0, 1), at(1, 1)};
  for (double c : corners)
    if (!std::isfinite(c) || (has_nodata_ && c == nodata_))
      fail(ExitCode::Data, path_, "no elevation (no-data) at " + where.str());
  return (1 - ay) * ((1 - ax) * corners[0] + ax * corners[1]) +
         ay * ((1 - ax) * corners[2] + ax * corners[3]);
}

}  // namespace heatcover::out
