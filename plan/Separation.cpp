#include "plan/Separation.hpp"

#include <algorithm>
#include <cmath>

namespace heatcover::plan {

bool track_position(const FlightTrack& t, double time, double& x, double& y) {
  if (t.x_m.empty() || time < t.start_s || time > t.end_s) return false;
  const size_t n = t.x_m.size();
  // The last waypoint whose eta is <= time.
  const auto it = std::upper_bound(t.eta_s.begin(), t.eta_s.end(), time);
  if (it == t.eta_s.begin()) {  // climbing over the launch
    x = t.x_m[0], y = t.y_m[0];
    return true;
  }
  const size_t i = size_t(it - t.eta_s.begin()) - 1;
  const double leave = t.eta_s[i] + (i < t.hold_s.size() ? t.hold_s[i] : 0.0);
  if (time <= leave || i + 1 >= n) {
    x = t.x_m[i], y = t.y_m[i];
    return true;
  }
  const double span = t.eta_s[i + 1] - leave;
  const double f = span > 0 ? std::clamp((time - leave) / span, 0.0, 1.0) : 1.0;
  x = t.x_m[i] + f * (t.x_m[i + 1] - t.x_m[i]);
  y = t.y_m[i] + f * (t.y_m[i + 1] - t.y_m[i]);
  return true;
}

Separation min_separation(const std::vector<FlightTrack>& tracks, double step_s, double cap_m) {
  Separation s;
  if (tracks.size() < 2 || !(step_s > 0)) return s;
  double t0 = std::numeric_limits<double>::infinity(), t1 = -t0;
  for (const auto& t : tracks)
    if (!t.x_m.empty()) t0 = std::min(t0, t.start_s), t1 = std::max(t1, t.end_s);
  if (!(t1 >= t0)) return s;
  struct At {
    double layer, x, y;
    int k;
  };
  std::vector<At> at;
  at.reserve(tracks.size());
  const long samples = long(std::ceil((t1 - t0) / step_s)) + 1;
  for (long j = 0; j < samples; ++j) {
    const double time = std::min(t1, t0 + j * step_s);
    at.clear();
    for (size_t k = 0; k < tracks.size(); ++k) {
      double x = 0, y = 0;
      if (track_position(tracks[k], time, x, y)) at.push_back({std::round(tracks[k].altitude_m * 2) / 2, x, y, int(k)});
    }
    // Sweep by layer then x; only pairs closer in x than the best so far (or the cap).
    std::sort(at.begin(), at.end(), [](const At& p, const At& q) { return p.layer != q.layer ? p.layer < q.layer : p.x < q.x; });
    for (size_t p = 0; p < at.size(); ++p)
      for (size_t q = p + 1; q < at.size() && at[q].layer == at[p].layer; ++q) {
        const int ua = tracks[size_t(at[p].k)].uav, ub = tracks[size_t(at[q].k)].uav;
        if (ua >= 0 && ua == ub) continue;  // two sorties of one aircraft
        s.shared_layer = true;
        const double window = std::min(s.min_m, cap_m);
        if (at[q].x - at[p].x > window) break;
        const double d = std::hypot(at[q].x - at[p].x, at[q].y - at[p].y);
        if (d < s.min_m && d <= cap_m) {
          s.min_m = d;
          s.a = std::min(at[p].k, at[q].k), s.b = std::max(at[p].k, at[q].k);
          s.time_s = time;
        }
      }
  }
  return s;
}

}  // namespace heatcover::plan
