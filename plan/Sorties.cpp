#include "plan/Sorties.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <functional>
#include <numeric>

#include "core/Cancel.hpp"
#include "core/Error.hpp"
#include "core/ErrorContext.hpp"
#include "plan/Best.hpp"
#include "plan/Metrics.hpp"
#include "plan/PlannerRegistry.hpp"

namespace heatcover::plan {
namespace {

double plan_reward(const Plan& p) {
  double r = 0;
  for (const auto& route : p.routes) r += route_reward(route);
  return r;
}

double sortie_reward(const Plan& p, const Fleet& vehicles, int sortie) {
  double r = 0;
  for (size_t v = 0; v < p.routes.size() && v < vehicles.uavs.size(); ++v)
    if (vehicles.uavs[v].sortie == sortie) r += route_reward(p.routes[v]);
  return r;
}

bool same_budget(const Budget& a, const Budget& b) {
  return a.max_length_cells == b.max_length_cells && a.max_time_s == b.max_time_s &&
         a.cell_size_m == b.cell_size_m && a.speed_mps == b.speed_mps && a.hover_s == b.hover_s &&
         a.ground_factor == b.ground_factor && a.accel_mps2 == b.accel_mps2 && a.decel_mps2 == b.decel_mps2 &&
         a.turn_speed_mps == b.turn_speed_mps && a.departure_s == b.departure_s && a.arrival_s == b.arrival_s &&
         a.altitude_m == b.altitude_m && a.wind_mps == b.wind_mps && a.wind_closed == b.wind_closed &&
         a.wind_extra_s_per_m == b.wind_extra_s_per_m;
}

PlannerOptions share(const PlannerOptions& o, double fraction) {
  PlannerOptions s = o;
  if (s.time_limit_s > 0) s.time_limit_s = std::max(0.01, o.time_limit_s * fraction);
  return s;
}

Fleet with_return(const Fleet& uavs) {
  Fleet f = uavs;
  for (auto& u : f.uavs) u.return_to_start = true;
  return f;
}

// The cells covered (launch or cover) by the routes.
std::vector<Cell> covered_cells(const Plan& p) {
  std::vector<Cell> out;
  for (const auto& r : p.routes)
    for (const auto& w : r.waypoints)
      if (w.kind != WaypointKind::Transit) out.push_back(w.cell);
  return out;
}

bool fits(const Uav& uav, const Route& r) {
  return uav.budget.fits(route_length_cells(r), route_covered_cells(r));
}

// Waypoint kinds and rewards in vehicle order: the first vehicle at a cell covers it, any
// later visit is a transit; a route that then needs one more hover than it was planned
// with (a later sortie whose route moved to the launch-owning slot) drops its last cover
// cells until it fits. Without no-fly cells, transits over cells nobody covers any more are
// removed (the straight way past them is shorter and clear).
void relabel(const HeatGraph& g, const Fleet& vehicles, Plan& plan) {
  std::vector<uint8_t> covered(size_t(g.rows()) * g.cols(), 0);
  for (size_t v = 0; v < plan.routes.size(); ++v) {
    auto& wps = plan.routes[v].waypoints;
    for (size_t i = 0; i < wps.size(); ++i) {
      Waypoint& w = wps[i];
      const size_t at = size_t(g.index(w.cell));
      const bool wants = w.kind != WaypointKind::Transit || i == 0;
      if (wants && !covered[at]) {
        w.kind = i == 0 ? WaypointKind::Launch : WaypointKind::Cover;
        w.reward = g.reward(w.cell);
        covered[at] = 1;
      } else {
        w.kind = WaypointKind::Transit;
        w.reward = 0;
      }
    }
    while (!fits(vehicles.uavs[v], plan.routes[v])) {
      size_t last = 0;
      for (size_t i = 1; i < wps.size(); ++i)
        if (wps[i].kind == WaypointKind::Cover) last = i;
      if (last == 0) break;  // cannot happen: the route fitted with its launch a transit
      covered[size_t(g.index(wps[last].cell))] = 0;
      if (g.has_blocked()) {
        wps[last].kind = WaypointKind::Transit;
        wps[last].reward = 0;
      } else {
        wps.erase(wps.begin() + long(last));
      }
    }
  }
  if (g.has_blocked()) return;
  for (auto& r : plan.routes) {
    auto& wps = r.waypoints;
    std::vector<Waypoint> kept;
    for (size_t i = 0; i < wps.size(); ++i) {
      const Waypoint& w = wps[i];
      const bool last = i + 1 == wps.size();
      if (i > 0 && !last && w.kind == WaypointKind::Transit && !covered[size_t(g.index(w.cell))]) continue;
      if (!kept.empty() && kept.back().cell == w.cell && w.kind == WaypointKind::Transit) continue;
      kept.push_back(w);
    }
    wps = std::move(kept);
  }
}

// The later sorties of a naive loop after `first` (the first sortie's n routes).
Plan naive_after(const HeatGraph& g, const Fleet& base, int sorties, const std::string& algorithm,
                 const PlannerOptions& options, Plan first) {
  Plan out = std::move(first);
  std::unique_ptr<Planner> planner = make_planner(algorithm);
  std::vector<Cell> done = covered_cells(out);
  for (int s = 2; s <= sorties; ++s) {
    const HeatGraph gs = without_cells(g, done);
    Plan p;
    try {
      p = planner->plan(gs, base, options, no_progress());
    } catch (const Error& e) {
      // Ctrl-C: the sorties not planned yet stay on the ground (a route that never leaves its
      // launch); the joint search then stops at once and the best plan so far is kept.
      if (e.code() != ExitCode::Interrupted || !cancel_requested()) throw;
      p.routes.clear();
      for (const auto& u : base.uavs) p.routes.push_back(Route{{Waypoint{u.start, WaypointKind::Transit, 0}}});
    }
    for (auto& r : p.routes) {
      for (const auto& w : r.waypoints)
        if (w.kind != WaypointKind::Transit && gs.reward(w.cell) != 0) done.push_back(w.cell);
      out.routes.push_back(std::move(r));
    }
  }
  return out;
}

// Routes of the given vehicles [from, to) as a plan.
Plan slice(const Plan& p, size_t from, size_t to) {
  Plan s;
  s.algorithm = p.algorithm;
  s.routes.assign(p.routes.begin() + long(from), p.routes.begin() + long(to));
  return s;
}

}  // namespace

Fleet sortie_fleet(const Fleet& uavs, int sorties) {
  Fleet f;
  for (int s = 1; s <= sorties; ++s)
    for (size_t u = 0; u < uavs.uavs.size(); ++u) {
      Uav v = uavs.uavs[u];
      v.return_to_start = true;
      v.uav = int(u);
      v.sortie = s;
      f.uavs.push_back(v);
    }
  return f;
}

HeatGraph without_cells(const HeatGraph& g, const std::vector<Cell>& cells) {
  std::vector<double> reward = g.rewards();
  std::vector<uint8_t> in_graph(reward.size(), 0), blocked(reward.size(), 0);
  for (int r = 0; r < g.rows(); ++r)
    for (int c = 0; c < g.cols(); ++c) {
      const size_t i = size_t(g.index({r, c}));
      in_graph[i] = g.in_graph({r, c}) ? 1 : 0;
      blocked[i] = g.blocked({r, c}) ? 1 : 0;
    }
  for (const Cell& c : cells)
    if (g.inside(c)) reward[size_t(g.index(c))] = 0;
  HeatGraph out = HeatGraph::from_rewards(g.rows(), g.cols(), std::move(reward), std::move(in_graph));
  if (g.has_blocked()) out.set_blocked(blocked);
  return out;
}

void order_sorties(const HeatGraph& g, const Fleet& vehicles, int n, Plan& plan) {
  const int sorties = n > 0 ? int(vehicles.uavs.size()) / n : 0;
  std::vector<uint8_t> grouped(size_t(n), 0);
  for (int u = 0; u < n; ++u) {
    if (grouped[size_t(u)]) continue;
    // The UAVs whose routes are interchangeable with u's: same launch cell and budget.
    std::vector<int> group;
    for (int w = u; w < n; ++w)
      if (!grouped[size_t(w)] && vehicles.uavs[size_t(w)].start == vehicles.uavs[size_t(u)].start &&
          same_budget(vehicles.uavs[size_t(w)].budget, vehicles.uavs[size_t(u)].budget))
        group.push_back(w), grouped[size_t(w)] = 1;
    std::vector<size_t> slots;  // vehicle indexes of the group, slot order (sortie, then UAV)
    for (int s = 0; s < sorties; ++s)
      for (int w : group) slots.push_back(size_t(s) * size_t(n) + size_t(w));
    std::vector<Route> routes;
    for (size_t v : slots) routes.push_back(std::move(plan.routes[v]));
    std::vector<size_t> rank(routes.size());
    std::iota(rank.begin(), rank.end(), size_t(0));
    std::stable_sort(rank.begin(), rank.end(),
                     [&](size_t a, size_t b) { return route_reward(routes[a]) > route_reward(routes[b]) + 1e-9; });
    for (size_t k = 0; k < slots.size(); ++k) plan.routes[slots[k]] = std::move(routes[rank[k]]);
  }
  relabel(g, vehicles, plan);
}

Plan plan_sorties_naive(const HeatGraph& g, const Fleet& uavs, int sorties, const std::string& algorithm,
                        const PlannerOptions& options) {
  const ScopedStage stage("plan");
  const Fleet base = with_return(uavs);
  Plan first = make_planner(algorithm)->plan(g, base, options, no_progress());
  Plan out = naive_after(g, base, sorties, algorithm, options, std::move(first));
  out.algorithm = algorithm;
  relabel(g, sortie_fleet(uavs, sorties), out);
  return out;
}

Plan plan_sorties(const HeatGraph& g, const Fleet& uavs, int sorties, const std::string& algorithm,
                  const PlannerOptions& options, const ProgressFn& progress, SortieStats* stats) {
  const ScopedStage stage("plan");
  if (sorties < 1) fail(ExitCode::Usage, "", "--sorties must be 1 or more");
  const PlannerEntry& planner = planner_entry(algorithm);
  if (planner.sorties) return planner.sorties(g, uavs, sorties, options, progress, stats);
  // A planner without its own sortie search: once on the n x K vehicles, then objective 3.
  const Fleet vehicles = sortie_fleet(uavs, sorties);
  const size_t n = uavs.uavs.size();
  SortieStats st;
  Plan p = planner.make()->plan(g, vehicles, options, progress);
  order_sorties(g, vehicles, int(n), p);
  st.joint_reward = plan_reward(p);
  if (stats) *stats = st;
  return p;
}

Plan plan_sorties_best(const HeatGraph& g, const Fleet& uavs, int sorties, const PlannerOptions& options,
                       const ProgressFn& progress, SortieStats* stats) {
  const ScopedStage stage("plan");
  if (sorties < 1) fail(ExitCode::Usage, "", "--sorties must be 1 or more");
  const std::string algorithm = "best";
  const Fleet base = with_return(uavs);
  const Fleet vehicles = sortie_fleet(uavs, sorties);
  const size_t n = uavs.uavs.size();
  SortieStats st;
  // 1. The single-sortie plan: the floor for the first sorties.
  const Plan single = BestPlanner().plan(g, base, share(options, 0.4), scaled(progress, 0, 0.4));
  st.single_reward = plan_reward(single);
  // 2. The naive loop, then the joint search over all n x K vehicles from it.
  Plan naive = naive_after(g, base, sorties, algorithm, share(options, 0.2 / std::max(1, sorties - 1)), single);
  naive.algorithm = "best";
  relabel(g, vehicles, naive);
  st.naive_reward = plan_reward(naive);
  Plan joint = plan_best(g, vehicles, share(options, 0.3), scaled(progress, 0.6, 0.9), naive);
  order_sorties(g, vehicles, int(n), joint);
  st.joint_reward = plan_reward(joint);
  order_sorties(g, vehicles, int(n), naive);

  std::vector<Plan> candidates{naive};
  if (sortie_reward(joint, vehicles, 1) >= st.single_reward - 1e-9) {
    candidates.push_back(joint);
  } else if (sorties > 1) {
    // 3. Front-loading: the single-sortie plan flies first; the later sorties are
    // re-optimised together on what it leaves, from the joint plan's later routes.
    st.front_loaded = true;
    const std::vector<Cell> first_cells = covered_cells(single);
    const HeatGraph rest = without_cells(g, first_cells);
    Plan later = slice(joint, n, joint.routes.size());
    for (auto& r : later.routes)
      for (auto& w : r.waypoints)
        if (w.kind != WaypointKind::Transit && rest.reward(w.cell) == 0) w.kind = WaypointKind::Transit, w.reward = 0;
    Fleet later_fleet;
    later_fleet.uavs.assign(vehicles.uavs.begin() + long(n), vehicles.uavs.end());
    const Plan improved = plan_best(rest, later_fleet, share(options, 0.1), no_progress(), later);
    Plan front = single;
    for (const auto& r : improved.routes) front.routes.push_back(r);
    front.algorithm = "best";
    order_sorties(g, vehicles, int(n), front);
    candidates.push_back(front);
  }
  size_t best = 0;
  for (size_t k = 1; k < candidates.size(); ++k) {
    const double r = plan_reward(candidates[k]), rb = plan_reward(candidates[best]);
    if (sortie_reward(candidates[k], vehicles, 1) < st.single_reward - 1e-9) continue;
    if (r > rb + 1e-9 || (r > rb - 1e-9 && sortie_reward(candidates[k], vehicles, 1) >
                                                sortie_reward(candidates[best], vehicles, 1) + 1e-9))
      best = k;
  }
  Plan out = std::move(candidates[best]);
  out.algorithm = "best";
  if (stats) *stats = st;
  return out;
}

double closed_route_reward_bound(const HeatGraph& g, const Fleet& vehicles) {
  struct Site {
    Cell start;
    double reach = 0;
    long cells = 0;
  };
  std::vector<Site> sites;
  long all_cells = 0;
  for (const Uav& u : vehicles.uavs) {
    const Budget& b = u.budget;
    double len = b.max_length_cells;
    if (std::isfinite(b.max_time_s)) len = std::min(len, (b.max_time_s - b.departure_s - b.arrival_s) / b.time_per_cell_s());
    const long c = std::min(max_cells(b), long(g.vertex_count()));
    auto it = std::find_if(sites.begin(), sites.end(), [&](const Site& s) { return s.start == u.start; });
    if (it == sites.end()) sites.push_back({u.start, 0, 0}), it = sites.end() - 1;
    it->reach = std::max(it->reach, len / 2);
    it->cells += c;
    all_cells += c;
  }
  auto top = [](std::vector<double> r, long k) {
    if (k < long(r.size())) {
      std::nth_element(r.begin(), r.begin() + k, r.end(), std::greater<double>());
      r.resize(size_t(k));
    }
    return std::accumulate(r.begin(), r.end(), 0.0);
  };
  std::vector<double> any;
  std::vector<std::vector<double>> per(sites.size());
  for (int i = 0; i < g.rows() * g.cols(); ++i) {
    const Cell c = g.cell(i);
    if (!g.usable(c) || g.reward(c) <= 0) continue;
    bool reached = false;
    for (size_t s = 0; s < sites.size(); ++s)
      if (step_length(c, sites[s].start) <= sites[s].reach + 1e-9) per[s].push_back(g.reward(c)), reached = true;
    if (reached) any.push_back(g.reward(c));
  }
  double sum = 0;
  for (size_t s = 0; s < sites.size(); ++s) sum += top(per[s], sites[s].cells);
  return std::min(sum, top(any, all_cells));
}

void schedule_sorties(Fleet& vehicles, int n, const std::vector<double>& duration_s, double turnaround_s) {
  for (size_t v = size_t(n); v < vehicles.uavs.size(); ++v) {
    const size_t prev = v - size_t(n);
    vehicles.uavs[v].start_s = vehicles.uavs[prev].start_s + (prev < duration_s.size() ? duration_s[prev] : 0.0) +
                               turnaround_s;
  }
}

std::vector<double> reward_by_time(const std::vector<double>& eta_s, const std::vector<double>& reward,
                                   double t0, double t1, const std::vector<double>& fractions) {
  std::vector<double> out;
  for (double f : fractions) {
    const double t = t0 + f * (t1 - t0);
    double r = 0;
    for (size_t i = 0; i < eta_s.size() && i < reward.size(); ++i)
      if (eta_s[i] <= t + 1e-9) r += reward[i];
    out.push_back(r);
  }
  return out;
}

}  // namespace heatcover::plan
