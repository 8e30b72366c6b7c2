#pragma once
// The plan stage's wind and launch-site steps (--wind, --stagger): budgets bounded for a
// wind from any direction, every route flown in that wind (or its worst direction) for the
// etas and flight times, take-offs delayed so that arrivals at a shared launch are spaced,
// and the summary lines (landing order, separation warning). plan_mission calls them.
#include <string>
#include <vector>

#include "geo/CellGrid.hpp"
#include "pipeline/PlanMission.hpp"

namespace heatcover::pipeline {

// The planners' budget for a wind of wind_mps from any direction (plan/Wind.hpp): the bound's
// factor on times, and a length budget (still air) divided by it. Nothing without wind.
void wind_budget(plan::Budget& b, double wind_mps, bool closed_route);

// The true bearing (deg, clockwise from north) of the grid's north axis at its centre.
double grid_north_deg(const geo::CellGrid& grid, const std::string& path);

// --wind: every route flown in the wind (m.wind_flights, m.worst_flights), the metrics'
// durations replaced by the flight times in it. Throws Error(Internal) if a route exceeds
// its endurance in the wind (the bound makes that impossible).
void fly_in_wind(PlannedMission& m, const PlanOptions& o);

// When a vehicle touches down, and arrives over its launch, on the mission clock.
double landing_s(const PlannedMission& m, size_t v);
double arrival_s(const PlannedMission& m, size_t v);

// --stagger: delays take-offs (later sorties follow their UAV) so that at every launch cell
// shared by several aircraft every two take-offs, arrivals over the launch and landings are
// at least the stagger apart, and on one altitude layer no aircraft comes within the
// separation (--min-separation, else 20 m) of the launch while another is climbing or
// descending there. Vehicles are placed sortie by sortie, in take-off order.
void space_arrivals(PlannedMission& m, const PlanOptions& o);

// "landing order at SITE: uav 4 at t = 1638 s, uav 5 at t = 1671 s (+33 s), ..." for every
// launch cell that several aircraft come back to.
std::vector<std::string> landing_order_lines(const PlannedMission& m);

// The summary's wind line and each vehicle's flight time in the wind and worst direction
// (appended to its line); empty without --wind.
std::string wind_summary_line(const PlannedMission& m);
std::string wind_vehicle_text(const PlannedMission& m, size_t v);

}  // namespace heatcover::pipeline
