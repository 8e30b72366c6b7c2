#pragma once
// Separation between UAVs in flight: from each UAV's planned positions and arrival times,
// the smallest horizontal distance between two UAVs flying on the same altitude layer at
// the same moment. A UAV is airborne from its take-off (start_s) to its landing; it hovers
// at a waypoint from its eta for hold_s, then flies the leg to the next waypoint (position
// interpolated linearly in time along the leg), and stays over its launch while climbing
// and over its last waypoint while descending. Time is sampled every step_s: between two
// samples the distance can be lower by at most (closing speed x step_s / 2).
#include <limits>
#include <vector>

namespace heatcover::plan {

struct FlightTrack {
  double altitude_m = 40;            // its layer; tracks compare when within 0.5 m
  double start_s = 0;                // take-off on the mission clock
  double end_s = 0;                  // landing on the mission clock
  std::vector<double> x_m, y_m;      // waypoint positions in a metric plane
  std::vector<double> eta_s;         // arrival at each waypoint, mission clock
  std::vector<double> hold_s;        // hover at each waypoint
  // The aircraft flying it (--sorties: one track per sortie): tracks of one aircraft
  // (same uav >= 0) are never compared with each other. -1: its own aircraft.
  int uav = -1;
};

struct Separation {
  // Smallest sampled distance between two tracks on the same layer (infinity when no two
  // tracks share a layer while airborne, or none comes within `cap_m`).
  double min_m = std::numeric_limits<double>::infinity();
  int a = -1, b = -1;   // the two tracks (0-based), a < b
  double time_s = 0;    // when
  bool shared_layer = false;  // some pair was airborne on one layer at the same time
};

// Position of a track at time t (mission clock); false when it is not airborne.
bool track_position(const FlightTrack& t, double time_s, double& x_m, double& y_m);

Separation min_separation(const std::vector<FlightTrack>& tracks, double step_s = 0.2,
                          double cap_m = 10000);

}  // namespace heatcover::plan
