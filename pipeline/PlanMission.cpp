#include "pipeline/PlanMission.hpp"

#include <ogr_geometry.h>

#include <algorithm>
#include <limits>
#include <memory>
#include <optional>

#include <cmath>

#include "core/Cancel.hpp"
#include "core/Error.hpp"
#include "core/ErrorContext.hpp"
#include "core/Log.hpp"
#include "geo/Gdal.hpp"
#include "geo/GridCrs.hpp"
#include "geo/MissionVectors.hpp"
#include "pipeline/CoveredCells.hpp"
#include "pipeline/PlanDetection.hpp"
#include "pipeline/ResumePositions.hpp"
#include "pipeline/WindAndLaunch.hpp"
#include "plan/PlannerOptionsCheck.hpp"
#include "plan/PlannerRegistry.hpp"
#include "plan/RandomMaps.hpp"
#include "plan/Sorties.hpp"

namespace heatcover::pipeline {
namespace {

// Exported numbers to the millimetre, millisecond and thousandth of a reward point: heat is
// stored as float, so raw sums read 1996.0000004768372 in an attribute table.
double tidy(double x) { return std::round(x * 1000.0) / 1000.0; }

std::string where_uav(size_t i) { return "uav " + std::to_string(i + 1); }

// --max-range: blocks the cells farther than the range from any UAV's launch cell.
void limit_range(PlannedMission& m, const PlanOptions& o) {
  const plan::HeatGraph& g = m.graph;
  const double factor = m.fleet.uavs.front().budget.ground_factor;
  const double cell = m.heat.grid.cell_size_m;
  std::vector<plan::Cell> starts;
  for (const auto& u : m.fleet.uavs)
    if (std::find(starts.begin(), starts.end(), u.start) == starts.end()) starts.push_back(u.start);
  for (size_t a = 0; a < starts.size(); ++a)
    for (size_t b = a + 1; b < starts.size(); ++b) {
      const double d = std::hypot(starts[a].row - starts[b].row, starts[a].col - starts[b].col) * cell * factor;
      if (d > o.max_range_m)
        fail(ExitCode::Infeasible, o.heat_path,
             "--max-range " + format_length(o.max_range_m) + ": two launch sites are " + format_length(d) +
                 " apart; with several sites only cells in range of every site are planned, so the range "
                 "must cover the distance between the sites (or plan each site on its own)");
    }
  std::vector<uint8_t> blocked(size_t(g.rows()) * g.cols(), 0);
  long newly = 0;
  for (int r = 0; r < g.rows(); ++r)
    for (int c = 0; c < g.cols(); ++c) {
      const plan::Cell cell_rc{r, c};
      uint8_t& b = blocked[size_t(g.index(cell_rc))];
      b = g.blocked(cell_rc) ? 1 : 0;
      if (b) continue;
      for (const auto& s : starts)
        if (std::hypot(r - s.row, c - s.col) * cell * factor > o.max_range_m) b = 1;
      if (b && g.in_graph(cell_rc)) ++newly;
    }
  m.graph.set_blocked(blocked);
  log_info("--max-range " + format_length(o.max_range_m) + ": " + std::to_string(newly) +
                        " cells with heat beyond range are not planned");
}

// --covered: the cells searched before earn nothing (reward 0, flown over as transits).
void apply_covered(PlannedMission& m, const PlanOptions& o) {
  const geo::CellGrid& grid = m.heat.grid;
  std::vector<uint8_t> mask(size_t(grid.rows) * grid.cols, 0);
  CoverageReadOptions co;
  co.footprint_m = o.footprint_m;
  if (m.detection.active) {
    m.detection.passes_before.assign(mask.size(), 0);
    co.passes = &m.detection.passes_before;
  }
  for (const auto& src : o.covered_sources) {
    const CoveredFromSource r = mark_covered(src, grid, co, mask);
    m.covered_from.push_back({r.source, r.kind, r.cells});
    if (r.cells == 0)
      log_warning("--covered " + src + ": no cell of the heat raster (check the source's CRS and extent)");
  }
  apply_passes_before(m);
  m.precovered_cells = 0;
  if (!m.detection.certain) {
    // A detection model: earlier passes lower a cell's value by POD (plan_detection).
    for (size_t i = 0; i < mask.size(); ++i) m.precovered_cells += mask[i] && m.graph.in_graph(m.graph.cell(int(i))) ? 1 : 0;
    return;
  }
  m.graph.set_precovered(mask);
  for (int r = 0; r < m.graph.rows(); ++r)
    for (int c = 0; c < m.graph.cols(); ++c) m.precovered_cells += m.graph.precovered({r, c}) ? 1 : 0;
}

// The usable cell nearest (by centre distance) to c, or nullopt.
std::optional<plan::Cell> nearest_usable(const plan::HeatGraph& g, plan::Cell c) {
  if (g.usable(c)) return c;
  const int reach = std::max(g.rows(), g.cols());
  std::optional<plan::Cell> best;
  double best_d = 1e300;
  // Ring d holds the cells at Chebyshev distance d (Euclidean >= d): once d passes the best
  // distance found, no farther ring can hold a nearer cell.
  for (int d = 1; d <= reach && d <= best_d; ++d)
    for (int r = c.row - d; r <= c.row + d; ++r)
      for (int k = c.col - d; k <= c.col + d; ++k) {
        if (std::max(std::abs(r - c.row), std::abs(k - c.col)) != d) continue;
        const plan::Cell x{r, k};
        if (!g.usable(x)) continue;
        const double dd = std::hypot(r - c.row, k - c.col);
        if (dd < best_d) best_d = dd, best = x;
      }
  return best;
}

// --resume: the listed UAVs start where they are with what they have left and return to
// their launch cell; the others are dropped.
void apply_resume(PlannedMission& m, const PlanOptions& o) {
  const std::string& path = o.resume_path;
  const UavPositions pos = read_positions(path);
  const geo::CellGrid& grid = m.heat.grid;
  geo::TransformPtr to_grid = geo::make_transform(geo::wgs84(), geo::grid_srs(grid, o.heat_path));
  std::vector<UavPosition> order = pos.uavs;
  std::sort(order.begin(), order.end(), [](const UavPosition& a, const UavPosition& b) { return a.uav < b.uav; });
  plan::Fleet resumed;
  for (const auto& p : order) {
    const std::string who = "uav " + std::to_string(p.uav);
    if (p.uav > int(m.fleet.uavs.size()))
      fail(ExitCode::Data, path,
           who + " is not in the fleet (" + std::to_string(m.fleet.uavs.size()) + " UAVs: give the first plan's --uavs and launch options)");
    char ll[96];
    std::snprintf(ll, sizeof ll, "%.7f,%.7f", p.lon, p.lat);
    double x = p.lon, y = p.lat;
    if (!to_grid->Transform(1, &x, &y)) fail(ExitCode::Crs, path, who + ": cannot transform " + ll + " to the grid CRS");
    const auto cell = grid.cell_at(x, y);
    if (!cell) fail(ExitCode::Infeasible, path, who + " at " + ll + " is outside the heat raster");
    const auto start = nearest_usable(m.graph, {(*cell)[0], (*cell)[1]});
    if (!start) fail(ExitCode::Infeasible, path, who + ": no usable cell to start from");
    plan::Uav u = m.fleet.uavs[size_t(p.uav - 1)];
    const heatcover::Budget& e = o.endurance.size() == 1 ? o.endurance[0] : o.endurance[size_t(p.uav - 1)];
    heatcover::Budget left = e;
    if (p.endurance_left) {
      left = *p.endurance_left;
      // In the endurance's kind (a length left on a time budget at the cruise speed).
      if (left.kind != e.kind) {
        left.value = e.kind == heatcover::Budget::Kind::Length ? left.value * o.speed_mps : left.value / o.speed_mps;
        left.kind = e.kind;
      }
      if (left.value > e.value * (1 + 1e-9))
        fail(ExitCode::Data, path,
             who + ": endurance_left " +
                 (left.kind == heatcover::Budget::Kind::Length ? format_length(left.value) : format_duration(left.value)) +
                 " is more than its endurance " +
                 (e.kind == heatcover::Budget::Kind::Length ? format_length(e.value) : format_duration(e.value)));
    }
    const heatcover::Budget usable = budget_after_reserve(left, o.reserve, o.speed_mps, who);
    u.home = u.start;
    u.start = *start;
    u.start_s = 0;
    u.budget.departure_s = 0;  // already airborne
    if (left.kind == heatcover::Budget::Kind::Length) {
      u.budget.max_length_cells = usable.value / (grid.cell_size_m * u.budget.ground_factor);
      u.budget.max_time_s = std::numeric_limits<double>::infinity();
    } else {
      u.budget.max_time_s = usable.value;
      u.budget.max_length_cells = std::numeric_limits<double>::infinity();
    }
    u.budget.wind_mps = 0;
    wind_budget(u.budget, o.wind.speed_mps, u.return_to_start && u.start == u.end_cell());
    if (u.return_to_start) {
      const double home = plan::step_length(u.start, *u.home);
      if (!u.budget.fits(home, m.graph.precovered(u.start) ? 0 : 1))
        fail(ExitCode::Infeasible, path,
             who + ": what it has left does not bring it back to its launch (" +
                 format_length(home * grid.cell_size_m * u.budget.ground_factor) + " away); land it or give --no-return");
    }
    resumed.uavs.push_back(u);
    m.uav_ids.push_back(p.uav);
    m.uav_endurance.push_back(left);
  }
  const size_t lost = m.fleet.uavs.size() - resumed.uavs.size();
  m.fleet = resumed;
  m.resumes_mission = pos.mission;
  m.resumes_at_s = pos.time_s;
  log_info("--resume: " + std::to_string(resumed.uavs.size()) + " UAVs re-planned from their positions, " +
                   std::to_string(lost) + " dropped");
}

}  // namespace

std::string vehicle_label(const PlannedMission& m, size_t v) {
  const plan::Fleet& fleet = m.fleet;
  if (v >= fleet.uavs.size()) return where_uav(v);
  const plan::Uav& u = fleet.uavs[v];
  // The UAV this vehicle is a sortie of, by its number (a resumed plan keeps the first's).
  const size_t index = u.uav >= 0 ? size_t(u.uav) : v;
  const int number = index < m.uav_ids.size() ? m.uav_ids[index] : int(index) + 1;
  bool several = false;
  for (const auto& x : fleet.uavs) several = several || x.sortie > 1;
  return "uav " + std::to_string(number) + (several ? " sortie " + std::to_string(u.sortie) : std::string());
}

plan::Separation fleet_separation(const PlannedMission& m) {
  std::vector<plan::FlightTrack> tracks;
  const geo::CellGrid& grid = m.heat.grid;
  for (size_t u = 0; u < m.plan.routes.size() && u < m.routes.uavs.size(); ++u) {
    const plan::Uav& uav = m.fleet.uavs[u];
    const out::UavRoute& ur = m.routes.uavs[u];
    plan::FlightTrack t;
    t.altitude_m = uav.budget.altitude_m;
    t.uav = uav.uav;
    t.start_s = uav.start_s;
    t.end_s = uav.start_s + m.metrics.uavs[u].duration_s;
    for (size_t i = 0; i < m.plan.routes[u].waypoints.size(); ++i) {
      const plan::Waypoint& w = m.plan.routes[u].waypoints[i];
      const geo::XY c = grid.center(w.cell.row, w.cell.col);
      t.x_m.push_back(c.x);
      t.y_m.push_back(c.y);
      t.eta_s.push_back(uav.start_s + (i < ur.points.size() ? ur.points[i].eta_s - ur.start_s : 0.0));
      t.hold_s.push_back(w.kind == plan::WaypointKind::Transit ? 0.0 : uav.budget.hover_s);
    }
    tracks.push_back(std::move(t));
  }
  return plan::min_separation(tracks);
}

plan::Fleet make_fleet(const plan::HeatGraph& graph, const geo::CellGrid& grid, const PlanOptions& o) {
  plan::Fleet fleet;
  std::vector<plan::Cell> starts;
  // Every UAV covers at least its start cell, so more UAVs than cells cannot all be used.
  int usable_cells = 0;
  for (int r = 0; r < graph.rows(); ++r)
    for (int c = 0; c < graph.cols(); ++c) usable_cells += graph.usable({r, c}) ? 1 : 0;
  if (o.uavs > usable_cells)
    fail(ExitCode::Infeasible, o.heat_path,
         std::to_string(o.uavs) + " UAVs but only " + std::to_string(usable_cells) +
             " cells with heat to fly over; use at most " + std::to_string(usable_cells) + " UAVs");
  if (!o.launch_lonlat.empty()) {
    geo::TransformPtr to_grid = geo::make_transform(geo::wgs84(), geo::grid_srs(grid, o.heat_path));
    for (const auto& [lon, lat] : o.launch_lonlat) {
      double x = lon, y = lat;
      char buf[96];
      std::snprintf(buf, sizeof buf, "%.7f,%.7f", lon, lat);
      if (!to_grid->Transform(1, &x, &y))
        fail(ExitCode::Crs, o.heat_path, std::string("cannot transform launch point ") + buf + " to the grid CRS");
      const auto cell = grid.cell_at(x, y);
      if (!cell)
        fail(ExitCode::Infeasible, o.heat_path, std::string("launch point ") + buf + " is outside the heat raster");
      const plan::Cell c{(*cell)[0], (*cell)[1]};
      if (!graph.usable(c))
        fail(ExitCode::Infeasible, o.heat_path,
             std::string("launch point ") + buf + " is on a no-data or no-fly cell (row " +
                 std::to_string(c.row) + ", col " + std::to_string(c.col) + ")");
      starts.push_back(c);
    }
  } else if (!o.start_cells.empty()) {
    for (const auto& [r, c] : o.start_cells) {
      const plan::Cell cell{r, c};
      const std::string rc = std::to_string(r) + "," + std::to_string(c);
      if (!graph.inside(cell))
        fail(ExitCode::Infeasible, o.heat_path,
             "start cell " + rc + " is outside the heat raster (" + std::to_string(graph.rows()) +
                 " rows x " + std::to_string(graph.cols()) + " cols)");
      if (!graph.usable(cell))
        fail(ExitCode::Infeasible, o.heat_path, "start cell " + rc + " is a no-data or no-fly cell");
      starts.push_back(cell);
    }
  } else {
    starts = plan::random_start_cells(graph, o.uavs, o.seed);
    if (starts.empty()) fail(ExitCode::Infeasible, o.heat_path, "no usable cell to start from");
  }
  const double ground_factor = ground_length_factor(grid, o.heat_path);
  std::vector<plan::Cell> placed;
  for (int i = 0; i < o.uavs; ++i) {
    plan::Uav u;
    u.start = starts.size() == 1 ? starts[0] : starts[size_t(i)];
    // The k-th UAV at this launch cell: its layer and take-off time.
    const long k = std::count(placed.begin(), placed.end(), u.start);
    placed.push_back(u.start);
    u.layer_m = double(k) * o.altitude_step_m;
    u.start_s = double(k) * o.stagger_s;
    const double altitude = o.altitude_m + u.layer_m;
    const heatcover::Budget& e = o.endurance.size() == 1 ? o.endurance[0] : o.endurance[size_t(i)];
    // The planner's budget: the endurance less the reserve, with grid lengths scaled to the
    // longest ground length a grid step can have (what the autopilot flies).
    const heatcover::Budget usable = budget_after_reserve(e, o.reserve, o.speed_mps, where_uav(size_t(i)));
    u.budget.cell_size_m = grid.cell_size_m;
    u.budget.speed_mps = o.speed_mps;
    u.budget.hover_s = o.hover_s;
    if (e.kind == heatcover::Budget::Kind::Length)
      u.budget.max_length_cells = usable.value / (grid.cell_size_m * ground_factor);
    else
      u.budget.max_time_s = usable.value;
    u.budget.ground_factor = ground_factor;
    u.budget.accel_mps2 = o.vehicle.accel_mps2;
    u.budget.decel_mps2 = o.vehicle.decel_mps2;
    u.budget.turn_speed_mps = o.vehicle.turn_speed_mps;
    u.budget.altitude_m = altitude;
    u.budget.departure_s = plan::departure_s(o.vehicle, altitude);
    u.budget.arrival_s = plan::arrival_s(o.vehicle, altitude);
    u.return_to_start = o.return_to_launch;
    wind_budget(u.budget, o.wind.speed_mps, o.return_to_launch);
    // One step to a side neighbour (and back, with --return) must fit.
    const double one_step = o.return_to_launch ? 2.0 : 1.0;
    if (!u.budget.fits(one_step, 2)) {
      const double need_m = one_step * grid.cell_size_m;
      const double need_s = u.budget.time_s(one_step, 2);
      fail(ExitCode::Infeasible, o.heat_path,
           where_uav(size_t(i)) + ": endurance " +
               (e.kind == heatcover::Budget::Kind::Length ? format_length(e.value) : format_duration(e.value)) +
               " is too short for one " + format_length(grid.cell_size_m) + " step (needs at least " +
               (e.kind == heatcover::Budget::Kind::Length ? format_length(need_m) : format_duration(need_s)) + ")");
    }
    fleet.uavs.push_back(u);
  }
  return fleet;
}

out::RoutesDocument make_routes_document(const PlannedMission& m, const PlanOptions& o) {
  const DefaultStage stage("plan");
  const geo::CellGrid& grid = m.heat.grid;
  const OGRSpatialReference grid_srs = geo::grid_srs(grid, o.heat_path);
  geo::TransformPtr to_wgs = geo::make_transform(grid_srs, geo::wgs84());

  out::RoutesDocument doc;
  doc.algorithm = m.plan.algorithm;
  double total_reward = 0;
  doc.cover_rate = m.metrics.cover_rate;
  double total_length_m = 0;
  doc.cell_size_m = grid.cell_size_m;
  doc.speed_mps = o.speed_mps;
  doc.hover_s = o.hover_s;
  doc.altitude_m = o.altitude_m;
  doc.return_to_launch = o.return_to_launch;
  doc.vehicle = o.vehicle.name;
  // No-fly polygons travel with the routes so exports can write them as geofences.
  for (const auto& wkt : m.no_fly_wkt) {
    OGRGeometry* g = nullptr;
    if (OGRGeometryFactory::createFromWkt(wkt.c_str(), nullptr, &g) != OGRERR_NONE || !g) continue;
    std::unique_ptr<OGRGeometry> owned(g);
    const OGRPolygon* poly = dynamic_cast<const OGRPolygon*>(owned.get());
    if (!poly || !poly->getExteriorRing()) continue;
    std::vector<std::vector<std::pair<double, double>>> rings;
    for (int r = -1; r < poly->getNumInteriorRings(); ++r) {
      const OGRLinearRing* ring = r < 0 ? poly->getExteriorRing() : poly->getInteriorRing(r);
      std::vector<std::pair<double, double>> pts;
      for (int i = 0; i < ring->getNumPoints(); ++i) pts.emplace_back(ring->getX(i), ring->getY(i));
      rings.push_back(std::move(pts));
    }
    doc.no_fly.push_back(std::move(rings));
  }
  for (size_t v = 0; v < m.plan.routes.size(); ++v) {
    const plan::Route& r = m.plan.routes[v];
    const plan::Uav& uav = m.fleet.uavs[v];
    // u: the UAV (0-based) this vehicle is a sortie of.
    const size_t u = uav.uav >= 0 ? size_t(uav.uav) : v;
    out::UavRoute ur;
    ur.uav = u < m.uav_ids.size() ? m.uav_ids[u] : int(u) + 1;
    ur.sortie = uav.sortie;
    ur.algorithm = m.plan.algorithm;
    ur.length_m = tidy(m.metrics.uavs[v].length_m);
    {
      const heatcover::Budget& e = u < m.uav_endurance.size() ? m.uav_endurance[u]
                                   : o.endurance.size() == 1 ? o.endurance[0] : o.endurance[u];
      const double kept = e.value - budget_after_reserve(e, o.reserve, o.speed_mps, where_uav(u)).value;
      const bool length = e.kind == heatcover::Budget::Kind::Length;
      ur.endurance_m = length ? tidy(e.value) : 0;
      ur.endurance_s = length ? 0 : tidy(e.value);
      ur.reserve_m = length ? tidy(kept) : 0;
      ur.reserve_s = length ? 0 : tidy(kept);
    }
    if (size_t(ur.uav - 1) < o.launch_site_names.size()) ur.site = o.launch_site_names[size_t(ur.uav - 1)];
    ur.layer_m = tidy(uav.layer_m);
    ur.start_s = tidy(uav.start_s);
    ur.covered_cells = m.metrics.uavs[v].covered_cells;
    ur.duration_s = tidy(m.metrics.uavs[v].duration_s);
    const bool wind = v < m.wind_flights.size();
    const std::vector<double> eta = wind ? m.wind_flights[v].times.eta_s : plan::waypoint_eta_s(r, uav.budget);
    if (wind) ur.flight_time_s = ur.duration_s, ur.worst_wind_from_deg = m.worst_flights[v].from_deg;
    if (o.stagger_s > 0) ur.land_s = tidy(uav.start_s + m.metrics.uavs[v].duration_s), ur.hold_s = 0;
    std::vector<double> xs, ys;
    xs.reserve(r.waypoints.size());
    ys.reserve(r.waypoints.size());
    for (const auto& w : r.waypoints) {
      const geo::XY c = grid.center(w.cell.row, w.cell.col);
      xs.push_back(c.x);
      ys.push_back(c.y);
    }
    if (!xs.empty() && !to_wgs->Transform(int(xs.size()), xs.data(), ys.data()))
      fail(ExitCode::Crs, o.heat_path, "cannot transform waypoints to WGS84");
    for (const auto& w : r.waypoints)
      ur.farthest_m = std::max(ur.farthest_m, std::hypot(w.cell.row - uav.end_cell().row, w.cell.col - uav.end_cell().col) *
                                                   grid.cell_size_m * uav.budget.ground_factor);
    ur.farthest_m = tidy(ur.farthest_m);
    double cum = 0;
    for (size_t i = 0; i < r.waypoints.size(); ++i) {
      const plan::Waypoint& w = r.waypoints[i];
      if (i > 0) cum += plan::step_length(r.waypoints[i - 1].cell, w.cell);
      out::RoutePoint p;
      p.uav = ur.uav;
      p.sortie = ur.sortie;
      p.seq = int(i);
      p.row = w.cell.row;
      p.col = w.cell.col;
      p.lon = xs[i];
      p.lat = ys[i];
      p.kind = plan::waypoint_kind_name(w.kind);
      p.reward = tidy(w.reward);
      ur.reward += p.reward;
      p.cum_length_m = tidy(cum * grid.cell_size_m);
      p.eta_s = tidy(uav.start_s + eta[i]);
      if (wind) p.ground_speed_mps = tidy(m.wind_flights[v].ground_speed_mps[i]);
      ur.points.push_back(p);
    }
    // R as the sum of the rounded waypoint rewards, so every table that lists waypoints
    // adds up to the route and fleet totals it also lists.
    ur.reward = tidy(ur.reward);
    total_reward += ur.reward;
    total_length_m += ur.length_m;
    doc.uavs.push_back(std::move(ur));
  }
  if (!m.wind_flights.empty())
    doc.wind_speed_mps = tidy(o.wind.speed_mps), doc.wind_from_deg = tidy(o.wind.from_deg), doc.wind_worst_case = o.wind.worst_case;
  doc.total_reward = tidy(total_reward);
  doc.total_length_m = tidy(total_length_m);
  if (o.sorties > 1) {
    // R per sortie and over the day (first take-off to last landing), from the etas.
    doc.sorties = o.sorties;
    doc.turnaround_s = tidy(o.turnaround_s);
    doc.reward_by_sortie.assign(size_t(o.sorties), 0.0);
    double t0 = INFINITY, t1 = 0;
    std::vector<double> etas, rewards;
    for (const auto& ur : doc.uavs) {
      doc.reward_by_sortie[size_t(ur.sortie - 1)] += ur.reward;
      t0 = std::min(t0, ur.start_s);
      t1 = std::max(t1, ur.start_s + ur.duration_s);
      for (const auto& p : ur.points) etas.push_back(p.eta_s), rewards.push_back(p.reward);
    }
    for (double& r : doc.reward_by_sortie) r = tidy(r);
    if (!std::isfinite(t0)) t0 = 0;
    doc.day_s = tidy(t1 - t0);
    doc.reward_by_time = plan::reward_by_time(etas, rewards, t0, t1, {0.25, 0.5, 0.75, 1.0});
    for (double& r : doc.reward_by_time) r = tidy(r);
  }
  return doc;
}

void validate(const PlanOptions& o) {
  const DefaultStage stage("plan");
  if (o.uavs < 1 || o.uavs > geo::kMaxUavs)
    fail(ExitCode::Usage, "", "--uavs must be between 1 and " + std::to_string(geo::kMaxUavs));
  if (o.endurance.empty()) fail(ExitCode::Usage, "", "--endurance is required (a length like 10.8km or a time like 25min)");
  if (o.endurance.size() != 1 && int(o.endurance.size()) != o.uavs)
    fail(ExitCode::Usage, "", "--endurance given " + std::to_string(o.endurance.size()) +
                                      " times for " + std::to_string(o.uavs) + " UAVs (give it once or once per UAV)");
  for (const auto& b : o.endurance)
    if (!(b.value > 0)) fail(ExitCode::Usage, "", "--endurance must be positive");
  for (size_t i = 0; i < o.endurance.size(); ++i)
    budget_after_reserve(o.endurance[i], o.reserve, o.speed_mps > 0 ? o.speed_mps : 1,
                         o.endurance.size() == 1 ? std::string("every UAV") : where_uav(i));
  if (!o.launch_lonlat.empty() && !o.start_cells.empty())
    fail(ExitCode::Usage, "", "give --launch or --start-cell, not both");
  const size_t nl = o.launch_lonlat.size(), ns = o.start_cells.size();
  if (nl > 1 && int(nl) != o.uavs)
    fail(ExitCode::Usage, "", "--launch given " + std::to_string(nl) + " times for " +
                                      std::to_string(o.uavs) + " UAVs (give it once or once per UAV)");
  if (ns > 1 && int(ns) != o.uavs)
    fail(ExitCode::Usage, "", "--start-cell given " + std::to_string(ns) + " times for " +
                                      std::to_string(o.uavs) + " UAVs (give it once or once per UAV)");
  if (!(o.speed_mps > 0)) fail(ExitCode::Usage, "", "--speed must be positive");
  if (!(o.hover_s >= 0)) fail(ExitCode::Usage, "", "--hover must not be negative");
  if (!(o.altitude_m > 0)) fail(ExitCode::Usage, "", "--altitude must be positive");
  if ((o.camera_hfov_deg > 0) != (o.camera_vfov_deg > 0))
    fail(ExitCode::Usage, "", "give both --camera-hfov and --camera-vfov");
  if (!(o.camera_hfov_deg >= 0 && o.camera_hfov_deg < 180))
    fail(ExitCode::Usage, "", "--camera-hfov must be between 0 and 180 degrees");
  if (!(o.camera_vfov_deg >= 0 && o.camera_vfov_deg < 180))
    fail(ExitCode::Usage, "", "--camera-vfov must be between 0 and 180 degrees");
  if (!(o.altitude_step_m >= 0) || !std::isfinite(o.altitude_step_m)) fail(ExitCode::Usage, "", "--altitude-step must not be negative");
  if (!(o.stagger_s >= 0) || !std::isfinite(o.stagger_s)) fail(ExitCode::Usage, "", "--stagger must not be negative");
  if (!(o.min_separation_m >= 0) || !std::isfinite(o.min_separation_m)) fail(ExitCode::Usage, "", "--min-separation must not be negative");
  if (!(o.max_range_m >= 0) || !std::isfinite(o.max_range_m)) fail(ExitCode::Usage, "", "--max-range must be positive");
  if (const std::string bad = plan::profile_problem(o.vehicle); !bad.empty())
    fail(ExitCode::Usage, "", "vehicle profile '" + o.vehicle.name + "': " + bad);
  if (o.sorties < 1) fail(ExitCode::Usage, "", "--sorties must be 1 or more");
  if (!(o.turnaround_s >= 0) || !std::isfinite(o.turnaround_s)) fail(ExitCode::Usage, "", "--turnaround must not be negative");
  if (o.sorties > 1 && !o.return_to_launch)
    fail(ExitCode::Usage, "", "--sorties " + std::to_string(o.sorties) + " needs every sortie to end at its launch: drop --no-return");
  if (!(o.footprint_m >= 0) || !std::isfinite(o.footprint_m)) fail(ExitCode::Usage, "", "--footprint must be positive");
  if (o.footprint_m > 0 && o.covered_sources.empty()) fail(ExitCode::Usage, "", "--footprint applies to --covered tracks only");
  if (o.sorties > 1 && !o.resume_path.empty())
    fail(ExitCode::Usage, "", "--resume re-plans the sortie in flight; plan the later sorties with --covered and --sorties");
  if (!(o.wind.speed_mps >= 0) || !std::isfinite(o.wind.speed_mps) || !(o.wind.from_deg >= 0 && o.wind.from_deg < 360))
    fail(ExitCode::Usage, "", "--wind: the speed must not be negative and the direction must be from 0 to 360 degrees");
  if (o.wind.speed_mps > 0 && !(o.wind.speed_mps < o.speed_mps)) {
    char buf[240];
    std::snprintf(buf, sizeof buf, "--wind %s is at or above the cruise airspeed %.1f m/s: a leg into it cannot be flown "
                  "(fly faster with --speed, or wait for the wind to drop)", plan::format_wind(o.wind).c_str(), o.speed_mps);
    fail(ExitCode::Infeasible, "", buf);
  }
  if (o.detection.kind == plan::DetectionModel::Kind::Pod && !(o.detection.pod > 0 && o.detection.pod <= 1))
    fail(ExitCode::Usage, "", "--pod must be more than 0 and at most 1 (the probability that one pass detects)");
  if (o.detection.kind == plan::DetectionModel::Kind::SweepWidth && !o.detection.by_class &&
      !(o.detection.sweep_width_m > 0 && std::isfinite(o.detection.sweep_width_m)))
    fail(ExitCode::Usage, "", "--sweep-width must be positive");
  plan::validate(o.planner, o.algorithm);
}

PlannedMission plan_mission(geo::HeatRaster heat, const PlanOptions& o, const ProgressFn& progress) {
  const DefaultStage stage("plan");
  validate(o);
  const plan::PlannerEntry& planner = plan::planner_entry(o.algorithm);
  PlannedMission m;
  m.heat = std::move(heat);
  m.graph = plan::HeatGraph(m.heat.grid.rows, m.heat.grid.cols, m.heat.heat);
  if (!o.no_fly_path.empty()) {
    geo::NoFlyZones zones = geo::read_no_fly(o.no_fly_path, m.heat.grid);
    m.graph.set_blocked(zones.blocked);
    m.no_fly_wkt = std::move(zones.wgs84_wkt);
    // A zone that misses the grid is usually a CRS mix-up (lon/lat swapped, a layer without
    // its .prj): the plan is valid but the operator should know nothing was avoided.
    if (zones.blocked_cells == 0)
      log_warning(o.no_fly_path + ": no no-fly polygon touches the grid (" + std::to_string(zones.polygons) +
                               " polygons, 0 cells blocked); check the zones' CRS");
    else
      log_info("no-fly: " + std::to_string(zones.polygons) + " polygons, " +
                            std::to_string(zones.blocked_cells) + " cells blocked");
  }
  prepare_detection(m, o);
  if (!o.covered_sources.empty()) apply_covered(m, o);
  m.fleet = make_fleet(m.graph, m.heat.grid, o);
  if (o.camera_hfov_deg > 0) {
    const std::string w = camera_footprint_warning(o.camera_hfov_deg, o.camera_vfov_deg, o.altitude_m, m.heat.grid.cell_size_m);
    if (!w.empty()) log_warning(w);
  }
  if (o.max_range_m > 0) limit_range(m, o);
  if (!o.resume_path.empty()) apply_resume(m, o);
  report_progress(progress, 0.05, "planning");
  m.uav_count = int(m.fleet.uavs.size());
  if (m.detection.active) {
    m.plan = plan_detection(m, o, scaled(progress, 0.05, 0.9));
    if (o.sorties > 1) m.fleet = plan::sortie_fleet(m.fleet, o.sorties);
  } else if (o.sorties > 1) {
    const plan::Fleet uavs = m.fleet;
    m.fleet = plan::sortie_fleet(uavs, o.sorties);
    m.plan = plan::plan_sorties(m.graph, uavs, o.sorties, o.algorithm, o.planner, scaled(progress, 0.05, 0.9));
  } else {
    m.plan = planner.make()->plan(m.graph, m.fleet, o.planner, scaled(progress, 0.05, 0.9));
  }
  // Anytime planners: Ctrl-C during the search ends it with the best plan so far, which
  // is then written as usual (a second Ctrl-C aborts the writing cleanly).
  if (planner.has(plan::PlannerCapability::Anytime) && cancel_requested()) {
    log_warning("interrupted: keeping the best plan found so far");
    reset_cancel();
  }
  // Cells searched before (--covered) earn nothing, whoever planned the route.
  if (m.graph.precovered_mask().size()) plan::precovered_as_transit(m.graph, m.plan);
  // The planners go through RouteBuilder; this independent check guards the contract.
  const auto problems = plan::check_plan(m.graph, m.fleet, m.plan, !m.detection.certain);
  if (!problems.empty())
    fail(ExitCode::Internal, o.heat_path, o.algorithm + " made an invalid plan: " + problems.front());
  m.metrics = plan::compute_metrics(m.graph, m.fleet, m.plan);
  fly_in_wind(m, o);
  if (o.sorties > 1) {
    // Sortie s takes off when sortie s - 1 has landed, plus the turnaround.
    std::vector<double> durations;
    for (const auto& um : m.metrics.uavs) durations.push_back(um.duration_s);
    plan::schedule_sorties(m.fleet, m.uav_count, durations, o.turnaround_s);
  }
  space_arrivals(m, o);
  evaluate_passes(m);
  m.routes = make_routes_document(m, o);
  report_detection(m, o);
  m.separation = fleet_separation(m);
  m.routes.min_separation_m = m.separation.shared_layer && std::isfinite(m.separation.min_m) ? tidy(m.separation.min_m)
                                                                                                : -1;
  if (o.min_separation_m > 0 && m.separation.shared_layer && m.separation.min_m < o.min_separation_m) {
    char buf[320];
    std::snprintf(buf, sizeof buf,
                  "--min-separation %s: %s and %s are %.1f m apart on one altitude layer at t = %.0f s; "
                  "give UAVs sharing a launch --altitude-step or --stagger",
                  format_length(o.min_separation_m).c_str(), vehicle_label(m, size_t(m.separation.a)).c_str(),
                  vehicle_label(m, size_t(m.separation.b)).c_str(),
                  m.separation.min_m, m.separation.time_s);
    fail(ExitCode::Infeasible, o.heat_path, buf);
  }
  if (o.min_separation_m == 0 && m.separation.shared_layer && m.separation.min_m < 20) {
    char buf[320];
    std::snprintf(buf, sizeof buf,
                  "%s and %s are %.1f m apart on one altitude layer at t = %.0f s (under 20 m): give UAVs sharing a "
                  "launch --altitude-step or --stagger, and --min-separation to refuse such a plan",
                  vehicle_label(m, size_t(m.separation.a)).c_str(), vehicle_label(m, size_t(m.separation.b)).c_str(),
                  m.separation.min_m, m.separation.time_s);
    log_warning(buf);
  }
  report_progress(progress, 1.0, "planned");
  return m;
}

PlannedMission plan_mission(const PlanOptions& o, const ProgressFn& progress) {
  const DefaultStage stage("plan");
  validate(o);
  geo::HeatReadOptions ro;
  return plan_mission(geo::read_heat_raster(o.heat_path, ro), o, progress);
}

}  // namespace heatcover::pipeline
