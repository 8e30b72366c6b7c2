#include "plan/VehicleModel.hpp"

#include <algorithm>
#include <cmath>

namespace heatcover::plan {

VehicleProfile default_quadcopter() {
  VehicleProfile v;
  v.name = "quadcopter";
  v.cruise_speed_mps = 15;
  v.accel_mps2 = 2.5;
  v.decel_mps2 = 2.5;
  v.climb_mps = 2.5;
  v.descent_mps = 1.5;
  v.hover_s = 2;
  v.takeoff_s = 5;
  v.landing_s = 10;
  v.turn_speed_mps = 5;
  return v;
}

double leg_time_s(double d, double v0, double v1, double vmax, double a, double b) {
  if (!(d > 0)) return 0;
  v0 = std::clamp(v0, 0.0, vmax);
  v1 = std::clamp(v1, 0.0, vmax);
  const double ia = std::isfinite(a) ? 1 / a : 0, ib = std::isfinite(b) ? 1 / b : 0;
  const double da = (vmax * vmax - v0 * v0) * ia / 2, db = (vmax * vmax - v1 * v1) * ib / 2;
  if (da + db <= d) return (vmax - v0) * ia + (vmax - v1) * ib + (d - da - db) / vmax;
  // Too short to reach cruise: the peak speed vp with (vp^2 - v0^2)/2a + (vp^2 - v1^2)/2b = d.
  const double vp2 = (2 * d + v0 * v0 * ia + v1 * v1 * ib) / (ia + ib);
  const double vp = std::sqrt(vp2);
  if (vp >= v0 && vp >= v1) return (vp - v0) * ia + (vp - v1) * ib;
  // Not even room to change from v0 to v1: a constant change of speed over the leg.
  return 2 * d / (v0 + v1);
}

double stop_penalty_s(const VehicleProfile& v) {
  const double ia = std::isfinite(v.accel_mps2) ? 1 / v.accel_mps2 : 0;
  const double ib = std::isfinite(v.decel_mps2) ? 1 / v.decel_mps2 : 0;
  return v.cruise_speed_mps * (ia + ib) / 2;
}

double departure_s(const VehicleProfile& v, double altitude_m) {
  return v.takeoff_s + (std::isfinite(v.climb_mps) ? altitude_m / v.climb_mps : 0);
}
double arrival_s(const VehicleProfile& v, double altitude_m) {
  return (std::isfinite(v.descent_mps) ? altitude_m / v.descent_mps : 0) + v.landing_s;
}

FlightTimes flight_times(const std::vector<FlightPoint>& pts, const VehicleProfile& v, double altitude_m) {
  FlightTimes out;
  out.eta_s.reserve(pts.size());
  double t = departure_s(v, altitude_m);
  const double turn = std::min(v.turn_speed_mps, v.cruise_speed_mps);
  for (size_t i = 0; i < pts.size(); ++i) {
    if (i > 0) {
      const double v0 = (i == 1 || pts[i - 1].hover) ? 0.0 : turn;
      const double v1 = (i + 1 == pts.size() || pts[i].hover) ? 0.0 : turn;
      const double vmax = pts[i].ground_speed_mps > 0 ? pts[i].ground_speed_mps : v.cruise_speed_mps;
      t += leg_time_s(pts[i].leg_m, v0, v1, vmax, v.accel_mps2, v.decel_mps2);
    }
    out.eta_s.push_back(t);
    if (pts[i].hover) t += v.hover_s;
  }
  out.duration_s = t + (pts.empty() ? 0 : arrival_s(v, altitude_m));
  return out;
}

std::string profile_problem(const VehicleProfile& v) {
  auto positive = [](double x) { return x > 0 && !std::isnan(x); };
  auto time = [](double x) { return x >= 0 && std::isfinite(x); };
  if (!(positive(v.cruise_speed_mps) && std::isfinite(v.cruise_speed_mps))) return "cruise_speed_mps must be a positive number";
  if (!positive(v.accel_mps2)) return "accel_mps2 must be positive";
  if (!positive(v.decel_mps2)) return "decel_mps2 must be positive";
  if (!positive(v.climb_mps)) return "climb_mps must be positive";
  if (!positive(v.descent_mps)) return "descent_mps must be positive";
  if (!time(v.hover_s)) return "hover_s must not be negative";
  if (!time(v.takeoff_s)) return "takeoff_s must not be negative";
  if (!time(v.landing_s)) return "landing_s must not be negative";
  if (!(v.turn_speed_mps >= 0)) return "turn_speed_mps must not be negative";
  return {};
}

}  // namespace heatcover::plan
