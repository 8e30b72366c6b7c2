#pragma once
// Opens a vector file a user gives (flown tracks, UAV positions): anything OGR reads; a
// .csv is read with its lon/lat columns as points (lon, longitude, lng, x / lat, latitude,
// y; WGS84 unless the file says otherwise). Throws Error(Input) naming the file.
#include <string>

#include "geo/Gdal.hpp"

namespace heatcover::pipeline {

geo::DatasetPtr open_vector_input(const std::string& path);

}  // namespace heatcover::pipeline
