#pragma once
// Synthetic inputs for the tests of export/ and of the commands that export: a heat raster on a UTM grid near Port-au-Prince
// and routes over it whose waypoints are the exact cell centres (as plan writes them).
#include <string>

#include "export/RoutesGeoJson.hpp"
#include "geo/HeatRaster.hpp"

namespace heatcover::test {

// rows x cols cells of 40 m in EPSG:32618; heat varies by cell; one no-data corner cell.
geo::HeatRaster sample_heat(int rows = 12, int cols = 15);

// uavs routes over heat: UAV k starts at row 2k, col 1 and sweeps right along its row,
// then one diagonal step down; every other step is "transit" over a covered cell.
out::RoutesDocument sample_routes(const geo::HeatRaster& heat, int uavs = 2);

// Writes heat to dir/heat.tif and routes to dir/routes.geojson; returns dir.
std::string write_sample_inputs(const std::string& dir, int uavs = 2);

// Runs check-outputs (tests/tools/check-outputs, a copy of the shared tool) on path; returns
// its exit code, output in *log.
int check_outputs(const std::string& path, std::string* log = nullptr);

// The copy of a real ground-station sample file in tests/data/gcs-samples.
std::string gcs_sample(const std::string& name);

}  // namespace heatcover::test
