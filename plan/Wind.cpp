#include "plan/Wind.hpp"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstdio>

#include "core/Error.hpp"
#include "core/Units.hpp"
#include "plan/Metrics.hpp"

namespace heatcover::plan {
namespace {

constexpr double kPi = 3.14159265358979323846;
constexpr double kDeg = kPi / 180;

[[noreturn]] void bad_wind(const std::string& text, const std::string& why) {
  fail(ExitCode::Usage, "", "--wind '" + text + "': " + why);
}

std::string trimmed(const std::string& s) {
  size_t a = 0, b = s.size();
  while (a < b && std::isspace(static_cast<unsigned char>(s[a]))) ++a;
  while (b > a && std::isspace(static_cast<unsigned char>(s[b - 1]))) --b;
  return s.substr(a, b - a);
}

// Degrees from "270", "270deg", "270 deg" or a compass point; NaN when it is neither.
double direction_deg(std::string t) {
  static const char* const points[] = {"N", "NNE", "NE", "ENE", "E", "ESE", "SE", "SSE",
                                       "S", "SSW", "SW", "WSW", "W", "WNW", "NW", "NNW"};
  std::string upper;
  for (char c : t) upper += char(std::toupper(static_cast<unsigned char>(c)));
  for (int k = 0; k < 16; ++k)
    if (upper == points[k]) return 22.5 * k;
  if (upper.size() > 3 && upper.compare(upper.size() - 3, 3, "DEG") == 0) t = trimmed(t.substr(0, t.size() - 3));
  if (t.empty()) return NAN;
  try {
    return parse_number(t, "wind");
  } catch (const Error&) {
    return NAN;
  }
}

double leg_track_deg(Cell a, Cell b, double grid_north_deg) {
  // Columns grow to the grid's east, rows to its south.
  return std::atan2(double(b.col - a.col), double(a.row - b.row)) / kDeg + grid_north_deg;
}

}  // namespace

Wind parse_wind(const std::string& text) {
  const std::string t = trimmed(text);
  if (t.empty()) bad_wind(text, "expected a speed and the direction it blows from, like 8m/s@270deg");
  const size_t at = t.find('@');
  if (at != std::string::npos && t.find('@', at + 1) != std::string::npos) bad_wind(text, "more than one '@'");
  Wind w;
  try {
    w.speed_mps = parse_speed_mps(trimmed(t.substr(0, at)), "wind");
  } catch (const Error&) {
    bad_wind(text, "the speed is not a speed (like 8m/s, 30km/h or 15kn)");
  }
  if (!(w.speed_mps >= 0) || !std::isfinite(w.speed_mps)) bad_wind(text, "the speed must not be negative");
  if (at == std::string::npos) {
    w.worst_case = true;
    return w;
  }
  const double d = direction_deg(trimmed(t.substr(at + 1)));
  if (!std::isfinite(d)) bad_wind(text, "the direction after '@' is not degrees (like 270deg) or a compass point (like W)");
  if (d < 0 || d > 360) bad_wind(text, "the direction must be between 0 and 360 degrees");
  w.from_deg = d == 360 ? 0 : d;
  return w;
}

std::string format_wind(const Wind& w) {
  char b[96];
  if (w.worst_case)
    std::snprintf(b, sizeof b, "%.1f m/s from the worst direction", w.speed_mps);
  else
    std::snprintf(b, sizeof b, "%.1f m/s from %.0f deg", w.speed_mps, w.from_deg);
  return b;
}

double ground_speed_mps(double va, double wind, double from_deg, double track_deg) {
  const double rel = (from_deg - track_deg) * kDeg;
  const double wa = -wind * std::cos(rel), wc = wind * std::sin(rel);
  const double s = va * va - wc * wc;
  if (s < 0) return 0;
  return std::sqrt(s) + wa;
}

double wind_time_factor(double va, double wind, bool closed) {
  if (wind == 0) return 1;
  if (!(wind < va)) return INFINITY;
  return closed ? va * va / (va * va - wind * wind) : va / (va - wind);
}

double wind_extra_s_per_m(double va, double wind, bool closed) {
  if (wind == 0) return 0;
  if (!(wind < va)) return INFINITY;
  const double h0 = 1 / (va - wind) - 1 / va;
  if (!closed) return h0;
  // max over phi in [0, pi] (h is symmetric) of h(phi) - a cos(phi) at a = h0 / 2, sampled,
  // plus the most the function can rise between two samples (its largest sampled slope).
  const int n = 7200;
  const double a = h0 / 2, step = kPi / n;
  auto f = [&](double phi) {
    const double s = std::sin(phi), g = std::sqrt(va * va - wind * wind * s * s) - wind * std::cos(phi);
    return std::max(0.0, 1 / g - 1 / va) - a * std::cos(phi);
  };
  double best = f(0), slope = 0, prev = best;
  for (int k = 1; k <= n; ++k) {
    const double y = f(k * step);
    best = std::max(best, y);
    slope = std::max(slope, std::fabs(y - prev) / step);
    prev = y;
  }
  return best + 2 * slope * step + 1e-12;
}

WindFlight route_wind_flight(const Route& route, const Budget& b, double wind, double from_deg, double grid_north_deg) {
  WindFlight f;
  f.from_deg = from_deg;
  std::vector<FlightPoint> pts;
  pts.reserve(route.waypoints.size());
  f.ground_speed_mps.reserve(route.waypoints.size());
  for (size_t i = 0; i < route.waypoints.size(); ++i) {
    FlightPoint p;
    p.hover = route.waypoints[i].kind != WaypointKind::Transit;
    double g = 0;
    if (i > 0) {
      const Cell a = route.waypoints[i - 1].cell, c = route.waypoints[i].cell;
      p.leg_m = step_length(a, c) * b.cell_size_m * b.ground_factor;
      if (p.leg_m > 0) {
        g = ground_speed_mps(b.speed_mps, wind, from_deg, leg_track_deg(a, c, grid_north_deg));
        if (!(g > 0)) {
          f.flyable = false;
          g = 1e-9;
        }
        p.ground_speed_mps = g;
        f.air_length_m += p.leg_m * b.speed_mps / g;
      }
    }
    f.ground_speed_mps.push_back(g);
    pts.push_back(p);
  }
  f.times = flight_times(pts, budget_vehicle(b), 0.0);
  return f;
}

WindFlight worst_wind_flight(const Route& route, const Budget& b, double wind, double grid_north_deg) {
  auto duration = [&](double from) { return route_wind_flight(route, b, wind, from, grid_north_deg).times.duration_s; };
  double best = 0, best_t = -1;
  for (int k = 0; k < 360; k += 2) {
    const double t = duration(k);
    if (t > best_t + 1e-9) best_t = t, best = k;
  }
  // Refine around the coarse maximum, to 0.1 deg.
  const double coarse = best;
  for (int k = -20; k <= 20; ++k) {
    double from = coarse + 0.1 * k;
    from = std::fmod(from + 360, 360);
    const double t = duration(from);
    if (t > best_t + 1e-9) best_t = t, best = from;
  }
  best = std::round(best * 10) / 10;
  if (best >= 360) best -= 360;
  return route_wind_flight(route, b, wind, best, grid_north_deg);
}

}  // namespace heatcover::plan
