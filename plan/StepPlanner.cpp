#include "plan/StepPlanner.hpp"

#include <algorithm>
#include <cmath>

#include "core/Error.hpp"
#include "core/ErrorContext.hpp"

namespace heatcover::plan {
namespace {

// Fraction of the fleet's budget used so far (for progress only).
double used_fraction(const std::vector<RouteBuilder>& b, const Fleet& fleet) {
  double used = 0, total = 0;
  for (size_t i = 0; i < b.size(); ++i) {
    const Budget& bu = fleet.uavs[i].budget;
    double cap = bu.max_length_cells;
    if (!std::isfinite(cap)) cap = bu.max_time_s * bu.speed_mps / bu.cell_size_m;
    if (!std::isfinite(cap) || cap <= 0) continue;
    used += std::min(b[i].length_cells(), cap);
    total += cap;
  }
  return total > 0 ? used / total : 0.0;
}

}  // namespace

Plan StepPlanner::plan(const HeatGraph& graph, const Fleet& fleet, const PlannerOptions& options,
                       const ProgressFn& progress) const {
  const ScopedStage stage("plan");
  Plan out;
  out.algorithm = name();
  if (fleet.uavs.empty()) return out;
  for (const Uav& u : fleet.uavs)
    if (!std::isfinite(u.budget.max_length_cells) && !std::isfinite(u.budget.max_time_s))
      fail(ExitCode::Usage, "", "a UAV has neither a length nor a time budget");
  CoveredSet covered(graph);
  std::vector<RouteBuilder> builders;
  builders.reserve(fleet.uavs.size());
  for (const Uav& u : fleet.uavs) builders.emplace_back(graph, u, covered);
  std::unique_ptr<StepPolicy> policy = make_policy(graph, fleet, options, covered);

  const int n = int(builders.size());
  std::vector<char> active(n, 1);
  // Every move has length >= 1, so a finite budget ends every route; this cap only guards
  // against a policy bug looping on a time-only budget with zero speed.
  const long max_moves = 8L * graph.rows() * graph.cols() + 1000;
  std::vector<long> moves(n, 0);
  long total_moves = 0;
  auto step = [&](int u) {
    const std::optional<Cell> c = policy->next(u, builders[u]);
    if (!c || ++moves[u] > max_moves) {
      active[u] = 0;
      return;
    }
    if (!builders[u].can_move_to(*c))
      fail(ExitCode::Internal, "", name() + ": a step does not fit the budget");
    const bool fresh = !covered.covered(*c);
    builders[u].move_to(*c);
    policy->on_move(u, *c, fresh);
    if ((++total_moves & 1023) == 0)
      report_progress(progress, used_fraction(builders, fleet), name());
  };
  if (options.order == FleetOrder::RoundRobin) {
    int live = n;
    while (live > 0) {
      live = 0;
      for (int u = 0; u < n; ++u) {
        if (!active[u]) continue;
        step(u);
        live += active[u];
      }
    }
  } else {
    for (int u = 0; u < n; ++u)
      while (active[u]) step(u);
  }
  for (int u = 0; u < n; ++u) {
    if (fleet.uavs[u].return_to_start) builders[u].close_loop();
    out.routes.push_back(builders[u].take());
  }
  report_progress(progress, 1.0, name());
  return out;
}

}  // namespace heatcover::plan
