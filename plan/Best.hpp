#pragma once
// `--algorithm best`: the fleet's coverage as a team orienteering problem on the cells
// with positive reward, improved by the orienteering search (plan/Orienteering.hpp)
// from a starting plan (SVReC's when available, else a greedy insertion), within the
// time limit or iteration count of PlannerOptions. Anytime: the time limit, the progress
// callback returning false or Ctrl-C (core/Cancel.hpp) end the search with the best plan
// so far. Never returns less total reward than the starting plan.
//
// Grid details: a node per usable cell with reward > 0 (launch cells excluded: the launch
// counts as covered by the first UAV there); distance = straight segment length in cell
// units, or the shortest flyable detour (plan/Transit.hpp) when the segment touches a
// no-fly cell, the detour's cells becoming transit waypoints. With a time budget a
// covered cell costs its hover time; with return_to_start the way home is counted.
// Huge maps: the nodes are capped at max(200000, 2 x the starting plan's cover cells),
// keeping the rewarding cells nearest the starting routes and launches, so setup stays
// bounded (a 2000 x 2000 map with 50 UAVs) while the search keeps its neighbourhood.
#include <optional>

#include "plan/Planner.hpp"

namespace heatcover::plan {

struct BestStats {
  double start_reward = 0;  // reward of the starting plan
  double final_reward = 0;
  long iterations = 0;
  double seconds = 0;
  long adoptions = 0;  // OrienteeringStats::adoptions
};

// start: a plan to improve (for example SVReC's on the same input); nullopt builds a
// greedy insertion plan first.
Plan plan_best(const HeatGraph& graph, const Fleet& fleet, const PlannerOptions& options,
               const ProgressFn& progress, const std::optional<Plan>& start = std::nullopt,
               BestStats* stats = nullptr);

// The plan `best` starts from: the better (total reward) of SVReC's and the look-ahead
// walk's (plan/Lookahead.hpp) on the same input.
Plan best_starting_plan(const HeatGraph& graph, const Fleet& fleet, const PlannerOptions& options);

class BestPlanner : public Planner {
 public:
  std::string name() const override { return "best"; }
  Plan plan(const HeatGraph& graph, const Fleet& fleet, const PlannerOptions& options,
            const ProgressFn& progress) const override;
};

}  // namespace heatcover::plan
