#pragma once
// Small helpers for the planner tests: one-row and tiny maps from rewards, fleets, and
// route printing for failure messages.
#include <sstream>
#include <string>
#include <vector>

#include "plan/Fleet.hpp"
#include "plan/HeatGraph.hpp"
#include "core/Error.hpp"
#include "plan/Planner.hpp"
#include "plan/Route.hpp"

namespace heatcover::plan::test {

inline HeatGraph row_map(const std::vector<double>& rewards) {
  return HeatGraph::from_rewards(1, int(rewards.size()), rewards);
}

inline Uav uav_at(int row, int col, double d_m) {
  Uav u;
  u.start = {row, col};
  u.budget.max_length_cells = d_m;
  return u;
}

inline std::vector<Cell> cells(const Route& r) {
  std::vector<Cell> out;
  for (const auto& w : r.waypoints) out.push_back(w.cell);
  return out;
}

inline std::vector<int> cols(const Route& r) {
  std::vector<int> out;
  for (const auto& w : r.waypoints) out.push_back(w.cell.col);
  return out;
}

inline std::string describe(const Route& r) {
  std::ostringstream s;
  for (const auto& w : r.waypoints)
    s << "(" << w.cell.row << "," << w.cell.col << ":" << waypoint_kind_name(w.kind) << ") ";
  return s.str();
}

// The options the hand-checked maps were worked out with (r_th 4, box 5, round-robin).
inline PlannerOptions hand_options() {
  PlannerOptions o;
  o.r_th = 4;
  o.box = 5;
  o.order = FleetOrder::RoundRobin;
  return o;
}

inline Plan run(const std::string& algorithm, const HeatGraph& g, const Fleet& f,
                PlannerOptions o = hand_options()) {
  return make_planner(algorithm)->plan(g, f, o, no_progress());
}

}  // namespace heatcover::plan::test
