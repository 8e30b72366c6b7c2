// The DJI aircraft and apps of `export -of dji` (export/Dji.hpp).
#include "export/Dji.hpp"

#include "core/Error.hpp"
#include "core/ErrorContext.hpp"
#include "core/Text.hpp"

namespace heatcover::out {

const std::vector<DjiDrone>& dji_drones() {
  // DJI Cloud API, Product Support: aircraft type/sub_type, camera type (gimbal 0). M300 and
  // M350 carry a Zenmuse: the H20T is written (the camera Pilot 2 then expects). Thermal
  // cameras store the wide and the infrared image (imageFormat "wide,ir").
  static const std::vector<DjiDrone> table = {
      {"m30", "Matrice 30", 67, 0, 52, DjiApp::Pilot2, "wide"},
      {"m30t", "Matrice 30T", 67, 1, 53, DjiApp::Pilot2, "wide,ir"},
      {"m300", "Matrice 300 RTK with Zenmuse H20T", 60, 0, 43, DjiApp::Pilot2, "wide,ir"},
      {"m350", "Matrice 350 RTK with Zenmuse H20T", 89, 0, 43, DjiApp::Pilot2, "wide,ir"},
      {"m3e", "Mavic 3 Enterprise", 77, 0, 66, DjiApp::Pilot2, "wide"},
      {"m3t", "Mavic 3 Thermal", 77, 1, 67, DjiApp::Pilot2, "wide,ir"},
      {"m3d", "Matrice 3D", 91, 0, 80, DjiApp::Pilot2, "wide"},
      {"m3td", "Matrice 3TD", 91, 1, 81, DjiApp::Pilot2, "wide,ir"},
      {"mini4", "Mini 4 Pro", 68, 0, -1, DjiApp::Fly, ""},
  };
  return table;
}

std::string dji_drone_list() {
  std::string s;
  for (const auto& d : dji_drones()) s += (s.empty() ? "" : ", ") + d.name;
  return s;
}

const char* dji_app_name(DjiApp app) { return app == DjiApp::Fly ? "DJI Fly" : "DJI Pilot 2"; }

DjiProfile dji_profile(const ExportOptions& o) {
  const DefaultStage stage("export");
  DjiProfile p;
  const std::string app = lower(o.dji_app);
  if (!app.empty() && app != "pilot2" && app != "fly")
    fail(ExitCode::Usage, "", "--dji-app '" + o.dji_app + "': expected pilot2 or fly");
  const std::string drone = lower(o.dji_drone);
  if (drone.empty()) {
    p.app = app == "fly" ? DjiApp::Fly : DjiApp::Pilot2;
    const std::string def = p.app == DjiApp::Fly ? "mini4" : "m3t";
    for (const auto& d : dji_drones())
      if (d.name == def) p.drone = &d;
    return p;
  }
  for (const auto& d : dji_drones())
    if (d.name == drone) p.drone = &d;
  if (!p.drone) fail(ExitCode::Usage, "", "--dji-drone '" + o.dji_drone + "': unknown aircraft (" + dji_drone_list() + ")");
  p.app = app.empty() ? p.drone->app : (app == "fly" ? DjiApp::Fly : DjiApp::Pilot2);
  if (p.app != p.drone->app)
    fail(ExitCode::Usage, "",
         "--dji-drone " + p.drone->name + " (" + p.drone->label + ") flies with " + dji_app_name(p.drone->app) +
             ", not " + dji_app_name(p.app) + " (--dji-app " + (p.drone->app == DjiApp::Fly ? "fly" : "pilot2") + ")");
  return p;
}

}  // namespace heatcover::out
