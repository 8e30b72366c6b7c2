#pragma once
// The cells of a heat raster with what the routes did to them, for the cells layers
// (GeoPackage export, KML, mission record).
#include <array>
#include <string>
#include <utility>
#include <vector>

#include "export/RoutesGeoJson.hpp"
#include "geo/HeatRaster.hpp"

namespace heatcover::out {

struct CellInfo {
  int row = 0, col = 0;
  double heat = 0;
  double reward = 0;          // r = 10 if heat == 1 else 10 heat - 2
  std::string class_name;     // "" when the raster has no class band
  int covered_by = 0;         // UAV that covered it (launch or cover waypoint); 0 = none
  // Cell outline in WGS84 lon/lat, closed (5 points).
  std::array<std::pair<double, double>, 5> ring{};
};

// Every cell with data (or only the covered ones). Throws Error(Crs) when the grid CRS
// cannot be transformed to WGS84.
std::vector<CellInfo> cells_from_heat(const geo::HeatRaster& heat, const RoutesDocument& routes,
                                      bool only_covered);

}  // namespace heatcover::out
