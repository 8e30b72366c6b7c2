#pragma once
// routes.geojson: the contract between plan, export, the mission record and independent
// checkers (README "routes.geojson"). RFC 7946, WGS84 lon/lat. Per UAV one LineString
// Feature and one Point Feature per waypoint.
#include <string>
#include <vector>

namespace heatcover::out {

struct RoutePoint {
  int uav = 1;          // 1-based
  int seq = 0;          // 0-based within the UAV
  int row = 0, col = 0;
  double lon = 0, lat = 0;
  std::string kind;     // "launch" | "cover" | "transit"
  double reward = 0;
  double cum_length_m = 0;
  double eta_s = 0;
};

struct UavRoute {
  int uav = 1;
  std::string algorithm;
  double length_m = 0;
  double endurance_m = 0;    // length budget (0 when the budget is a duration)
  double endurance_s = 0;    // time budget (0 when the budget is a length)
  double reward = 0;
  int covered_cells = 0;
  double duration_s = 0;
  std::vector<RoutePoint> points;
};

struct RoutesDocument {
  std::string algorithm;
  double total_reward = 0;
  double cover_rate = 0;      // sigma
  double total_length_m = 0;
  double cell_size_m = 40;
  double speed_mps = 15;
  double hover_s = 2;
  double altitude_m = 40;
  bool return_to_launch = false;
  std::vector<UavRoute> uavs;
  // No-fly zones as WGS84 rings (outer ring first), exported as geofence exclusions.
  std::vector<std::vector<std::vector<std::pair<double, double>>>> no_fly;
};

struct RoutesWriteOptions {
  std::string stage = "plan";
  bool overwrite = false;
};

// Writes atomically ("-" = stdout).
void write_routes_geojson(const RoutesDocument& doc, const std::string& path,
                          const RoutesWriteOptions& options);
// Reads a routes file written by write_routes_geojson ("-" = stdin); throws Error naming
// the file and the feature that is wrong.
RoutesDocument read_routes_geojson(const std::string& path, const std::string& stage = "export");

}  // namespace heatcover::out
