#pragma once
// Ground elevation from any GDAL raster (SRTM GeoTIFF, VRT, ...), sampled at WGS84
// points transformed into the DEM's own CRS, bilinear between pixel centres.
#include <string>

#include "geo/Gdal.hpp"

namespace heatcover::out {

class DemSampler {
 public:
  // Throws Error(Input) when the file cannot be read, Error(Data) when it has no
  // georeferencing, Error(Crs) when it has no CRS.
  explicit DemSampler(const std::string& path);
  // Elevation in metres at lon/lat (WGS84). Throws Error(Data) naming the DEM and the
  // point when the point is outside the raster or on no-data.
  double elevation_m(double lon, double lat) const;
  const std::string& path() const { return path_; }

 private:
  std::string path_;
  geo::DatasetPtr ds_;
  geo::TransformPtr to_dem_;
  double inv_gt_[6]{};
  int width_ = 0, height_ = 0;
  bool has_nodata_ = false;
  double nodata_ = 0;
};

}  // namespace heatcover::out
