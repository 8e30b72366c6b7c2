#pragma once
// routes.geojson: the contract between plan, export, the mission record and independent
// checkers (docs/routes-geojson.md). RFC 7946, WGS84 lon/lat. Per UAV one LineString
// Feature and one Point Feature per waypoint.
#include <string>
#include <utility>
#include <vector>

namespace heatcover::out {

struct RoutePoint {
  int uav = 1;          // 1-based
  int sortie = 1;       // 1-based (--sorties); files without it: 1
  int seq = 0;          // 0-based within the UAV
  int row = 0, col = 0;
  double lon = 0, lat = 0;
  std::string kind;     // "launch" | "cover" | "transit"
  double reward = 0;
  double cum_length_m = 0;
  double eta_s = 0;
  // ---- wind and launch spacing (--wind): the ground speed of the leg arriving here; < 0 = not written.
  double ground_speed_mps = -1;
  // ---- detection (--pod, --sweep-width, --subject; docs/detection.md): -1 = not written.
  double pod = -1;      // this pass's POD (cover and launch waypoints)
  double pod_cum = -1;  // the cell's cumulative POD after this pass (earlier passes in eta order, --covered)
};

// One route line: one sortie of one UAV (--sorties K gives K lines per UAV).
struct UavRoute {
  int uav = 1;
  int sortie = 1;            // 1-based; start_s is this sortie's take-off
  std::string algorithm;
  double length_m = 0;
  double endurance_m = 0;    // length budget (0 when the budget is a duration)
  double endurance_s = 0;    // time budget (0 when the budget is a length)
  double reserve_m = 0;      // kept back from endurance_m (--reserve), 0 with a time budget
  double reserve_s = 0;      // kept back from endurance_s, 0 with a length budget
  std::string site;          // the launch site's `name` (launch file), empty without one
  double farthest_m = 0;     // the largest ground distance of a waypoint from the launch
  double layer_m = 0;        // altitude above the fleet's altitude_m (--altitude-step layers)
  double start_s = 0;        // take-off on the mission clock (--stagger); etas include it
  double reward = 0;
  int covered_cells = 0;
  double duration_s = 0;
  // ---- wind and launch spacing; < 0 = not written.
  double flight_time_s = -1;         // --wind: take-off to landing in that wind, the return included
  double worst_wind_from_deg = -1;   // --wind: the direction a wind of that speed makes this flight longest
  double land_s = -1;                // --stagger: landing on the mission clock
  double hold_s = -1;                // --stagger: hold at the layer before landing (arrival spacing)
  // ---- detection: E and POS this route adds (-1 = not written).
  double expected_reward = -1;
  double pos = -1;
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
  std::string vehicle;        // the flight-time model's profile name (empty: not recorded)
  // Smallest horizontal distance between two UAVs on one altitude layer at one time
  // (plan/Separation.hpp); negative when no two UAVs share a layer while airborne.
  double min_separation_m = -1;
  // One entry per UAV and sortie, UAV-major (uav 1 sortie 1, uav 1 sortie 2, ..., uav 2 ...).
  std::vector<UavRoute> uavs;
  // --sorties K (1: the members below are not written) and --turnaround.
  int sorties = 1;
  double turnaround_s = 0;
  // The day from the first take-off to the last landing, R per sortie (index 0 = sortie 1,
  // the whole fleet's) and R collected (eta_s) by 25, 50, 75 and 100% of the day.
  double day_s = 0;
  std::vector<double> reward_by_sortie;
  std::vector<double> reward_by_time;
  // ---- detection (docs/detection.md): written only when `detection.model` is not empty.
  struct Detection {
    std::string model;          // "pod" | "sweep_width"; empty = no detection model
    double pod = -1;            // model pod
    double sweep_width_m = -1;  // model sweep_width, one width
    std::vector<std::pair<std::string, double>> sweep_width_by_class;  // model sweep_width, per class
    std::string subject = "many";  // "many" | "one"
  } detection;
  double expected_reward = -1;  // E of the plan's passes
  double pos = -1;              // POS of the plan's passes (subject one)
  // No-fly zones as WGS84 rings (outer ring first), exported as geofence exclusions.
  std::vector<std::vector<std::vector<std::pair<double, double>>>> no_fly;
  // ---- wind and launch spacing: top level "wind" {"speed_mps", "from_deg"} or
  // {"speed_mps", "worst_case": true}; wind_speed_mps < 0 = not written.
  double wind_speed_mps = -1;
  double wind_from_deg = 0;
  bool wind_worst_case = false;

  // ---- ship branch: the heatcover that wrote the file (top level `heatcover_version`,
  // always written). "" = this build's version_string() (core/Version.hpp); a file read
  // back keeps its own ("" for files written before the member existed).
  std::string heatcover_version;
};

struct RoutesWriteOptions {
  bool overwrite = false;
};

// Writes atomically ("-" = stdout).
void write_routes_geojson(const RoutesDocument& doc, const std::string& path,
                          const RoutesWriteOptions& options);
// The same into temp_path, a temporary file the caller commits (an export's -of geojson copy);
// errors name path.
void write_routes_geojson_to(const RoutesDocument& doc, const std::string& temp_path, const std::string& path);
// Reads a routes file written by write_routes_geojson ("-" = stdin); throws Error naming
// the file and the feature that is wrong.
RoutesDocument read_routes_geojson(const std::string& path);

}  // namespace heatcover::out
