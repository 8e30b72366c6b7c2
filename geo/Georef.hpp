#pragma once
// The checks every raster input goes through: a north-up geotransform with square-ish
// positive pixels and a CRS. Rotated and south-up images are rejected with a hint
// (gdalwarp makes them north-up) rather than silently mis-gridded.
#include <gdal_priv.h>
#include <ogr_spatialref.h>

#include <array>
#include <string>

namespace heatcover::geo {

struct Georef {
  std::array<double, 6> gt{};
  OGRSpatialReference srs;  // traditional GIS axis order
};

// Throws Error(Data) naming path when the raster is empty, has no geotransform,
// a rotated or south-up one, or no CRS.
Georef checked_georef(GDALDataset& ds, const std::string& path);

}  // namespace heatcover::geo
