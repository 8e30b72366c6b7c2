#include "plan/Metrics.hpp"

#include <algorithm>
#include <cmath>
#include <functional>
#include <limits>

namespace heatcover::plan {
namespace {

bool covers(const Waypoint& w) { return w.kind != WaypointKind::Transit; }

double segment_sum(const Route& r) {
  double len = 0;
  for (size_t i = 1; i < r.waypoints.size(); ++i) {
    const Cell a = r.waypoints[i - 1].cell, b = r.waypoints[i].cell;
    const double dr = a.row - b.row, dc = a.col - b.col;
    len += std::sqrt(dr * dr + dc * dc);  // recomputed here on purpose, not step_length
  }
  return len;
}

}  // namespace

PlanMetrics compute_metrics(const HeatGraph& g, const Fleet& fleet, const Plan& plan) {
  PlanMetrics m;
  std::vector<uint8_t> seen(size_t(g.rows()) * g.cols(), 0);
  for (size_t u = 0; u < plan.routes.size(); ++u) {
    const Route& r = plan.routes[u];
    const Budget b = u < fleet.uavs.size() ? fleet.uavs[u].budget : Budget{};
    UavMetrics um;
    for (const Waypoint& w : r.waypoints) {
      if (!covers(w) || !g.inside(w.cell)) continue;
      uint8_t& s = seen[size_t(g.index(w.cell))];
      ++um.covered_cells;
      if (s) continue;  // a double cover gains nothing (check_plan reports it)
      s = 1;
      um.reward += g.reward(w.cell);
    }
    um.length_cells = segment_sum(r);
    um.length_m = um.length_cells * b.cell_size_m;
    um.duration_s = route_flight_times(r, b).duration_s;
    m.total_reward += um.reward;
    m.total_length_m += um.length_m;
    m.uavs.push_back(um);
  }
  m.covered_cells = int(std::count(seen.begin(), seen.end(), uint8_t(1)));
  m.cover_rate = g.vertex_count() ? double(m.covered_cells) / g.vertex_count() : 0.0;
  m.upper_bound = reward_upper_bound(g, fleet);
  m.bound_ratio = m.upper_bound > 0 ? m.total_reward / m.upper_bound : 0.0;
  return m;
}

long max_cells(const Budget& b) {
  long k = std::numeric_limits<long>::max();
  if (std::isfinite(b.max_length_cells)) k = long(std::floor(b.max_length_cells + 1e-9)) + 1;
  if (std::isfinite(b.max_time_s)) {
    // k cells need k - 1 legs of at least one cell each in the budget's bound (Fleet.hpp).
    const double step_s = b.time_per_cell_s();
    const double kt = std::floor((b.max_time_s - b.departure_s - b.arrival_s + step_s + 1e-9) / (step_s + b.hover_s));
    k = std::min(k, long(std::max(0.0, kt)));
  }
  return std::max(0L, k);
}

double reward_upper_bound(const HeatGraph& g, const Fleet& fleet) {
  long k = 0;
  for (const Uav& u : fleet.uavs) {
    const long c = max_cells(u.budget);
    k = (c > std::numeric_limits<long>::max() - k) ? std::numeric_limits<long>::max() : k + c;
  }
  std::vector<double> r;
  r.reserve(size_t(g.vertex_count()));
  for (int i = 0; i < g.rows() * g.cols(); ++i) {
    const Cell c = g.cell(i);
    if (g.usable(c) && g.reward(c) > 0) r.push_back(g.reward(c));
  }
  if (k < long(r.size())) {
    std::nth_element(r.begin(), r.begin() + k, r.end(), std::greater<double>());
    r.resize(size_t(k));
  }
  double s = 0;
  for (double x : r) s += x;
  return s;
}

VehicleProfile budget_vehicle(const Budget& b) {
  VehicleProfile v;
  v.cruise_speed_mps = b.speed_mps;
  v.accel_mps2 = b.accel_mps2;
  v.decel_mps2 = b.decel_mps2;
  v.turn_speed_mps = b.turn_speed_mps;
  v.hover_s = b.hover_s;
  // Departure and arrival as fixed times (climb and descent already folded in).
  v.takeoff_s = b.departure_s;
  v.landing_s = b.arrival_s;
  return v;
}

FlightTimes route_flight_times(const Route& route, const Budget& b) {
  std::vector<FlightPoint> pts;
  pts.reserve(route.waypoints.size());
  for (size_t i = 0; i < route.waypoints.size(); ++i) {
    FlightPoint p;
    p.hover = covers(route.waypoints[i]);
    if (i > 0) p.leg_m = step_length(route.waypoints[i - 1].cell, route.waypoints[i].cell) * b.cell_size_m * b.ground_factor;
    pts.push_back(p);
  }
  return flight_times(pts, budget_vehicle(b), 0.0);
}

std::vector<double> waypoint_eta_s(const Route& route, const Budget& b) { return route_flight_times(route, b).eta_s; }

std::vector<double> time_to_reward(const HeatGraph& g, const Fleet& fleet, const Plan& plan,
                                   const std::vector<double>& targets) {
  std::vector<std::pair<double, double>> events;  // (time, reward)
  std::vector<uint8_t> seen(size_t(g.rows()) * g.cols(), 0);
  for (size_t u = 0; u < plan.routes.size() && u < fleet.uavs.size(); ++u) {
    const Route& r = plan.routes[u];
    const std::vector<double> eta = waypoint_eta_s(r, fleet.uavs[u].budget);
    for (size_t i = 0; i < r.waypoints.size(); ++i) {
      const Waypoint& w = r.waypoints[i];
      if (!covers(w) || !g.inside(w.cell)) continue;
      uint8_t& s = seen[size_t(g.index(w.cell))];
      if (s) continue;
      s = 1;
      events.emplace_back(eta[i] + fleet.uavs[u].budget.hover_s, g.reward(w.cell));
    }
  }
  std::stable_sort(events.begin(), events.end(),
                   [](const auto& a, const auto& b) { return a.first < b.first; });
  std::vector<double> out(targets.size(), std::numeric_limits<double>::quiet_NaN());
  double acc = 0;
  for (const auto& [t, r] : events) {
    acc += r;
    for (size_t k = 0; k < targets.size(); ++k)
      if (std::isnan(out[k]) && acc >= targets[k] - 1e-9) out[k] = t;
  }
  return out;
}

std::vector<std::string> check_plan(const HeatGraph& g, const Fleet& fleet, const Plan& plan) {
  return check_plan(g, fleet, plan, false);
}

std::vector<std::string> check_plan(const HeatGraph& g, const Fleet& fleet, const Plan& plan, bool repeat_passes) {
  std::vector<std::string> problems;
  auto bad = [&](size_t u, const std::string& what) {
    problems.push_back("uav " + std::to_string(u + 1) + ": " + what);
  };
  if (plan.routes.size() != fleet.uavs.size())
    problems.push_back("plan has " + std::to_string(plan.routes.size()) + " routes for " +
                       std::to_string(fleet.uavs.size()) + " UAVs");
  std::vector<int> cover_count(size_t(g.rows()) * g.cols(), 0);
  for (size_t u = 0; u < plan.routes.size() && u < fleet.uavs.size(); ++u)
    for (const Waypoint& w : plan.routes[u].waypoints)
      if (covers(w) && g.inside(w.cell)) ++cover_count[size_t(g.index(w.cell))];
  for (size_t u = 0; u < plan.routes.size() && u < fleet.uavs.size(); ++u) {
    const Route& r = plan.routes[u];
    const Uav& uav = fleet.uavs[u];
    if (r.waypoints.empty()) {
      bad(u, "no waypoints");
      continue;
    }
    if (r.waypoints.front().cell != uav.start) bad(u, "does not start at its start cell");
    int covered = 0;
    std::vector<uint8_t> mine;  // repeat_passes: the cells this route passed
    if (repeat_passes) mine.assign(cover_count.size(), 0);
    for (size_t i = 0; i < r.waypoints.size(); ++i) {
      const Waypoint& w = r.waypoints[i];
      const std::string at = "waypoint " + std::to_string(i);
      if (!g.usable(w.cell)) {
        bad(u, at + " is not on a usable cell");
        continue;
      }
      if (i > 0 && !g.segment_clear(r.waypoints[i - 1].cell, w.cell))
        bad(u, at + ": segment touches a no-fly cell");
      if (covers(w)) {
        ++covered;
        if (g.precovered(w.cell)) bad(u, at + ": covers a cell searched before this plan (--covered)");
        if (repeat_passes) {
          uint8_t& m = mine[size_t(g.index(w.cell))];
          if (m) bad(u, at + ": cell covered twice by one route");
          m = 1;
          if (std::fabs(w.reward - g.reward(w.cell)) > 1e-9 && w.reward != 0) bad(u, at + ": reward differs from the graph");
        } else {
          if (cover_count[size_t(g.index(w.cell))] > 1) bad(u, at + ": cell covered more than once");
          if (std::fabs(w.reward - g.reward(w.cell)) > 1e-9) bad(u, at + ": reward differs from the graph");
        }
        if (i > 0 && w.kind == WaypointKind::Launch) bad(u, at + ": launch waypoint after the start");
      } else {
        if (w.reward != 0) bad(u, at + ": transit with a reward");
        // A detour around no-fly zones turns at cells nobody needs to search; without
        // no-fly cells a transit waypoint is always a cell covered before (RouteBuilder).
        if (cover_count[size_t(g.index(w.cell))] == 0 && !g.has_blocked() && !g.precovered(w.cell) &&
            w.cell != uav.end_cell())
          bad(u, at + ": transit over a cell nobody covers");
      }
    }
    const double len = segment_sum(r);
    if (!uav.budget.fits(len, covered))
      bad(u, "over budget (length " + std::to_string(len) + " cells, " + std::to_string(covered) +
                 " covered cells)");
    if (uav.return_to_start && r.waypoints.back().cell != uav.end_cell()) bad(u, "does not return to its start");
  }
  return problems;
}

}  // namespace heatcover::plan
