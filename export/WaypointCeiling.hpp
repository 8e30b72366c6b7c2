#pragma once
// Waypoint ceilings of the ground-station apps (--max-waypoints; DJI Fly and Litchi take 99):
// a route with more waypoints than the ceiling is thinned first, collinear cover and transit
// waypoints merged into the straight leg that flies over them (with --camera the leg takes
// distance-triggered photos at the same spacing, so every cell keeps its photo), and only
// then split into consecutive missions of the same sortie, each starting at the waypoint
// where the previous one ended. The parts depend on the routes and the options alone (not
// on the DEM: with --amsl nothing is merged, terrain following needs every waypoint), so
// file names are known before anything is written.
//
// The waypoints of a part are then read from the UAV's MissionItems (export/MissionItems.hpp),
// the ones the .plan holds, so coordinates, heights and holds are the .plan's.
#include <string>
#include <vector>

#include "export/Export.hpp"
#include "export/MissionItems.hpp"

namespace heatcover::out {

// One consecutive mission: indices into route.points, in flying order.
struct MissionPart {
  std::vector<size_t> points;
  // Per waypoint: the photo spacing of the leg that starts there (merged legs with
  // --camera), 0 when the leg takes no distance-triggered photos.
  std::vector<double> photo_spacing_m;
  bool continues = false;  // starts where the previous part ended (no take-off, hold or photo there)
  bool last = true;        // the route's end (its finish action); earlier parts end hovering
};

struct CeilingPlan {
  std::vector<MissionPart> parts;
  size_t route_waypoints = 0;   // before thinning
  size_t thinned_waypoints = 0; // after thinning (== route_waypoints when nothing was merged)
};

// Distance from a dropped waypoint to the leg that replaces it, at most this fraction of
// the cell size (0.4 m for 40 m cells): the leg flies over the cell's centre.
constexpr double kCollinearTolerance = 0.01;

// The parts of one route under a ceiling (max_waypoints >= 2).
CeilingPlan plan_waypoint_ceiling(const UavRoute& route, const RoutesDocument& routes, int max_waypoints,
                                  bool camera, bool amsl);

// One waypoint of a part as an app flies it.
struct PartWaypoint {
  int seq = 0;                 // the route waypoint's seq
  std::string kind;
  double lat = 0, lon = 0;
  double height_m = 0;         // relative to the take-off point: the .plan's altitude (with
                               // --amsl the .plan's AMSL altitude minus the home's)
  double hold_s = 0;           // the .plan's hold (0 on a continuation's first waypoint)
  bool photo = false;          // the .plan's image capture after it
  double photo_spacing_m = 0;  // distance-triggered photos on the leg leaving it
};

enum class PartFinish { GoHome, Land, Hover };

struct PartMission {
  std::vector<PartWaypoint> waypoints;
  PartFinish finish = PartFinish::GoHome;
  double speed_mps = 15;
  double altitude_m = 40;  // the UAV's layer above the launch point (or above terrain with --amsl)
};

// The waypoints of part from the mission built for the whole route (build_uav_mission).
PartMission part_mission(const UavMission& mission, const UavRoute& route, const MissionPart& part);

// The file names of one UAV: "<stem>.<ext>" for one part, "<stem>-part<K>.<ext>" otherwise.
std::vector<std::string> part_file_names(const std::string& stem, const std::string& ext, size_t parts);

// The line that tells the operator the route was thinned or split, "" otherwise.
// app names the ceiling ("Litchi", "DJI Fly"); sorties > 1 names the sortie.
std::string ceiling_notice(const UavRoute& route, int sorties, const CeilingPlan& plan, int max_waypoints,
                           const std::string& app);

}  // namespace heatcover::out
