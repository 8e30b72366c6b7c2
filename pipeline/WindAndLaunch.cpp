#include "pipeline/WindAndLaunch.hpp"

#include <ogr_spatialref.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <numeric>

#include "core/Error.hpp"
#include "core/Units.hpp"
#include "geo/Gdal.hpp"
#include "geo/GridCrs.hpp"

namespace heatcover::pipeline {
namespace {

constexpr double kDeg = 3.14159265358979323846 / 180;

double tidy(double x) { return std::round(x * 1000.0) / 1000.0; }

// Two vehicles of different aircraft (sorties of one UAV never meet themselves).
bool different_aircraft(const plan::Fleet& f, size_t a, size_t b) {
  const int ua = f.uavs[a].uav, ub = f.uavs[b].uav;
  return a != b && (ua < 0 || ub < 0 || ua != ub);
}

// A vehicle's events at its launch, relative to its take-off.
struct LaunchEvents {
  double takeoff = 0, climbed = 0;  // climbing over the launch
  double near = 0, arrive = 0;      // within the separation of the launch; over it
  double land = 0;                  // touch-down
};

LaunchEvents events(const PlannedMission& m, size_t v, double approach_s) {
  const plan::Uav& u = m.fleet.uavs[v];
  LaunchEvents e;
  e.climbed = u.budget.departure_s;
  e.arrive = arrival_s(m, v) - u.start_s;
  e.near = e.arrive - approach_s;
  e.land = landing_s(m, v) - u.start_s;
  return e;
}

// The smallest delay >= d of vehicle v (events e) that keeps its launch events clear of the
// placed ones (events pe, take-off times ps).
double clear_delay(const LaunchEvents& e, double start, const std::vector<LaunchEvents>& pe,
                   const std::vector<double>& ps, const std::vector<bool>& same_layer, double gap) {
  double d = 0;
  for (int guard = 0; guard < 10000; ++guard) {
    double need = d;
    for (size_t k = 0; k < pe.size(); ++k) {
      const double s = start + d, o = ps[k];
      // Take-offs, arrivals and landings at least `gap` apart (a take-off against a landing too).
      const std::pair<double, double> points[] = {{s, o + pe[k].takeoff}, {s + e.arrive, o + pe[k].arrive},
                                                  {s + e.land, o + pe[k].land}, {s, o + pe[k].land},
                                                  {s + e.land, o + pe[k].takeoff}};
      for (const auto& [mine, theirs] : points)
        if (std::fabs(mine - theirs) < gap - 1e-9) need = std::max(need, d + theirs + gap - mine);
      if (!same_layer[k]) continue;
      // On one layer: never over the launch together (climb, approach and descent).
      const std::pair<double, double> mine[] = {{s, s + e.climbed}, {s + e.near, s + e.land}};
      const std::pair<double, double> theirs[] = {{o, o + pe[k].climbed}, {o + pe[k].near, o + pe[k].land}};
      for (const auto& a : mine)
        for (const auto& b : theirs)
          if (a.first < b.second && b.first < a.second) need = std::max(need, d + b.second - a.first + 1e-3);
    }
    if (need <= d) return d;
    d = need;
  }
  return d;
}

}  // namespace

void wind_budget(plan::Budget& b, double wind_mps, bool closed) {
  if (!(wind_mps > 0)) return;
  b.wind_mps = wind_mps;
  b.wind_closed = closed;
  b.wind_extra_s_per_m = plan::wind_extra_s_per_m(b.speed_mps, wind_mps, closed);
  if (std::isfinite(b.max_length_cells)) b.max_length_cells /= b.wind_factor();
}

double grid_north_deg(const geo::CellGrid& grid, const std::string& path) {
  geo::TransformPtr to_wgs = geo::make_transform(geo::grid_srs(grid, path), geo::wgs84());
  const geo::XY c = grid.center(grid.rows / 2, grid.cols / 2);
  double x[2] = {c.x, c.x}, y[2] = {c.y, c.y + 100 * grid.cell_size_m};
  if (!to_wgs->Transform(2, x, y)) fail(ExitCode::Crs, path, "cannot transform the grid centre to WGS84");
  const double p1 = y[0] * kDeg, p2 = y[1] * kDeg, dl = (x[1] - x[0]) * kDeg;
  const double b = std::atan2(std::sin(dl) * std::cos(p2), std::cos(p1) * std::sin(p2) - std::sin(p1) * std::cos(p2) * std::cos(dl));
  return b / kDeg;
}

void fly_in_wind(PlannedMission& m, const PlanOptions& o) {
  const double w = o.wind.speed_mps;
  if (!(w > 0)) return;
  m.grid_north_deg = grid_north_deg(m.heat.grid, o.heat_path);
  m.wind_flights.clear();
  m.worst_flights.clear();
  for (size_t v = 0; v < m.plan.routes.size(); ++v) {
    const plan::Route& r = m.plan.routes[v];
    const plan::Budget& b = m.fleet.uavs[v].budget;
    plan::WindFlight worst = plan::worst_wind_flight(r, b, w, m.grid_north_deg);
    plan::WindFlight f = o.wind.worst_case ? worst : plan::route_wind_flight(r, b, w, o.wind.from_deg, m.grid_north_deg);
    const std::string who = vehicle_label(m, v);
    if (!f.flyable)
      fail(ExitCode::Infeasible, o.heat_path, who + ": a leg cannot be flown into a wind of " + plan::format_wind(o.wind));
    // The planners' bound holds for any direction; this guards it.
    if (f.times.duration_s > b.max_time_s + 1e-6 || worst.times.duration_s > b.max_time_s + 1e-6)
      fail(ExitCode::Internal, o.heat_path, who + ": over its endurance in the wind (" + format_duration(worst.times.duration_s) + ")");
    const double still_air_cells = b.max_length_cells * b.wind_factor();
    if (worst.air_length_m > still_air_cells * b.cell_size_m * b.ground_factor + 1e-6)
      fail(ExitCode::Internal, o.heat_path, who + ": over its endurance in the wind (" + format_length(worst.air_length_m) + " of still air)");
    m.metrics.uavs[v].duration_s = f.times.duration_s;
    m.wind_flights.push_back(std::move(f));
    m.worst_flights.push_back(std::move(worst));
  }
}

double landing_s(const PlannedMission& m, size_t v) {
  return m.fleet.uavs[v].start_s + m.metrics.uavs[v].duration_s;
}

double arrival_s(const PlannedMission& m, size_t v) {
  const plan::Uav& u = m.fleet.uavs[v];
  const plan::Route& r = m.plan.routes[v];
  const std::vector<double> eta = v < m.wind_flights.size() ? m.wind_flights[v].times.eta_s : plan::waypoint_eta_s(r, u.budget);
  return u.start_s + (eta.empty() ? 0.0 : eta.back());
}

void space_arrivals(PlannedMission& m, const PlanOptions& o) {
  const double gap = o.stagger_s;
  if (!(gap > 0)) return;
  plan::Fleet& f = m.fleet;
  const size_t n = f.uavs.size();
  const double sep = o.min_separation_m > 0 ? o.min_separation_m : 20.0;
  std::vector<size_t> order(n);
  std::iota(order.begin(), order.end(), size_t(0));
  // Sortie by sortie (a later sortie's take-off follows its UAV's landing), in take-off order.
  std::stable_sort(order.begin(), order.end(), [&](size_t a, size_t b) {
    return f.uavs[a].sortie != f.uavs[b].sortie ? f.uavs[a].sortie < f.uavs[b].sortie : f.uavs[a].start_s < f.uavs[b].start_s;
  });
  const size_t uav_count = size_t(std::max(1, m.uav_count));
  std::vector<bool> placed(n, false);
  for (size_t v : order) {
    plan::Uav& u = f.uavs[v];
    if (u.sortie > 1 && v >= uav_count) u.start_s = landing_s(m, v - uav_count) + o.turnaround_s;
    const double decel = u.budget.decel_mps2;
    // From (sep + 5 m) out: the separation with a margin for the sampling.
    const double approach = std::isfinite(decel) ? std::sqrt(2 * (sep + 5) / decel) : (sep + 5) / u.budget.speed_mps;
    const LaunchEvents e = events(m, v, approach);
    std::vector<LaunchEvents> pe;
    std::vector<double> ps;
    std::vector<bool> layer;
    for (size_t w = 0; w < n; ++w) {
      if (!placed[w] || !different_aircraft(f, v, w) || f.uavs[w].end_cell() != u.end_cell()) continue;
      pe.push_back(events(m, w, approach));
      ps.push_back(f.uavs[w].start_s);
      layer.push_back(std::fabs(f.uavs[w].budget.altitude_m - u.budget.altitude_m) < 0.5);
    }
    const double d = clear_delay(e, u.start_s, pe, ps, layer, gap);
    if (d > 0) m.launches_spaced = true;
    u.start_s = tidy(u.start_s + d);
    placed[v] = true;
  }
}

std::vector<std::string> landing_order_lines(const PlannedMission& m) {
  std::vector<std::string> lines;
  const plan::Fleet& f = m.fleet;
  std::vector<bool> done(f.uavs.size(), false);
  for (size_t v = 0; v < f.uavs.size() && v < m.metrics.uavs.size(); ++v) {
    if (done[v]) continue;
    std::vector<size_t> group;
    bool shared = false;
    for (size_t w = v; w < f.uavs.size() && w < m.metrics.uavs.size(); ++w)
      if (!done[w] && f.uavs[w].end_cell() == f.uavs[v].end_cell()) {
        group.push_back(w), done[w] = true;
        shared = shared || different_aircraft(f, v, w);
      }
    if (!shared) continue;
    std::stable_sort(group.begin(), group.end(), [&](size_t a, size_t b) { return landing_s(m, a) < landing_s(m, b); });
    const std::string site = v < m.routes.uavs.size() && !m.routes.uavs[v].site.empty()
                                 ? m.routes.uavs[v].site
                                 : "row " + std::to_string(f.uavs[v].end_cell().row) + " col " + std::to_string(f.uavs[v].end_cell().col);
    std::string line = "landing order at " + site + ":";
    for (size_t k = 0; k < group.size(); ++k) {
      char b[160];
      const double t = landing_s(m, group[k]);
      std::snprintf(b, sizeof b, "%s %s at t = %.0f s", k ? "," : "", vehicle_label(m, group[k]).c_str(), t);
      line += b;
      if (k) {
        std::snprintf(b, sizeof b, " (+%.0f s)", t - landing_s(m, group[k - 1]));
        line += b;
      }
    }
    lines.push_back(line);
  }
  return lines;
}

std::string wind_summary_line(const PlannedMission& m) {
  if (m.wind_flights.empty() || m.fleet.uavs.empty()) return {};
  const plan::Budget& b = m.fleet.uavs.front().budget;
  char buf[320];
  std::snprintf(buf, sizeof buf,
                "wind %.1f m/s%s: budgets hold for it from any direction (at most %.1f s more per km, a still-air "
                "length x%.2f), times and etas %s",
                b.wind_mps, m.routes.wind_worst_case ? "" : (" from " + std::to_string(int(std::lround(m.routes.wind_from_deg))) + " deg").c_str(),
                1000 * b.wind_extra_s_per_m, b.wind_factor(), m.routes.wind_worst_case ? "in each route's worst direction" : "in that wind");
  return buf;
}

std::string wind_vehicle_text(const PlannedMission& m, size_t v) {
  if (v >= m.wind_flights.size()) return {};
  char buf[160];
  std::snprintf(buf, sizeof buf, ", %s in the wind, worst from %.0f deg (%s)",
                format_duration(m.wind_flights[v].times.duration_s).c_str(), m.worst_flights[v].from_deg,
                format_duration(m.worst_flights[v].times.duration_s).c_str());
  return buf;
}

}  // namespace heatcover::pipeline
