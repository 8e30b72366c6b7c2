#pragma once
// A fleet of endurance-limited UAVs. A budget is a length (the paper's d_m, in cell
// units) or a flight time; a route's time is length_m / speed + hover * covered cells
// (the launch cell counts as covered). Every planner asks Budget::fits before a step.
#include <limits>
#include <vector>

#include "plan/HeatGraph.hpp"

namespace heatcover::plan {

struct Budget {
  // Maximum path length in cell units (d_m = endurance_m / cell_size_m). +inf if unused.
  double max_length_cells = std::numeric_limits<double>::infinity();
  // Maximum flight time in seconds. +inf if unused.
  double max_time_s = std::numeric_limits<double>::infinity();
  double cell_size_m = 40.0;
  double speed_mps = 15.0;
  double hover_s = 2.0;

  double time_s(double length_cells, int covered_cells) const {
    return length_cells * cell_size_m / speed_mps + hover_s * covered_cells;
  }
  // Small tolerance so that d_m = 90 admits exactly 90 unit steps despite rounding.
  bool fits(double length_cells, int covered_cells) const {
    constexpr double eps = 1e-9;
    return length_cells <= max_length_cells + eps &&
           time_s(length_cells, covered_cells) <= max_time_s + eps;
  }
};

struct Uav {
  Cell start;
  Budget budget;
  // --return: the route must end at start, and the way back counts against the budget.
  bool return_to_start = false;
};

struct Fleet {
  std::vector<Uav> uavs;
};

}  // namespace heatcover::plan
