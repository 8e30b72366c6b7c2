#pragma once
// The JSON document `heatcover info` prints (CPLJSONObject): what heatcover will do with
// an image. Band numbers in it are GDAL's 1-based band numbers.
#include <string>

#include "geo/Raster.hpp"

namespace heatcover::geo {

std::string raster_info_json(const RasterInfo& info);

}  // namespace heatcover::geo
