// The checks of out::ExportOptions (export/Export.hpp) and the --firmware names: every
// library caller gets the errors the command line gives.
#include <cmath>

#include "core/Error.hpp"
#include "core/ErrorContext.hpp"
#include "core/Text.hpp"
#include "export/Dji.hpp"
#include "export/Export.hpp"

namespace heatcover::out {

Firmware firmware_from_name(const std::string& name) {
  const DefaultStage stage("export");
  const std::string n = lower(name);
  if (n == "ardupilot" || n == "apm") return Firmware::ArduPilot;
  if (n == "px4") return Firmware::Px4;
  fail(ExitCode::Usage, "", "--firmware must be ardupilot or px4, got '" + name + "'");
}

void validate(const ExportOptions& o) {
  const DefaultStage stage("export");
  if (o.uav < 0) fail(ExitCode::Usage, "", "--uav must be 1 or more");
  if (o.altitude_m && !(*o.altitude_m > 0 && std::isfinite(*o.altitude_m)))
    fail(ExitCode::Usage, "", "--altitude must be positive");
  if (o.speed_mps && !(*o.speed_mps > 0 && std::isfinite(*o.speed_mps)))
    fail(ExitCode::Usage, "", "--speed must be positive");
  if (o.hover_s && !(*o.hover_s >= 0 && std::isfinite(*o.hover_s)))
    fail(ExitCode::Usage, "", "--hover must not be negative");
  if (o.amsl && o.dem_path.empty())
    fail(ExitCode::Usage, "", "--amsl needs --dem FILE (ground elevation raster)");
  if (o.max_waypoints && *o.max_waypoints < 2)
    fail(ExitCode::Usage, "",
         "--max-waypoints must be 2 or more (a mission flies from one waypoint to another), got " + std::to_string(*o.max_waypoints));
  if (!o.dji_drone.empty() || !o.dji_app.empty()) dji_profile(o);
}

}  // namespace heatcover::out
