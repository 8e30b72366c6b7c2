// Waypoint ceilings (--max-waypoints): a 400-waypoint route under Litchi's 99 is thinned
// (straight legs merged) and then split into consecutive missions; every file is under the
// ceiling, each starts where the previous ended, every waypoint is one of the .plan's, and
// every cell of the route is still flown over (and photographed with --camera).
#include <cpl_json.h>
#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <sstream>

#include "core/Error.hpp"
#include "export/Export.hpp"
#include "export/WaypointCeiling.hpp"
#include "geo/Gdal.hpp"
#include "support/TestSupport.hpp"

using namespace heatcover;
using namespace heatcover::out;

namespace {

constexpr double kLat0 = 18.5, kLon0 = -72.2, kMPerDeg = 111320.0;
constexpr double kPi = 3.14159265358979323846;

struct En {
  double e, n;
};
En en(double lat, double lon) { return {(lon - kLon0) * kMPerDeg * std::cos(kLat0 * kPi / 180), (lat - kLat0) * kMPerDeg}; }

// 400 waypoints 40 m apart: five straight serpentine rows of 40 cells (the launch first),
// then a 200-step staircase (right, down, right, ...) where no three waypoints line up.
RoutesDocument long_route() {
  RoutesDocument d;
  d.cell_size_m = 40;
  UavRoute u;
  std::vector<std::pair<int, int>> cells;  // col, row
  for (int r = 0; r < 5; ++r)
    for (int i = 0; i < 40; ++i) cells.push_back({r % 2 == 0 ? i : 39 - i, r});
  int c = cells.back().first, r = cells.back().second;
  for (int i = 0; i < 200; ++i) (i % 2 == 0 ? c : r) += 1, cells.push_back({c, r});
  for (size_t i = 0; i < cells.size(); ++i) {
    RoutePoint p;
    p.seq = static_cast<int>(i);
    p.col = cells[i].first;
    p.row = cells[i].second;
    p.lat = kLat0 - 40.0 * p.row / kMPerDeg;
    p.lon = kLon0 + 40.0 * p.col / (kMPerDeg * std::cos(kLat0 * kPi / 180));
    p.kind = i == 0 ? "launch" : (i % 7 == 3 ? "transit" : "cover");
    u.points.push_back(p);
  }
  d.uavs.push_back(u);
  return d;
}

std::vector<std::vector<std::string>> read_csv(const std::string& path) {
  std::ifstream in(path);
  std::vector<std::vector<std::string>> rows;
  std::string line;
  while (std::getline(in, line)) {
    std::vector<std::string> f;
    std::stringstream ss(line);
    std::string cell;
    while (std::getline(ss, cell, ',')) f.push_back(cell);
    rows.push_back(f);
  }
  return rows;
}

// Distance from p to the segment a-b, metres; *along = distance from a along it.
double to_segment(En p, En a, En b, double* along) {
  const double len = std::hypot(b.e - a.e, b.n - a.n);
  double t = ((p.e - a.e) * (b.e - a.e) + (p.n - a.n) * (b.n - a.n)) / (len * len);
  t = std::max(0.0, std::min(1.0, t));
  *along = t * len;
  return std::hypot(a.e + t * (b.e - a.e) - p.e, a.n + t * (b.n - a.n) - p.n);
}

TEST(WaypointCeiling, FourHundredWaypointsUnder99AreThinnedThenSplitAndEveryCellIsStillFlownOver) {
  geo::init_gdal();
  const RoutesDocument routes = long_route();
  const std::string dir = test::temp_dir("ceiling");
  ExportOptions o;
  o.camera_trigger = true;
  o.max_waypoints = 99;
  const auto files = export_routes(routes, dir + "/long.csv", o);
  ExportOptions plan_options = o;
  plan_options.max_waypoints.reset();  // .plan files have no ceiling
  const auto plan = export_routes(routes, dir + "/long.plan", plan_options);
  // Thinned to about 210 waypoints (the rows' ends and the staircase), then 3 missions.
  ASSERT_EQ(files.size(), 3u);
  EXPECT_EQ(files[0], dir + "/long-uav1-part1.csv");
  CPLJSONDocument doc;
  ASSERT_TRUE(doc.Load(plan.at(0)));
  std::vector<En> plan_wp;
  for (const auto& item : doc.GetRoot().GetArray("mission/items"))
    if (item.GetInteger("command") == 16) plan_wp.push_back(en(item.GetArray("params")[4].ToDouble(), item.GetArray("params")[5].ToDouble()));
  ASSERT_EQ(plan_wp.size(), 400u);

  struct Leg {
    En a, b;
    double photo_every_m;
  };
  std::vector<Leg> legs;
  std::vector<std::string> previous_last;
  size_t plan_at = 0, total = 0;
  for (const auto& f : files) {
    const auto rows = read_csv(f);
    ASSERT_GE(rows.size(), 3u);
    EXPECT_LE(rows.size() - 1, 99u) << f;  // under the ceiling
    total += rows.size() - 1;
    if (!previous_last.empty()) {  // starts where the previous mission ended
      EXPECT_EQ(rows[1][0], previous_last[0]) << f;
      EXPECT_EQ(rows[1][1], previous_last[1]) << f;
    }
    previous_last = rows.back();
    for (size_t i = 1; i < rows.size(); ++i) {
      const En p = en(std::stod(rows[i][0]), std::stod(rows[i][1]));
      // One of the .plan's waypoints, in the .plan's order.
      while (plan_at < plan_wp.size() && std::hypot(plan_wp[plan_at].e - p.e, plan_wp[plan_at].n - p.n) > 0.01) ++plan_at;
      ASSERT_LT(plan_at, plan_wp.size()) << f << " row " << i;
      if (i + 1 < rows.size())
        legs.push_back({p, en(std::stod(rows[i + 1][0]), std::stod(rows[i + 1][1])), std::stod(rows[i].back())});
    }
  }
  EXPECT_LT(total, 400u);
  // Every waypoint of the route lies on a leg (within 1% of a cell) and, being a cover
  // waypoint dropped from a leg, a distance-triggered photo is taken within 10% of a cell of
  // it (this test's metres and the writer's differ by 0.1%: 1.6 m over a 40-cell leg).
  for (size_t i = 0; i < routes.uavs[0].points.size(); ++i) {
    const RoutePoint& rp = routes.uavs[0].points[i];
    const En p = en(rp.lat, rp.lon);
    bool seen = false, photographed = rp.kind != "cover";
    for (const auto& leg : legs) {
      double along = 0;
      if (to_segment(p, leg.a, leg.b, &along) > 0.4) continue;
      seen = true;
      const bool at_end = along < 0.4 || std::abs(along - std::hypot(leg.b.e - leg.a.e, leg.b.n - leg.a.n)) < 0.4;
      if (at_end || (leg.photo_every_m > 0 && std::abs(along / leg.photo_every_m - std::round(along / leg.photo_every_m)) * leg.photo_every_m < 4))
        photographed = true;
    }
    EXPECT_TRUE(seen) << "waypoint " << i;
    EXPECT_TRUE(photographed) << "waypoint " << i;
  }
}

TEST(WaypointCeiling, OneUavsSplitRouteIsNamedAfterOutAndCannotGoToStdout) {
  geo::init_gdal();
  const RoutesDocument routes = long_route();
  const std::string dir = test::temp_dir("ceiling-uav");
  ExportOptions o;
  o.uav = 1;
  o.format = "dji";
  o.dji_app = "fly";  // 99 waypoints
  EXPECT_EQ(export_routes(routes, dir + "/one.kmz", o),
            (std::vector<std::string>{dir + "/one-part1.kmz", dir + "/one-part2.kmz", dir + "/one-part3.kmz"}));
  try {
    export_routes(routes, "-", o);
    FAIL() << "three missions went to stdout";
  } catch (const Error& e) {
    EXPECT_EQ(e.code(), ExitCode::Usage);
    EXPECT_NE(std::string(e.what()).find("split into 3 missions"), std::string::npos) << e.what();
  }
  o.max_waypoints = 400;  // under the ceiling: exactly OUT
  EXPECT_EQ(export_routes(routes, dir + "/whole.kmz", o), std::vector<std::string>{dir + "/whole.kmz"});
}

TEST(WaypointCeiling, UnderTheCeilingNothingChangesAndWithAmslNothingIsMerged) {
  const RoutesDocument routes = long_route();
  const UavRoute& u = routes.uavs[0];
  const CeilingPlan same = plan_waypoint_ceiling(u, routes, 400, false, false);
  ASSERT_EQ(same.parts.size(), 1u);
  EXPECT_EQ(same.parts[0].points.size(), 400u);
  EXPECT_EQ(same.thinned_waypoints, 400u);
  EXPECT_TRUE(same.parts[0].last);
  // Terrain following keeps every waypoint: 400 waypoints in parts of 99 overlapping by one.
  const CeilingPlan amsl = plan_waypoint_ceiling(u, routes, 99, false, true);
  EXPECT_EQ(amsl.thinned_waypoints, 400u);
  ASSERT_EQ(amsl.parts.size(), 5u);  // 1 + 98 * 4 = 393 < 400 <= 1 + 98 * 5
  for (size_t k = 0; k < amsl.parts.size(); ++k) {
    EXPECT_LE(amsl.parts[k].points.size(), 99u);
    EXPECT_EQ(amsl.parts[k].continues, k > 0);
    EXPECT_EQ(amsl.parts[k].last, k + 1 == amsl.parts.size());
    if (k > 0) {
      EXPECT_EQ(amsl.parts[k].points.front(), amsl.parts[k - 1].points.back());
    }
  }
  EXPECT_EQ(amsl.parts.back().points.back(), 399u);
  // The smallest ceiling: one leg per mission.
  EXPECT_EQ(plan_waypoint_ceiling(u, routes, 2, false, true).parts.size(), 399u);
  EXPECT_THROW(plan_waypoint_ceiling(u, routes, 1, false, false), Error);
}

}  // namespace
