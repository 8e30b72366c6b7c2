#pragma once
// The ground-station mission of one UAV as MAVLink mission items, built once and written
// by both the QGroundControl .plan writer and the QGC WPL 110 .waypoints writer, so the
// two files always hold the same items.
//
//   takeoff (22) at the launch point to the altitude
//   change speed (178): ground speed = --speed
//   one waypoint (16) per route waypoint (launch included), hold = --hover on launch and
//     cover waypoints, 0 on transit; with --camera each launch and cover waypoint is followed
//     by an image capture (2000: camera 0, interval 0, one image), taken during the hold
//   the end (--end): return to launch (20) when the return was budgeted (the default for
//     such routes: the last waypoint is then the launch), else land (21, the default) or
//     loiter (17) at the last waypoint; never an unbudgeted return
//
// Altitudes: relative to the launch point (frame 3, GLOBAL_RELATIVE_ALT) by default;
// with --amsl, DEM elevation at each waypoint + altitude (frame 0, GLOBAL = AMSL).
#include <array>
#include <cmath>
#include <string>
#include <vector>

#include "export/Export.hpp"

namespace heatcover::out {

namespace mav {
constexpr int kCmdWaypoint = 16;
constexpr int kCmdLoiterUnlimited = 17;
constexpr int kCmdReturnToLaunch = 20;
constexpr int kCmdLand = 21;
constexpr int kCmdTakeoff = 22;
constexpr int kCmdChangeSpeed = 178;
constexpr int kCmdImageStartCapture = 2000;
constexpr int kFrameGlobal = 0;          // altitude AMSL
constexpr int kFrameMission = 2;         // no position
constexpr int kFrameGlobalRelative = 3;  // altitude above home
constexpr int kAutopilotArduPilot = 3;   // MAV_AUTOPILOT_ARDUPILOTMEGA
constexpr int kAutopilotPx4 = 12;        // MAV_AUTOPILOT_PX4
constexpr int kTypeQuadrotor = 2;        // MAV_TYPE_QUADROTOR (multirotor)
}  // namespace mav

struct MissionItem {
  int command = 0;
  int frame = mav::kFrameMission;
  // MAVLink param1..7; NaN means "unset" (written as null in .plan, 0 in .waypoints).
  std::array<double, 7> params{0, 0, 0, 0, 0, 0, 0};
  bool has_position() const { return frame != mav::kFrameMission; }
};

struct UavMission {
  int uav = 1;
  double home_lat = 0, home_lon = 0;
  double home_alt_amsl_m = 0;   // DEM at the launch point, 0 without a DEM
  bool amsl = false;            // waypoint altitudes are AMSL (frame 0), else relative (3)
  double altitude_m = 40;       // the flight altitude asked for (relative, or above terrain)
  double speed_mps = 15;
  double hover_s = 2;
  std::vector<MissionItem> items;
};

// Builds the mission of one UAV. dem may be null (then home altitude is 0 and amsl must be
// false). Throws Error(Data) when a waypoint falls outside the DEM or on its no-data.
class DemSampler;
UavMission build_uav_mission(const UavRoute& route, const RoutesDocument& routes,
                             const ExportOptions& options, const DemSampler* dem);

// The UAV routes selected by options.uav (all when 0); throws Error(Usage) when the UAV
// is not in the routes file.
std::vector<const UavRoute*> selected_uavs(const RoutesDocument& routes, const ExportOptions& options);

// Effective flight parameters (option if given, else the routes file's).
double effective_altitude_m(const RoutesDocument& routes, const ExportOptions& options);
double effective_speed_mps(const RoutesDocument& routes, const ExportOptions& options);
double effective_hover_s(const RoutesDocument& routes, const ExportOptions& options);

// True when the route was planned with the return budgeted and ends at its launch cell.
bool return_budgeted(const UavRoute& route, const RoutesDocument& routes);
// options.end, or its default for the route; throws Error(Usage) for rtl on an open route.
MissionEnd effective_end(const UavRoute& route, const RoutesDocument& routes, const ExportOptions& options);

// Hold time of a waypoint of this kind.
double hold_time_s(const std::string& kind, double hover_s);

}  // namespace heatcover::out
