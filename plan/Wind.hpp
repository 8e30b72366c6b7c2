#pragma once
// Flight in a steady wind (--wind): the wind triangle per leg, how much the planners'
// budget bounds grow, and a route's times in a wind from one direction or from the
// direction that makes it longest.
//
// Directions are meteorological: from_deg is where the wind blows from, clockwise from true
// north (270 = a west wind, blowing towards the east). On a leg of true track b flown at
// airspeed va the along-track wind is wa = -W cos(from - b), the cross-track wind
// wc = W sin(from - b), and the aircraft crabs into the crosswind: ground speed
// g = sqrt(va^2 - wc^2) + wa. With W < va every leg can be flown; with W >= va the legs
// into the wind cannot (refused, ExitCode::Infeasible).
//
// Budget bounds, for a wind of speed W from any direction (the planners' budgets do not
// know the legs' directions):
// - A length endurance is still air: a leg of d ground metres is worth d va / g. As
//   va / g = va (sqrt(va^2 - wc^2) - wa) / (va^2 - W^2) and, over a closed route, the
//   along-track terms cancel (their sum is W times the net displacement along the wind, 0),
//   a closed route of L ground metres is worth at most L va^2 / (va^2 - W^2) (x1.40 at 8 m/s
//   against 15 m/s); an open one at most L va / (va - W).
// - Times: a leg's speed profile capped at g instead of va is, at every point, min(its
//   still-air speed, g), so the leg takes at most d max(0, 1/g - 1/va) longer than in still
//   air (never shorter: the accelerations cap a short leg below va anyway). Over a closed
//   route the largest length-weighted mean of h = max(0, 1/g - 1/va) whose directions sum
//   to nothing is at most min_a max_phi (h(phi) - a cos phi) (weak duality, any a); at
//   a = h(0) / 2 that is h(0) / 2 = W / (2 va (va - W)) seconds per metre (a route half
//   into the wind and half with it), evaluated on a fine grid of directions with a margin;
//   an open route: h(0) = W / (va (va - W)).
#include <string>
#include <vector>

#include "plan/Fleet.hpp"
#include "plan/Route.hpp"
#include "plan/VehicleModel.hpp"

namespace heatcover::plan {

struct Wind {
  double speed_mps = 0;     // 0: still air
  double from_deg = 0;      // [0, 360), meteorological
  bool worst_case = false;  // no direction given: each route in the direction worst for it
};

// "8m/s@270deg", "8m/s@270", "15kn@W"... : a speed (core/Units.hpp parse_speed_mps) and,
// after '@', a direction in degrees (0 to 360, "deg" optional) or a compass point (N, NE,
// E, ... NNW); without '@' the worst direction. Throws Error(Usage) naming --wind.
Wind parse_wind(const std::string& text);
// "8 m/s from 270 deg", "8 m/s from the worst direction".
std::string format_wind(const Wind& w);

// The wind triangle: ground speed (m/s) along true track track_deg; <= 0 when the leg
// cannot be flown.
double ground_speed_mps(double airspeed_mps, double wind_mps, double from_deg, double track_deg);

// The still-air length a ground metre is worth at most (above): 1 without wind, +inf when
// wind >= airspeed.
double wind_time_factor(double airspeed_mps, double wind_mps, bool closed_route);
// The most a wind adds to the flight time per ground metre over still air (above), s/m;
// +inf when wind >= airspeed.
double wind_extra_s_per_m(double airspeed_mps, double wind_mps, bool closed_route);

// A route flown in a wind from from_deg: the vehicle model's times (plan/VehicleModel.hpp)
// with each leg's cruise capped at its ground speed, the ground speed of the leg arriving
// at each waypoint (0 for the first), and the still-air length the flight is worth (the sum
// of leg x airspeed / ground speed: what a length endurance is compared with).
// grid_north_deg: the true bearing of the grid's north (row - 1) axis.
struct WindFlight {
  FlightTimes times;
  std::vector<double> ground_speed_mps;
  double air_length_m = 0;
  double from_deg = 0;
  bool flyable = true;  // false: a leg's ground speed is not positive
};
WindFlight route_wind_flight(const Route& route, const Budget& budget, double wind_mps, double from_deg,
                             double grid_north_deg);

// The direction (to 0.1 deg) from which a wind of wind_mps makes the route's flight
// longest, and that flight.
WindFlight worst_wind_flight(const Route& route, const Budget& budget, double wind_mps, double grid_north_deg);

}  // namespace heatcover::plan
