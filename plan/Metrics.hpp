#pragma once
// Plan metrics, computed from the waypoints and the graph only (never from what a planner
// says about itself): R per UAV and fleet, cover rate sigma, lengths, durations, the time
// at which the fleet's accumulated R first reaches given values (paper, Table III), and an
// upper bound on R. check_plan lists every way a plan breaks the rules.
#include <string>
#include <vector>

#include "plan/Fleet.hpp"
#include "plan/HeatGraph.hpp"
#include "plan/Route.hpp"
#include "plan/VehicleModel.hpp"

namespace heatcover::plan {

struct UavMetrics {
  double reward = 0;         // sum of r over the UAV's launch and cover waypoints
  int covered_cells = 0;     // launch + cover waypoints
  double length_cells = 0;   // sum of straight segments
  double length_m = 0;
  double duration_s = 0;     // the vehicle model's flight time (route_flight_times)
};

struct PlanMetrics {
  std::vector<UavMetrics> uavs;
  double total_reward = 0;   // R
  int covered_cells = 0;
  double cover_rate = 0;     // sigma = covered / vertices of the graph
  double total_length_m = 0;
  double upper_bound = 0;    // reward_upper_bound
  double bound_ratio = 0;    // R / upper_bound (0 when the bound is 0)
};

PlanMetrics compute_metrics(const HeatGraph& g, const Fleet& fleet, const Plan& plan);

// The most cells a UAV's budget can cover: floor(d_m) + 1 for a length budget (every move
// is at least one cell long), and for a time budget the largest k with
// take-off + landing + (k - 1) x time_per_cell + k x hover <= T (the budget's bound).
long max_cells(const Budget& b);

// Sum of the largest sum_i max_cells(budget_i) positive rewards: no plan can collect more.
double reward_upper_bound(const HeatGraph& g, const Fleet& fleet);

// The route flown with the budget's vehicle model (plan/VehicleModel.hpp): arrival time (s)
// at each waypoint and the duration from take-off to landing. With the paper's model
// (instant acceleration, no take-off or landing time) eta = cumulative length / speed +
// hover x the cells covered before it, duration = length / speed + hover x covered cells.
FlightTimes route_flight_times(const Route& route, const Budget& budget);
std::vector<double> waypoint_eta_s(const Route& route, const Budget& budget);
// The budget's model as a profile (departure and arrival as take-off and landing times).
VehicleProfile budget_vehicle(const Budget& budget);

// For each target R: the first time (s) at which the fleet's accumulated reward reaches
// it, a cell's reward counting when its hover ends; NaN when it is never reached.
std::vector<double> time_to_reward(const HeatGraph& g, const Fleet& fleet, const Plan& plan,
                                   const std::vector<double>& targets);

// Every rule a plan must keep: one route per UAV starting at its start cell, waypoints on
// usable cells, segments clear of no-fly cells, each cell covered at most once across the
// fleet, transits only over covered cells, waypoint rewards equal to the graph's, the
// budget (and the return to the start when required). Empty when the plan is valid.
// repeat_passes (a detection model, plan/DetectionPlan.hpp): a cell may be covered again by
// another route (not twice by one), a repeat pass with reward 0.
std::vector<std::string> check_plan(const HeatGraph& g, const Fleet& fleet, const Plan& plan);
std::vector<std::string> check_plan(const HeatGraph& g, const Fleet& fleet, const Plan& plan, bool repeat_passes);

}  // namespace heatcover::plan
