#include "plan/Best.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <deque>
#include <exception>
#include <memory>
#include <mutex>
#include <thread>

#include "core/Cancel.hpp"
#include "core/Error.hpp"
#include "core/ErrorContext.hpp"
#include "plan/Lookahead.hpp"
#include "plan/Orienteering.hpp"
#include "plan/Svrec.hpp"
#include "plan/Transit.hpp"

namespace heatcover::plan {
namespace {

// Node positions are cell coordinates (x = col, y = row), so straight distances are
// plan::step_length exactly.
class GridDetours : public DetourOracle {
 public:
  GridDetours(const HeatGraph& g, std::vector<Cell> cells) : g_(g), transit_(g), cells_(std::move(cells)) {}
  double length(int a, int b) const override { return transit_.length(cells_[a], cells_[b]); }
  // The transit cache is not thread-safe: each search thread gets its own.
  std::shared_ptr<const DetourOracle> for_another_thread() const override {
    return std::make_shared<GridDetours>(g_, cells_);
  }
  const GridTransit& transit() const { return transit_; }

 private:
  const HeatGraph& g_;
  GridTransit transit_;
  std::vector<Cell> cells_;
};

double plan_reward(const Plan& p) {
  double r = 0;
  for (const auto& route : p.routes) r += route_reward(route);
  return r;
}

bool route_fits(const HeatGraph& g, const Uav& uav, const Route& r) {
  if (r.waypoints.empty()) return false;
  if (uav.return_to_start && !(r.waypoints.back().cell == uav.end_cell())) return false;
  for (size_t i = 1; i < r.waypoints.size(); ++i)
    if (!g.usable(r.waypoints[i].cell) || !g.segment_clear(r.waypoints[i - 1].cell, r.waypoints[i].cell))
      return false;
  return uav.budget.fits(route_length_cells(r), route_covered_cells(r));
}

// Node cap on huge maps (see Best.hpp): setup time and memory stay bounded.
constexpr size_t kMaxNodes = 200000;

// The rewarding cells nearest the starting plan's waypoints and the launches (8-neighbour
// breadth-first order), at most `cap` of them; empty when every rewarding cell fits.
std::vector<uint8_t> nearest_cells(const HeatGraph& g, const Fleet& fleet, const std::optional<Plan>& start,
                                   const std::vector<uint8_t>& is_launch, size_t cap) {
  auto rewarding = [&](Cell c) { return g.usable(c) && g.reward(c) > 0 && !is_launch[g.index(c)]; };
  size_t total = 0;
  for (int r = 0; r < g.rows(); ++r)
    for (int c = 0; c < g.cols(); ++c) total += rewarding({r, c});
  if (total <= cap) return {};
  std::vector<uint8_t> keep(size_t(g.rows()) * g.cols(), 0), seen(keep.size(), 0);
  std::deque<Cell> queue;
  auto push = [&](Cell c) {
    if (!g.inside(c) || seen[g.index(c)]) return;
    seen[g.index(c)] = 1;
    queue.push_back(c);
  };
  for (const auto& uav : fleet.uavs) push(uav.start);
  if (start)
    for (const auto& route : start->routes)
      for (const auto& w : route.waypoints) push(w.cell);
  size_t kept = 0;
  while (!queue.empty() && kept < cap) {
    const Cell c = queue.front();
    queue.pop_front();
    if (rewarding(c)) keep[g.index(c)] = 1, ++kept;
    for (int dr = -1; dr <= 1; ++dr)
      for (int dc = -1; dc <= 1; ++dc)
        if (dr || dc) push({c.row + dr, c.col + dc});
  }
  return keep;
}

}  // namespace

Plan plan_best(const HeatGraph& g, const Fleet& fleet, const PlannerOptions& options,
               const ProgressFn& progress, const std::optional<Plan>& start, BestStats* stats) {
  const ScopedStage stage("plan");
  const auto t0 = std::chrono::steady_clock::now();
  if (fleet.uavs.empty()) fail(ExitCode::Infeasible, "", "the fleet has no UAV");
  for (const auto& uav : fleet.uavs)
    if (!g.usable(uav.start)) fail(ExitCode::Infeasible, "", "a launch cell is outside the graph or in a no-fly zone");

  // Launch cells: the first UAV at a cell covers it (RouteBuilder semantics).
  std::vector<uint8_t> is_launch(size_t(g.rows()) * g.cols(), 0);
  std::vector<uint8_t> first_at_launch(fleet.uavs.size(), 0);
  for (size_t k = 0; k < fleet.uavs.size(); ++k) {
    const int i = g.index(fleet.uavs[k].start);
    if (!is_launch[i]) first_at_launch[k] = 1;
    is_launch[i] = 1;
  }

  size_t start_cover = 0;
  if (start)
    for (const auto& route : start->routes) start_cover += size_t(route_covered_cells(route));
  const std::vector<uint8_t> near_start =
      nearest_cells(g, fleet, start, is_launch, std::max(kMaxNodes, 2 * start_cover + 1000));

  std::vector<OrienteeringProblem::Node> nodes;
  std::vector<Cell> cells;
  std::vector<int> node_of(size_t(g.rows()) * g.cols(), -1);
  for (int r = 0; r < g.rows(); ++r)
    for (int c = 0; c < g.cols(); ++c) {
      const Cell cell{r, c};
      if (!g.usable(cell) || g.reward(cell) <= 0 || is_launch[g.index(cell)]) continue;
      if (!near_start.empty() && !near_start[g.index(cell)]) continue;
      node_of[g.index(cell)] = int(nodes.size());
      nodes.push_back({double(c), double(r), g.reward(cell)});
      cells.push_back(cell);
    }
  std::vector<OrienteeringVehicle> vehicles;
  for (size_t k = 0; k < fleet.uavs.size(); ++k) {
    const auto& uav = fleet.uavs[k];
    OrienteeringVehicle v;
    v.start_x = uav.start.col, v.start_y = uav.start.row;
    v.has_end = uav.return_to_start;
    v.end_x = uav.end_cell().col, v.end_y = uav.end_cell().row;
    v.budget.max_length = uav.budget.max_length_cells;
    v.budget.max_time = uav.budget.max_time_s - uav.budget.departure_s - uav.budget.arrival_s;
    v.budget.time_per_length = uav.budget.time_per_cell_s();
    v.budget.time_per_visit = uav.budget.hover_s;
    v.budget.base_visits = first_at_launch[k] ? 1 : 0;
    vehicles.push_back(v);
  }
  OrienteeringProblem problem(std::move(nodes), std::move(vehicles));
  for (size_t k = 0; k < fleet.uavs.size(); ++k) {
    cells.push_back(fleet.uavs[k].start);  // start node
    cells.push_back(fleet.uavs[k].end_cell());  // end node (the launch, or a free end)
  }
  std::shared_ptr<GridDetours> detours;
  if (g.has_blocked()) {
    detours = std::make_shared<GridDetours>(g, cells);
    problem.set_detour_oracle(detours);
  }
  problem.build_neighbours(16, 12.0);

  // Starting solution from the given plan: its Cover cells with positive reward, in order.
  OrienteeringSolution init;
  init.routes.assign(fleet.uavs.size(), {});
  double start_reward = 0;
  if (start) {
    start_reward = plan_reward(*start);
    std::vector<uint8_t> taken(problem.customer_count(), 0);
    for (size_t k = 0; k < start->routes.size() && k < fleet.uavs.size(); ++k)
      for (const auto& w : start->routes[k].waypoints) {
        if (w.kind != WaypointKind::Cover || !g.inside(w.cell)) continue;
        const int u = node_of[g.index(w.cell)];
        if (u >= 0 && !taken[u]) taken[u] = 1, init.routes[k].push_back(u);
      }
  }

  OrienteeringOptions o;
  o.seed = options.seed;
  // The time limit covers the whole call: setting up the problem counts.
  o.time_limit_s = options.time_limit_s;
  if (o.time_limit_s > 0)
    o.time_limit_s = std::max(0.01, o.time_limit_s - std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count());
  o.max_iterations = options.max_iterations;
  o.threads = options.threads;
  o.exchange_every = options.exchange_every;
  o.asynchronous = options.async_proposals;
  o.keep_going = [&](double fraction) {
    if (cancel_requested()) return false;
    return !progress || progress(fraction, "optimising");
  };
  OrienteeringStats ost;
  const OrienteeringSolution sol = solve_orienteering(problem, init, o, &ost);

  // Back to waypoints: straight segments, detours as transit waypoints.
  Plan out;
  out.algorithm = "best";
  CoveredSet covered(g);
  for (size_t k = 0; k < fleet.uavs.size(); ++k) {
    const Uav& uav = fleet.uavs[k];
    Route route;
    Waypoint launch{uav.start, first_at_launch[k] ? WaypointKind::Launch : WaypointKind::Transit,
                    first_at_launch[k] ? g.reward(uav.start) : 0.0};
    covered.cover(uav.start);
    route.waypoints.push_back(launch);
    auto fly_to = [&](Cell to) {
      const Cell from = route.waypoints.back().cell;
      if (detours && !g.segment_clear(from, to)) {
        const std::vector<Cell> p = detours->transit().path(from, to);
        for (size_t i = 1; i + 1 < p.size(); ++i) route.waypoints.push_back({p[i], WaypointKind::Transit, 0});
      }
    };
    for (int u : sol.routes[k]) {
      const Cell c = cells[u];
      fly_to(c);
      route.waypoints.push_back({c, WaypointKind::Cover, g.reward(c)});
      covered.cover(c);
    }
    if (uav.return_to_start && !(route.waypoints.back().cell == uav.end_cell())) {
      fly_to(uav.end_cell());
      route.waypoints.push_back({uav.end_cell(), WaypointKind::Transit, 0});
    }
    // Rounding guard: the model and the waypoints sum the same lengths, but in another
    // order; drop the last cover cells if that ever tips a route over its budget.
    while (!route_fits(g, uav, route) && route.waypoints.size() > 1) {
      Route shorter;
      shorter.waypoints.push_back(route.waypoints.front());
      std::vector<Cell> keep;
      for (size_t i = 1; i < route.waypoints.size(); ++i)
        if (route.waypoints[i].kind == WaypointKind::Cover) keep.push_back(route.waypoints[i].cell);
      if (keep.empty()) {
        route = shorter;
        break;
      }
      keep.pop_back();
      route = shorter;
      for (Cell c : keep) {
        fly_to(c);
        route.waypoints.push_back({c, WaypointKind::Cover, g.reward(c)});
      }
      if (uav.return_to_start && !(route.waypoints.back().cell == uav.end_cell())) {
        fly_to(uav.end_cell());
        route.waypoints.push_back({uav.end_cell(), WaypointKind::Transit, 0});
      }
    }
    out.routes.push_back(std::move(route));
  }
  if (start && plan_reward(*start) > plan_reward(out) + 1e-9) {
    out = *start;
    out.algorithm = "best";
  }
  if (stats) {
    stats->start_reward = start ? start_reward : ost.initial_score;
    stats->final_reward = plan_reward(out);
    stats->iterations = ost.iterations;
    stats->seconds = ost.seconds;
    stats->adoptions = ost.adoptions;
  }
  return out;
}

namespace {

// Look-ahead walks tried as starting plans, most useful first: the sequential ones by a
// greedy selection on the bench best maps (heatcover bench best --iterations 0 with each
// depth and rate alone), the round-robin ones (fleets only) added after them because
// they won on some dense 6-UAV maps (mean starting ratio 1.101 -> 1.107 on those rows).
struct WalkSetting {
  int depth;
  double rate;
  bool round_robin;  // fleets only: UAVs take steps in turn instead of one after another
};
constexpr WalkSetting kWalks[] = {{4, 4.0, false}, {5, 4.0, false}, {4, 4.0, true}, {5, 6.0, false},
                                  {3, 5.0, false}, {5, 4.0, true},  {3, 6.0, false}, {4, 3.0, false}};
// Without a time limit (a fixed iteration count), the first ones only, so runs repeat.
constexpr size_t kUntimedWalks = 4;
// Share of the time limit the starting plans may use; the search gets the rest.
constexpr double kStartShare = 0.3;

}  // namespace

Plan best_starting_plan(const HeatGraph& graph, const Fleet& fleet, const PlannerOptions& options) {
  const ScopedStage stage("plan");
  using Clock = std::chrono::steady_clock;
  const auto t0 = Clock::now();
  auto elapsed = [&] { return std::chrono::duration<double>(Clock::now() - t0).count(); };
  Plan best = Svrec().plan(graph, fleet, options, no_progress());
  double best_r = plan_reward(best);
  const bool timed = options.time_limit_s > 0;
  const double share_s = kStartShare * options.time_limit_s;
  // The walk is chaotic in depth and rate (a small change sends a UAV another way), so
  // several settings are tried and the richest plan kept. With a time limit, a walk whose
  // predicted cost (seconds per planned move, measured on the walks so far, x8 per depth
  // level) would overrun the share is skipped, and one that overruns anyway is abandoned.
  double moves = 0;
  for (const auto& r : best.routes) moves += double(r.waypoints.size());
  std::vector<WalkSetting> walks;
  for (const WalkSetting& w : kWalks) {
    if (w.round_robin && fleet.uavs.size() < 2) continue;  // the same walk as sequential
    if (!timed && walks.size() >= kUntimedWalks) break;
    walks.push_back(w);
  }
  // With options.threads > 1 the walks run in parallel, taken in the list's order; the
  // richest plan wins, ties to the earlier walk (as one after another), so without a time
  // limit the starting plan is the same for every thread count.
  std::mutex mutex;
  size_t next = 0;
  bool stop = false;
  double s_per_move_depth3 = 0;  // measured cost, normalised to depth 3
  std::vector<std::optional<Plan>> plans(walks.size());
  std::exception_ptr error;
  auto work = [&] {
    for (;;) {
      size_t i = 0;
      double predicted = 0;
      {
        std::lock_guard<std::mutex> lock(mutex);
        if (stop || next >= walks.size()) return;
        i = next++;
        predicted = s_per_move_depth3 > 0 ? s_per_move_depth3 * std::pow(8.0, walks[i].depth - 3) * moves : 0;
      }
      const WalkSetting& w = walks[i];
      if (timed && elapsed() + predicted > share_s) continue;
      LookaheadOptions lo;
      lo.depth = w.depth;
      lo.rate = w.rate;
      if (timed) lo.deadline = t0 + std::chrono::duration_cast<Clock::duration>(std::chrono::duration<double>(share_s));
      const double w0 = elapsed();
      const ProgressFn deadline = [&](double, const std::string&) { return !timed || elapsed() <= share_s; };
      try {
        PlannerOptions wo = options;
        if (w.round_robin) wo.order = FleetOrder::RoundRobin;
        plans[i] = Lookahead(lo).plan(graph, fleet, wo, deadline);
      } catch (const Error& e) {
        // Ctrl-C: the optimiser is anytime from here on; keep the richest plan so far (the
        // search then stops at once and returns it). A walk past its deadline: try the next.
        std::lock_guard<std::mutex> lock(mutex);
        if (e.code() != ExitCode::Interrupted) error = std::current_exception(), stop = true;
        if (cancel_requested()) stop = true;
      } catch (...) {
        std::lock_guard<std::mutex> lock(mutex);
        error = std::current_exception(), stop = true;
      }
      const double spent = elapsed() - w0;
      std::lock_guard<std::mutex> lock(mutex);
      if (moves > 0) s_per_move_depth3 = std::max(s_per_move_depth3, spent / moves / std::pow(8.0, w.depth - 3));
    }
  };
  const int threads = std::max(1, std::min(options.threads, int(walks.size())));
  {
    std::vector<std::thread> pool;
    for (int k = 1; k < threads; ++k) pool.emplace_back(carry_stages(work));
    work();
    for (auto& t : pool) t.join();
  }
  if (error) std::rethrow_exception(error);
  for (auto& walk : plans) {
    if (!walk) continue;
    const double r = plan_reward(*walk);
    if (r > best_r + 1e-9) best = std::move(*walk), best_r = r;
  }
  return best;
}

Plan BestPlanner::plan(const HeatGraph& graph, const Fleet& fleet, const PlannerOptions& options,
                       const ProgressFn& progress) const {
  const ScopedStage stage("plan");
  // The time limit covers the starting plan too.
  const auto t0 = std::chrono::steady_clock::now();
  const std::optional<Plan> start = best_starting_plan(graph, fleet, options);
  PlannerOptions rest = options;
  if (rest.time_limit_s > 0)
    rest.time_limit_s = std::max(0.01, rest.time_limit_s - std::chrono::duration<double>(
                                                               std::chrono::steady_clock::now() - t0).count());
  return plan_best(graph, fleet, rest, progress, start);
}

}  // namespace heatcover::plan
