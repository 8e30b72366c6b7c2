#pragma once
// A fleet of endurance-limited UAVs. A budget is a length (the paper's d_m, in cell
// units) or a flight time. Flight times come from the vehicle model (plan/VehicleModel.hpp):
// the budget check uses its bound time_s(length, covered); with the default fields
// (instant acceleration, no take-off or landing time) it is the paper's
// length / speed + hover * covered cells (the launch cell counts as covered). Every planner
// asks Budget::fits before a step.
#include <cmath>
#include <limits>
#include <optional>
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
  // Ground metres flown per grid metre (>= the largest scale of a grid step; 1 on a grid
  // whose metres are ground metres). Times are ground length / speed.
  double ground_factor = 1.0;
  // The vehicle model beyond speed and hover (VehicleModel.hpp); infinite = instant.
  double accel_mps2 = std::numeric_limits<double>::infinity();
  double decel_mps2 = std::numeric_limits<double>::infinity();
  double turn_speed_mps = std::numeric_limits<double>::infinity();
  double departure_s = 0;  // take-off and climb
  double arrival_s = 0;    // descent and landing
  double altitude_m = 40;
  // --wind (plan/Wind.hpp): the bound holds for a wind of wind_mps from any direction.
  // Times: wind_extra_s_per_m more per ground metre than in still air. Lengths (a still-air
  // length budget): wind_factor() still-air metres per ground metre at most, wind_closed when
  // the route ends where it starts; the fleet's max_length_cells is divided by it. 0 = still air.
  double wind_mps = 0;
  bool wind_closed = false;
  double wind_extra_s_per_m = 0;
  double wind_factor() const {
    if (wind_mps == 0) return 1;
    if (!(wind_mps < speed_mps)) return std::numeric_limits<double>::infinity();
    return wind_closed ? speed_mps * speed_mps / (speed_mps * speed_mps - wind_mps * wind_mps)
                       : speed_mps / (speed_mps - wind_mps);
  }

  // The most a stop-and-go adds to one leg; each leg is at least one cell long, so the
  // bound charges it per cell of length.
  double stop_s() const {
    return speed_mps * ((std::isfinite(accel_mps2) ? 1 / accel_mps2 : 0) +
                        (std::isfinite(decel_mps2) ? 1 / decel_mps2 : 0)) / 2;
  }
  // Seconds per cell of route length in the bound (cruise plus the stop-and-go charge, plus
  // the wind's).
  double time_per_cell_s() const {
    if (wind_mps == 0) return cell_size_m * ground_factor / speed_mps + stop_s();
    return cell_size_m * ground_factor / speed_mps + stop_s() + cell_size_m * ground_factor * wind_extra_s_per_m;
  }
  // An upper bound of the model's flight time for any route of this length and cover.
  double time_s(double length_cells, int covered_cells) const {
    return departure_s + arrival_s + length_cells * time_per_cell_s() + hover_s * covered_cells;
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
  // Where a returning route ends: the start cell unless set (a UAV re-planned in flight,
  // --resume, starts where it is and returns to its launch cell).
  std::optional<Cell> home;
  Cell end_cell() const { return home ? *home : start; }
  // Altitude layer above the fleet's altitude and take-off time on the mission clock, for
  // UAVs that share a launch (--altitude-step, --stagger); budget.altitude_m includes it.
  double layer_m = 0;
  double start_s = 0;
  // --sorties: the vehicle is sortie `sortie` (1-based) of UAV `uav` (0-based); a fleet
  // of n UAVs flying K sorties is n x K such vehicles (plan/Sorties.hpp). Without
  // sorties uav = -1 (the vehicle is its own UAV) and sortie = 1.
  int uav = -1;
  int sortie = 1;
};

struct Fleet {
  std::vector<Uav> uavs;
};

}  // namespace heatcover::plan
