#include "export/MissionItems.hpp"

#include <limits>

#include "core/Error.hpp"
#include "export/Dem.hpp"

namespace heatcover::out {

double effective_altitude_m(const RoutesDocument& r, const ExportOptions& o) {
  return o.altitude_m ? *o.altitude_m : r.altitude_m;
}
double effective_speed_mps(const RoutesDocument& r, const ExportOptions& o) {
  return o.speed_mps ? *o.speed_mps : r.speed_mps;
}
double effective_hover_s(const RoutesDocument& r, const ExportOptions& o) {
  return o.hover_s ? *o.hover_s : r.hover_s;
}

bool return_budgeted(const UavRoute& route, const RoutesDocument& routes) {
  if (!routes.return_to_launch || route.points.empty()) return false;
  const RoutePoint& a = route.points.front();
  const RoutePoint& b = route.points.back();
  return a.row == b.row && a.col == b.col;
}

MissionEnd effective_end(const UavRoute& route, const RoutesDocument& routes, const ExportOptions& options) {
  const bool budgeted = return_budgeted(route, routes);
  if (!options.end) return budgeted ? MissionEnd::Rtl : MissionEnd::Land;
  if (*options.end == MissionEnd::Rtl && !budgeted)
    fail(ExitCode::Usage, "",
         "--end rtl: UAV " + std::to_string(route.uav) +
             "'s route does not end at its launch with the way back budgeted (planned with --no-return); "
             "use --end land or --end loiter, or plan with the return");
  return *options.end;
}

double hold_time_s(const std::string& kind, double hover_s) {
  return kind == "transit" ? 0.0 : hover_s;
}

std::vector<const UavRoute*> selected_uavs(const RoutesDocument& routes, const ExportOptions& options) {
  std::vector<const UavRoute*> out;
  for (const auto& u : routes.uavs)
    if (options.uav == 0 || u.uav == options.uav) out.push_back(&u);
  if (options.uav != 0 && out.empty()) {
    std::string have;
    for (const auto& u : routes.uavs) have += (have.empty() ? "" : ", ") + std::to_string(u.uav);
    fail(ExitCode::Usage, "",
         "--uav " + std::to_string(options.uav) + ": no such UAV in the routes (UAVs: " + have + ")");
  }
  return out;
}

UavMission build_uav_mission(const UavRoute& route, const RoutesDocument& routes,
                             const ExportOptions& options, const DemSampler* dem) {
  if (route.points.empty())
    fail(ExitCode::Data, "", "UAV " + std::to_string(route.uav) + " has no waypoints");
  if (options.amsl && !dem) fail(ExitCode::Usage, "", "--amsl needs --dem FILE");
  UavMission m;
  m.uav = route.uav;
  m.altitude_m = effective_altitude_m(routes, options) + route.layer_m;
  m.speed_mps = effective_speed_mps(routes, options);
  m.hover_s = effective_hover_s(routes, options);
  m.amsl = options.amsl;
  // Home = the launch waypoint (seq 0, the start cell's centre).
  m.home_lat = route.points.front().lat;
  m.home_lon = route.points.front().lon;
  m.home_alt_amsl_m = dem ? std::round(dem->elevation_m(m.home_lon, m.home_lat) * 100) / 100 : 0.0;
  const int frame = m.amsl ? mav::kFrameGlobal : mav::kFrameGlobalRelative;
  // Centimetres are plenty for an altitude and keep the files free of float noise.
  auto altitude_at = [&](double lon, double lat) {
    return std::round((m.amsl ? dem->elevation_m(lon, lat) + m.altitude_m : m.altitude_m) * 100) / 100;
  };
  const double unset = std::numeric_limits<double>::quiet_NaN();

  MissionItem takeoff;
  takeoff.command = mav::kCmdTakeoff;
  takeoff.frame = frame;
  takeoff.params = {0, 0, 0, unset, m.home_lat, m.home_lon, altitude_at(m.home_lon, m.home_lat)};
  m.items.push_back(takeoff);

  MissionItem speed;
  speed.command = mav::kCmdChangeSpeed;
  speed.frame = mav::kFrameMission;
  speed.params = {1, m.speed_mps, -1, 0, 0, 0, 0};  // 1 = ground speed, -1 = throttle unchanged
  m.items.push_back(speed);

  for (const auto& p : route.points) {
    MissionItem wp;
    wp.command = mav::kCmdWaypoint;
    wp.frame = frame;
    // hold, acceptance radius (0 = autopilot default), pass radius, yaw (unset = keep heading)
    wp.params = {hold_time_s(p.kind, m.hover_s), 0, 0, unset, p.lat, p.lon, altitude_at(p.lon, p.lat)};
    m.items.push_back(wp);
    if (options.camera_trigger && p.kind != "transit") {
      MissionItem shot;
      shot.command = mav::kCmdImageStartCapture;
      shot.frame = mav::kFrameMission;
      shot.params = {0, 0, 1, unset, unset, unset, unset};  // all cameras, no interval, one image
      m.items.push_back(shot);
    }
  }

  const MissionEnd end = effective_end(route, routes, options);
  MissionItem last;
  if (end == MissionEnd::Rtl) {
    last.command = mav::kCmdReturnToLaunch;
    last.frame = mav::kFrameMission;
  } else {
    const RoutePoint& p = route.points.back();
    last.frame = frame;
    if (end == MissionEnd::Land)  // abort altitude, precision land off, -, yaw unset
      last.command = mav::kCmdLand, last.params = {0, 0, 0, unset, p.lat, p.lon, 0};
    else  // -, -, radius (0 = autopilot default), yaw unset
      last.command = mav::kCmdLoiterUnlimited, last.params = {0, 0, 0, unset, p.lat, p.lon, altitude_at(p.lon, p.lat)};
  }
  m.items.push_back(last);
  return m;
}

}  // namespace heatcover::out
