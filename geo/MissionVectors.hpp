#pragma once
// Mission vectors: no-fly zones and launch sites from any OGR layer in any CRS.
//
// No-fly zones: every polygon of every layer is transformed to the grid CRS and burnt
// onto the cell grid with ALL_TOUCHED (GDALRasterizeGeometries), so every cell the
// polygon touches is blocked. Because a polygon then lies inside the union of its
// blocked cells, a straight segment that touches no blocked cell (HeatGraph::segment_clear)
// cannot cross the polygon. The polygons are kept in WGS84 for exported geofences.
//
// Launch sites: every point of the first layer, in WGS84 lon/lat, with an optional
// integer field `uavs` (default 1) giving how many UAVs start there.
#include <cstdint>
#include <string>
#include <utility>
#include <vector>

#include "geo/CellGrid.hpp"

namespace heatcover::geo {

struct NoFlyZones {
  std::vector<uint8_t> blocked;  // rows x cols, row-major; 1 = no-fly cell
  int polygons = 0;              // polygons read (parts of multipolygons counted)
  long long blocked_cells = 0;
  std::vector<std::string> wgs84_wkt;  // each polygon in WGS84 (lon/lat), as WKT
};

// Throws Error: Input (cannot open), Data (no polygon in the file, a feature without
// geometry is skipped), Crs (no transformation to the grid CRS). A layer without a CRS
// is taken as WGS84 (GeoJSON's rule).
NoFlyZones read_no_fly(const std::string& path, const CellGrid& grid);

// The largest fleet heatcover plans for (`--uavs` and a launch file's `uavs` sum alike).
constexpr int kMaxUavs = 10000;

struct LaunchSite {
  double lon = 0, lat = 0;
  int uavs = 1;
  std::string name;  // optional field 'name' (empty when absent)
};

// Throws Error: Input, Data (no point, non-point geometry, `uavs` not a whole number from 1
// to kMaxUavs, or the sites' total above kMaxUavs), Crs.
std::vector<LaunchSite> read_launch_file(const std::string& path);


// One lon/lat per UAV: each site repeated `uavs` times, in file order.
std::vector<std::pair<double, double>> launch_points_per_uav(const std::vector<LaunchSite>& sites);

}  // namespace heatcover::geo
