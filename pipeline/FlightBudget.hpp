#pragma once
// What makes a planned budget the one the aircraft flies: the battery reserve kept back
// from every endurance (--reserve), and the ground length of a grid step (a projected grid
// is not exactly ground metres, and ground-station files are checked with great circles).
#include <string>
#include <utility>

#include "core/Units.hpp"
#include "geo/CellGrid.hpp"

namespace heatcover::pipeline {

// --reserve: a share of the endurance ("20%"), a length ("1km") or a flight time ("3min").
struct Reserve {
  enum class Kind { None, Fraction, Length, Duration };
  Kind kind = Kind::None;
  double value = 0;  // fraction in [0, 1), metres or seconds
};

// "20%", "1.5km", "3min", "0". Throws Error(Usage) naming --reserve.
Reserve parse_reserve(const std::string& text);
// "20%", "1.5 km", "3 min", "none".
std::string format_reserve(const Reserve& r);

// The endurance left once the reserve is kept back, in the endurance's own unit (a length
// reserve on a time budget is flown at speed_mps, and the other way round). Throws
// Error(Usage) when nothing is left; `who` names the UAV in that message.
heatcover::Budget budget_after_reserve(const heatcover::Budget& endurance, const Reserve& reserve,
                                       double speed_mps, const std::string& who);

// The largest ratio, over the grid (corners, edge middles, centre; E, N and both diagonal
// directions), of the ground length of a one-cell step to its grid length; ground lengths
// are the larger of the WGS84 geodesic and the great circle on the mean-radius sphere (what
// a ground station or a haversine check measures), with 0.05% more for the 7-decimal
// coordinates of the exported waypoints. Route lengths in grid metres times this factor are
// never shorter than what the autopilot flies.
double ground_length_factor(const geo::CellGrid& grid, const std::string& path);

// The ground footprint (width, height in metres) of a nadir camera with these fields of
// view at altitude_m above flat ground.
std::pair<double, double> camera_footprint_m(double hfov_deg, double vfov_deg, double altitude_m);
// The lowest altitude at which that footprint contains a square cell at any heading (its
// smaller side at least cell x sqrt(2)): the UAV turns to each leg's direction, so a cell
// reached diagonally is seen at 45 degrees.
double altitude_to_see_cell_m(double hfov_deg, double vfov_deg, double cell_size_m);
// The warning plan and run give when the footprint at altitude_m does not contain a cell
// at any heading; empty when it does.
std::string camera_footprint_warning(double hfov_deg, double vfov_deg, double altitude_m, double cell_size_m);

}  // namespace heatcover::pipeline
