#pragma once
// The flight-time model of a multirotor, in one place: used by Budget (plan/Fleet.hpp) to
// check time budgets, by the metrics and by the routes' eta_s / duration_s.
//
// A route is flown waypoint to waypoint in straight legs. On each leg the UAV accelerates
// at accel_mps2 from its speed at the leg's start, cruises at cruise_speed_mps if the leg is
// long enough, and decelerates at decel_mps2 to its speed at the leg's end (a trapezoidal
// speed profile; a triangular one when the leg is too short to reach cruise). It stops
// (speed 0) at the launch, at every covered cell (where it hovers hover_s) and at the last
// waypoint; it passes transit waypoints at turn_speed_mps. Before the first leg it takes
// off (takeoff_s) and climbs to the altitude at climb_mps; after the last it descends at
// descent_mps and lands (landing_s).
//
// Budget check: every leg is at least one cell long, so a leg of d cells takes at most
// d x cell / cruise + stop_s, with stop_s = cruise / (2 accel) + cruise / (2 decel) the time
// a full stop-and-go costs over cruising; charging stop_s per cell of route length gives
// time_s(length, covered) >= the model's time for any route of that length and cover.
// With infinite accelerations and no take-off/landing times this is the paper's model:
// length / speed + hover x covered cells.
#include <limits>
#include <string>
#include <vector>

namespace heatcover::plan {

struct VehicleProfile {
  std::string name = "paper";
  double cruise_speed_mps = 15;
  double accel_mps2 = std::numeric_limits<double>::infinity();
  double decel_mps2 = std::numeric_limits<double>::infinity();
  double climb_mps = std::numeric_limits<double>::infinity();
  double descent_mps = std::numeric_limits<double>::infinity();
  double hover_s = 2;       // per covered cell (launch included)
  double takeoff_s = 0;     // arming, spool-up and lift-off, before the climb
  double landing_s = 0;     // touch-down and disarming, after the descent
  double turn_speed_mps = std::numeric_limits<double>::infinity();  // at transit waypoints
};

// The bundled default: a typical 5-10 kg survey quadcopter flown by ArduPilot Copter with
// its default waypoint navigation (WPNAV_ACCEL 2.5 m/s^2, WPNAV_SPEED_UP 2.5 m/s,
// WPNAV_SPEED_DN 1.5 m/s); the same values as samples/vehicles/quadcopter.ini.
VehicleProfile default_quadcopter();

// Time (s) to fly a straight leg of length_m from speed v0 to speed v1 (both <= vmax,
// clamped), accelerating at a and decelerating at b (infinite = instant).
double leg_time_s(double length_m, double v0, double v1, double vmax, double a, double b);

// cruise / (2 accel) + cruise / (2 decel): the most a stop-and-go adds to a leg.
double stop_penalty_s(const VehicleProfile& v);
// Take-off and climb to altitude_m; descent from it and landing.
double departure_s(const VehicleProfile& v, double altitude_m);
double arrival_s(const VehicleProfile& v, double altitude_m);

// One waypoint of a flight: the leg to it (0 for the first), and whether the UAV hovers
// there (stops for hover_s) or passes it (transit).
struct FlightPoint {
  double leg_m = 0;
  bool hover = true;
  // The leg's cruise over the ground (a wind, plan/Wind.hpp); 0 = cruise_speed_mps.
  double ground_speed_mps = 0;
};

struct FlightTimes {
  std::vector<double> eta_s;  // arrival at each waypoint (take-off at 0)
  double duration_s = 0;      // from take-off to landing after the last waypoint
};
FlightTimes flight_times(const std::vector<FlightPoint>& points, const VehicleProfile& v, double altitude_m);

// Checks a profile: positive speeds and accelerations, non-negative times, turn speed not
// above cruise. Returns the first problem ("accel_mps2 must be positive"), empty if fine.
std::string profile_problem(const VehicleProfile& v);

}  // namespace heatcover::plan
