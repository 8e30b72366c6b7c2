// Waypoint ceilings: thinning collinear waypoints into straight legs, then splitting into
// consecutive missions (export/WaypointCeiling.hpp).
#include "export/WaypointCeiling.hpp"

#include <cmath>

#include "core/Error.hpp"

namespace heatcover::out {
namespace {

constexpr double kPi = 3.14159265358979323846;
constexpr double kEarthRadius_m = 6371008.8;

struct Xy {
  double x = 0, y = 0;
};

// Local metres around the launch (equirectangular: centimetres over a mission's few km).
std::vector<Xy> local_metres(const std::vector<RoutePoint>& pts) {
  std::vector<Xy> xy;
  if (pts.empty()) return xy;
  const double lat0 = pts.front().lat, lon0 = pts.front().lon;
  const double k = kEarthRadius_m * kPi / 180.0;
  for (const auto& p : pts) xy.push_back({(p.lon - lon0) * k * std::cos(lat0 * kPi / 180.0), (p.lat - lat0) * k});
  return xy;
}

double dist(const Xy& a, const Xy& b) { return std::hypot(b.x - a.x, b.y - a.y); }

class Thinner {
 public:
  Thinner(const UavRoute& route, double tol_m, bool camera) : pts_(route.points), xy_(local_metres(pts_)), tol_(tol_m), camera_(camera) {}

  // True when the straight leg a -> b flies over every waypoint strictly between them, in
  // order (and, with the camera, at one spacing so distance-triggered photos fall on them).
  bool leg_covers(size_t a, size_t b) const {
    const double len = dist(xy_[a], xy_[b]);
    if (len <= tol_) return false;
    const double ux = (xy_[b].x - xy_[a].x) / len, uy = (xy_[b].y - xy_[a].y) / len;
    const double step = dist(xy_[a], xy_[a + 1]);
    double last_t = 0;
    for (size_t k = a + 1; k < b; ++k) {
      if (!droppable(k)) return false;
      const double dx = xy_[k].x - xy_[a].x, dy = xy_[k].y - xy_[a].y;
      const double t = dx * ux + dy * uy;
      if (std::abs(dx * uy - dy * ux) > tol_ || t <= last_t + tol_ || t >= len - tol_) return false;
      last_t = t;
    }
    if (camera_)
      for (size_t k = a + 1; k <= b; ++k)
        if (std::abs(dist(xy_[k - 1], xy_[k]) - step) > tol_) return false;
    return true;
  }

  bool droppable(size_t k) const { return pts_[k].kind != "launch"; }

  // Kept indices and the photo spacing of the leg leaving each.
  void run(std::vector<size_t>& kept, std::vector<double>& spacing) const {
    const size_t n = pts_.size();
    kept = {0};
    spacing = {0};
    size_t anchor = 0;
    auto close_leg = [&](size_t end) {
      if (camera_ && end > anchor + 1) spacing.back() = dist(xy_[anchor], xy_[anchor + 1]);
      kept.push_back(end);
      spacing.push_back(0);
      anchor = end;
    };
    for (size_t j = 1; j + 1 < n; ++j)
      if (!(droppable(j) && leg_covers(anchor, j + 1))) close_leg(j);
    if (n > 1) close_leg(n - 1);
  }

 private:
  const std::vector<RoutePoint>& pts_;
  std::vector<Xy> xy_;
  double tol_;
  bool camera_;
};

}  // namespace

CeilingPlan plan_waypoint_ceiling(const UavRoute& route, const RoutesDocument& routes, int max_waypoints,
                                  bool camera, bool amsl) {
  if (max_waypoints < 2) fail(ExitCode::Usage, "", "--max-waypoints must be 2 or more");
  CeilingPlan plan;
  const size_t n = route.points.size();
  plan.route_waypoints = plan.thinned_waypoints = n;
  std::vector<size_t> kept;
  std::vector<double> spacing;
  if (n <= static_cast<size_t>(max_waypoints) || amsl) {
    for (size_t i = 0; i < n; ++i) kept.push_back(i), spacing.push_back(0);
  } else {
    Thinner(route, kCollinearTolerance * routes.cell_size_m, camera).run(kept, spacing);
    plan.thinned_waypoints = kept.size();
  }
  const size_t cap = static_cast<size_t>(max_waypoints);
  if (kept.size() <= cap) {
    plan.parts.push_back(MissionPart{kept, spacing, false, true});
    return plan;
  }
  for (size_t start = 0; start + 1 < kept.size();) {
    const size_t end = std::min(start + cap - 1, kept.size() - 1);
    MissionPart part;
    part.points.assign(kept.begin() + static_cast<long>(start), kept.begin() + static_cast<long>(end) + 1);
    part.photo_spacing_m.assign(spacing.begin() + static_cast<long>(start), spacing.begin() + static_cast<long>(end) + 1);
    part.photo_spacing_m.back() = 0;  // the leg leaving the last waypoint belongs to the next part
    part.continues = start > 0;
    part.last = end == kept.size() - 1;
    plan.parts.push_back(std::move(part));
    start = end;
  }
  return plan;
}

PartMission part_mission(const UavMission& m, const UavRoute& route, const MissionPart& part) {
  // The route's waypoints as the .plan holds them: one NAV_WAYPOINT per route point, in
  // order, an image capture right after it with --camera.
  std::vector<PartWaypoint> all;
  for (size_t i = 0; i < m.items.size(); ++i) {
    const MissionItem& it = m.items[i];
    if (it.command != mav::kCmdWaypoint) continue;
    PartWaypoint w;
    w.lat = it.params[4];
    w.lon = it.params[5];
    w.height_m = m.amsl ? std::round((it.params[6] - m.home_alt_amsl_m) * 100) / 100 : it.params[6];
    w.hold_s = it.params[0];
    w.photo = i + 1 < m.items.size() && m.items[i + 1].command == mav::kCmdImageStartCapture;
    all.push_back(w);
  }
  if (all.size() != route.points.size())
    fail(ExitCode::Internal, "", "UAV " + std::to_string(route.uav) + ": the mission items do not match the route");
  PartMission pm;
  pm.speed_mps = m.speed_mps;
  pm.altitude_m = m.altitude_m;
  for (size_t k = 0; k < part.points.size(); ++k) {
    const size_t i = part.points[k];
    PartWaypoint w = all.at(i);
    w.seq = route.points[i].seq;
    w.kind = route.points[i].kind;
    w.photo_spacing_m = part.photo_spacing_m.at(k);
    if (k == 0 && part.continues) w.hold_s = 0, w.photo = false;  // held and photographed at the end of the previous part
    pm.waypoints.push_back(w);
  }
  const int end = m.items.back().command;
  pm.finish = !part.last                             ? PartFinish::Hover
              : end == mav::kCmdReturnToLaunch       ? PartFinish::GoHome
              : end == mav::kCmdLand                 ? PartFinish::Land
                                                     : PartFinish::Hover;
  return pm;
}

std::vector<std::string> part_file_names(const std::string& stem, const std::string& ext, size_t parts) {
  if (parts <= 1) return {stem + "." + ext};
  std::vector<std::string> names;
  for (size_t k = 1; k <= parts; ++k) names.push_back(stem + "-part" + std::to_string(k) + "." + ext);
  return names;
}

std::string ceiling_notice(const UavRoute& route, int sorties, const CeilingPlan& plan, int max_waypoints,
                           const std::string& app) {
  if (plan.route_waypoints <= static_cast<size_t>(max_waypoints)) return "";
  std::string s = "UAV " + std::to_string(route.uav) + (sorties > 1 ? " sortie " + std::to_string(route.sortie) : "") +
                  ": " + std::to_string(plan.route_waypoints) + " waypoints, over " + app + "'s " +
                  std::to_string(max_waypoints);
  if (plan.thinned_waypoints < plan.route_waypoints)
    s += ": " + std::to_string(plan.thinned_waypoints) + " after merging straight legs (every cell still flown over)";
  if (plan.parts.size() > 1)
    s += (plan.thinned_waypoints < plan.route_waypoints ? ", " : ": ") + std::string("flown as ") +
         std::to_string(plan.parts.size()) + " consecutive missions -part1..-part" + std::to_string(plan.parts.size()) +
         " (each starts where the previous one ended, hovering: load the next one in the air)";
  return s;
}

}  // namespace heatcover::out
