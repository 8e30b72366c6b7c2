// QGC WPL 110 (.waypoints): the text format of QGroundControl, Mission Planner and
// ArduPilot. Row 0 is home (frame 0, AMSL); the strictest reader (QGC) needs exactly
// 12 TAB-separated numeric fields per row.
#include <cmath>
#include <cstdio>

#include "export/Writers.hpp"

namespace heatcover::out {
namespace {

std::string row(int seq, int current, int frame, int command, const std::array<double, 7>& p) {
  char buf[512];
  auto v = [&](int i) { return std::isfinite(p[i]) ? p[i] : 0.0; };
  // 8 decimals on lat/lon (about 1 mm), 6 on the other parameters.
  std::snprintf(buf, sizeof buf, "%d\t%d\t%d\t%d\t%.6f\t%.6f\t%.6f\t%.6f\t%.8f\t%.8f\t%.6f\t1\n", seq,
                current, frame, command, v(0), v(1), v(2), v(3), v(4), v(5), v(6));
  return buf;
}

}  // namespace

std::string wpl_text(const UavMission& m) {
  std::string out = "QGC WPL 110\n";
  out += row(0, 1, mav::kFrameGlobal, mav::kCmdWaypoint,
             {0, 0, 0, 0, m.home_lat, m.home_lon, m.home_alt_amsl_m});
  int seq = 1;
  for (const auto& item : m.items) out += row(seq++, 0, item.frame, item.command, item.params);
  return out;
}

}  // namespace heatcover::out
