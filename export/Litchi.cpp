// Litchi mission CSV writer (`export -of litchi`): the header Litchi's Mission Hub imports
// and exports, one row per waypoint; altitudes relative to the take-off point
// (altitudemode 0), within Litchi's -200..500 m.
#include <algorithm>
#include <cmath>
#include <cstdio>

#include "core/Error.hpp"
#include "core/Log.hpp"
#include "export/Writers.hpp"

namespace heatcover::out {
namespace {

constexpr int kActions = 15;  // actiontype1/actionparam1 .. actiontype15/actionparam15
constexpr double kPi = 3.14159265358979323846;

// Initial great-circle bearing a -> b, degrees clockwise from north in [0, 360).
double bearing_deg(const PartWaypoint& a, const PartWaypoint& b) {
  const double p1 = a.lat * kPi / 180, p2 = b.lat * kPi / 180, dl = (b.lon - a.lon) * kPi / 180;
  const double y = std::sin(dl) * std::cos(p2);
  const double x = std::cos(p1) * std::sin(p2) - std::sin(p1) * std::cos(p2) * std::cos(dl);
  const double d = std::atan2(y, x) * 180 / kPi;
  return d < 0 ? d + 360 : d;
}

}  // namespace

std::string litchi_header() {
  std::string h = "latitude,longitude,altitude(m),heading(deg),curvesize(m),rotationdir,gimbalmode,gimbalpitchangle";
  for (int i = 1; i <= kActions; ++i) h += ",actiontype" + std::to_string(i) + ",actionparam" + std::to_string(i);
  return h + ",altitudemode,speed(m/s),poi_latitude,poi_longitude,poi_altitude(m),poi_altitudemode,"
             "photo_timeinterval,photo_distinterval";
}

std::string litchi_csv_text(const PartMission& m, int uav) {
  const double speed = std::min(m.speed_mps, kLitchiMaxSpeed_mps);
  if (speed < m.speed_mps)
    log_warning("UAV " + std::to_string(uav) + ": Litchi flies waypoint missions at most 15 m/s; the CSV asks 15 m/s");
  std::string out = litchi_header() + "\n";
  const size_t n = m.waypoints.size();
  for (size_t i = 0; i < n; ++i) {
    const PartWaypoint& w = m.waypoints[i];
    if (!(w.height_m >= kLitchiMinAltitude_m && w.height_m <= kLitchiMaxAltitude_m))
      fail(ExitCode::Data, "",
           "UAV " + std::to_string(uav) + " waypoint " + std::to_string(w.seq) + ": altitude " + std::to_string(w.height_m) +
               " m above the take-off point is outside Litchi's -200..500 m");
    const double heading = n < 2 ? 0 : (i + 1 < n ? bearing_deg(w, m.waypoints[i + 1]) : bearing_deg(m.waypoints[i - 1], w));
    char buf[256];
    // curvesize 0 (straight legs, stop at the waypoint), rotationdir 0, gimbal left to the pilot.
    std::snprintf(buf, sizeof buf, "%.8f,%.8f,%.2f,%.1f,0,0,0,0", w.lat, w.lon, w.height_m, heading);
    std::string row = buf;
    int used = 0;
    auto action = [&](int type, double param) {
      std::snprintf(buf, sizeof buf, ",%d,%.0f", type, param);
      row += buf;
      ++used;
    };
    if (w.photo) action(1, 0);                            // take photo
    if (w.hold_s > 0) action(0, std::round(w.hold_s * 1000));  // stay for (ms)
    while (used < kActions) action(-1, 0);
    std::snprintf(buf, sizeof buf, ",0,%.2f,0,0,0,0,-1,%.2f", speed, w.photo_spacing_m > 0 ? w.photo_spacing_m : -1.0);
    out += row + buf + "\n";
  }
  return out;
}

}  // namespace heatcover::out
