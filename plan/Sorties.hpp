#pragma once
// Several sorties per UAV (--sorties K, --turnaround T): the n UAVs x K closed sorties are
// planned together as one team orienteering problem with n x K vehicles.
// The one idea, the objective: the first sorties collect at least the single-sortie plan's R,
// then the total R is maximised (never below the naive loop's), then the richest routes fly
// first among interchangeable UAVs (docs/sorties.md). Vehicle order everywhere: sortie-major,
// vehicle (s - 1) x n + u is sortie s (1-based) of UAV u (0-based). In full:
// docs/experiments/file-comments.md.
#include <string>
#include <vector>

#include "plan/Planner.hpp"

namespace heatcover::plan {

// n UAVs -> n x K vehicles, sortie-major, each with return_to_start, uav and sortie set.
// The take-off times (start_s) of later sorties are set by schedule_sorties.
Fleet sortie_fleet(const Fleet& uavs, int sorties);

struct SortieStats {
  double single_reward = 0;  // R of the single-sortie plan (objective 1's floor)
  double naive_reward = 0;   // R of the naive loop (K single sorties one after another)
  double joint_reward = 0;   // R of the joint optimisation, before the floor of 1 is enforced
  bool front_loaded = false; // the joint plan's first sorties fell short of 1 and were replaced
};

// Plans K sorties for the UAVs of `uavs` (each with return_to_start). Returns n x K routes in
// the order of sortie_fleet(uavs, sorties). options.time_limit_s (if > 0) covers the whole
// call: the single-sortie plan gets 40% of it, the later naive sorties 20%, the joint
// search 30% and the front-loading 10%; options.max_iterations applies to every search.
Plan plan_sorties(const HeatGraph& g, const Fleet& uavs, int sorties, const std::string& algorithm,
                  const PlannerOptions& options, const ProgressFn& progress, SortieStats* stats = nullptr);

// The optimiser's search over K sorties (objectives 1-3 above); plan_sorties() calls it
// for `best` through the planner registry.
Plan plan_sorties_best(const HeatGraph& g, const Fleet& uavs, int sorties, const PlannerOptions& options,
                       const ProgressFn& progress, SortieStats* stats = nullptr);

// The naive loop a user would script: K single-sortie plans one after another, each later
// one on the graph with the earlier sorties' cells at zero reward. Same vehicle order.
Plan plan_sorties_naive(const HeatGraph& g, const Fleet& uavs, int sorties, const std::string& algorithm,
                        const PlannerOptions& options);

// Objective 3 and the waypoint kinds: assigns routes to sortie slots by reward within each
// group of interchangeable UAVs, then relabels launches (the first vehicle at a launch
// cell, in vehicle order, gets it) and trims a route that the relabelling put over its
// budget (one more hover) by its last cover cell.
void order_sorties(const HeatGraph& g, const Fleet& vehicles, int uav_count, Plan& plan);

// The graph with the given cells' rewards set to 0 (they stay flyable, as transits).
HeatGraph without_cells(const HeatGraph& g, const std::vector<Cell>& cells);

// Take-off times on the mission clock: sortie 1 keeps its start_s (--stagger), sortie s
// takes off when sortie s - 1 has landed (its start_s + duration_s) plus turnaround_s.
void schedule_sorties(Fleet& vehicles, int uav_count, const std::vector<double>& duration_s, double turnaround_s);

// An upper bound of R for vehicles that must return to their launch (tighter than
// reward_upper_bound when the budget cannot reach the whole map): a closed route of length L
// stays within L / 2 of its launch, so the vehicles of a launch cell together collect at most
// the largest (their max_cells summed) rewards within that reach; the bound is the smaller of
// the sum of these per launch cell and the largest (all max_cells summed) rewards within reach
// of any launch cell.
double closed_route_reward_bound(const HeatGraph& g, const Fleet& vehicles);

// R collected by fractions of the day: R(t) = sum of rewards with eta <= t0 + f x (t1 - t0)
// for each f in fractions (t0 the first take-off, t1 the last landing).
std::vector<double> reward_by_time(const std::vector<double>& eta_s, const std::vector<double>& reward,
                                   double t0, double t1, const std::vector<double>& fractions);

}  // namespace heatcover::plan
