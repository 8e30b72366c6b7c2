#pragma once
// Planning for the expected reward found E (plan/Detection.hpp) when a pass may miss: a
// cell covered again by another UAV or sortie is worth r_i (1 - POD_i)^(k-1) POD_i for its
// k-th pass; within one route a cell is covered once. The fleet's planners count distinct
// cells, so the plan for E is the best (by E) of:
//  a. today's plan (the planner, or plan_sorties for K sorties) on the value of a first
//     pass, r_i x POD_i x (what earlier passes missed);
//  b. with several sorties, sortie waves: each sortie of the whole fleet planned against
//     the residual value r_i x POD_i x prod over earlier passes (1 - POD_i);
//  c. with several UAVs, vehicle by vehicle against that residual (up to 16 vehicles);
// then d. block coordinate ascent on the best of them (two rounds at most): each sortie (one
// sortie: each UAV) re-planned against the residual value the other routes leave, kept when E rises.
// With POD 1 everywhere and no earlier passes only a. runs, so the routes are today's.
// Time: a. gets the options' time limit, b., c. and d. each share it again among their plans.
#include <string>
#include <vector>

#include "plan/Planner.hpp"

namespace heatcover::plan {

struct DetectionPlanInput {
  std::vector<double> reward;       // r_i per cell (the paper's reward)
  std::vector<double> pod;          // POD of one pass per cell
  std::vector<double> miss_before;  // prod(1 - POD) of earlier passes per cell; empty = none
};

struct DetectionPlanStats {
  double today_expected_reward = 0;   // candidate a.
  double waves_expected_reward = -1;  // b. (-1: not planned)
  double vehicles_expected_reward = -1;  // c.
  std::string chosen = "coverage";    // "coverage", "sortie waves" or "vehicle by vehicle" (", re-planned": d.)
  double final_expected_reward = 0;
};

// g: the graph with the paper's rewards (no --covered zeroing unless POD is 1 everywhere).
// uavs: one per UAV; with sorties > 1 the result is in plan_sorties' vehicle order.
Plan plan_for_detection(const HeatGraph& g, const DetectionPlanInput& input, const Fleet& uavs, int sorties,
                        const std::string& algorithm, const PlannerOptions& options, const ProgressFn& progress,
                        DetectionPlanStats* stats = nullptr);

// True when every cell's POD is 1 and nothing was searched before: today's planning.
bool detection_is_certain(const DetectionPlanInput& input);

// Waypoint kinds and rewards when passes may repeat: waypoint 0 is the launch for the first
// vehicle at that cell (a transit for the others); a cover waypoint over a cell the route
// already passed becomes a transit; a cell's first pass in the plan carries g's reward, a
// repeat pass reward 0 (R stays the distinct cells' reward).
void relabel_passes(const HeatGraph& g, Plan& plan);

// g with other rewards (the same vertices and no-fly cells).
HeatGraph with_rewards(const HeatGraph& g, std::vector<double> reward);

}  // namespace heatcover::plan
