// The product's export formats: one line each (name, aliases, extensions, summary, one
// file per UAV or not, writer). A new format is its writer in its own source file, listed
// in export/CMakeLists.txt, and one line here; export_routes(), `export --help`,
// `export --formats` and the messages follow.
#include <cpl_vsi.h>

#include "core/Error.hpp"
#include "core/Log.hpp"
#include "export/Dji.hpp"
#include "export/FormatRegistry.hpp"
#include "export/MissionItems.hpp"
#include "export/Writers.hpp"

namespace heatcover::out {
namespace {

using OgrWriter = void (*)(const RoutesDocument&, const std::vector<const UavRoute*>&, const std::string&,
                           const std::string&, const ExportOptions&, const DemSampler*);

// OGR drivers choose their behaviour from the file name (LIBKML makes a folder for a name
// without .kml), so they write into /vsimem/ under the format's extension and the bytes
// are then copied to the temporary file (which may be a stdout buffer).
template <OgrWriter write, const char* ext>
void through_vsimem(const ExportJob& job, const std::string& temp_path) {
  static int counter = 0;
  const std::string mem = "/vsimem/heatcover-export-" + std::to_string(++counter) + "." + ext;
  struct Cleanup {
    std::string path;
    ~Cleanup() { VSIUnlink(path.c_str()); }
  } cleanup{mem};
  write(job.routes, job.uavs, mem, job.target, job.options, job.dem);
  vsi_l_offset size = 0;
  GByte* data = VSIGetMemFileBuffer(mem.c_str(), &size, FALSE);
  if (!data) fail(ExitCode::Output, job.target, "the driver wrote nothing");
  write_text_file(temp_path, std::string(reinterpret_cast<const char*>(data), size), job.target);
}
constexpr char kKml[] = "kml", kGpx[] = "gpx", kGpkg[] = "gpkg";

// A filtered copy keeps fleet totals consistent with the UAVs it holds.
RoutesDocument filtered(const RoutesDocument& routes, const std::vector<const UavRoute*>& uavs) {
  if (uavs.size() == routes.uavs.size()) return routes;
  RoutesDocument d = routes;
  d.uavs.clear();
  int covered_all = 0, covered = 0;
  for (const auto& u : routes.uavs) covered_all += u.covered_cells;
  d.total_reward = d.total_length_m = 0;
  for (const auto* u : uavs) {
    d.uavs.push_back(*u);
    d.total_reward += u->reward;
    d.total_length_m += u->length_m;
    covered += u->covered_cells;
  }
  d.cover_rate = covered_all > 0 ? routes.cover_rate * covered / covered_all : 0.0;
  return d;
}

void geojson_copy(const ExportJob& job, const std::string& temp_path) {
  write_routes_geojson_to(filtered(job.routes, job.uavs), temp_path, job.target);
}

std::string qgc_plan(const ExportJob& job, const UavRoute& u) {
  return qgc_plan_text(build_uav_mission(u, job.routes, job.options, job.dem), job.options.firmware, job.routes.no_fly);
}

std::string wpl(const ExportJob& job, const UavRoute& u) {
  return wpl_text(build_uav_mission(u, job.routes, job.options, job.dem));
}

// Waypoint ceilings: --max-waypoints, else the app's.
int dji_ceiling(const ExportOptions& o) {
  return o.max_waypoints ? *o.max_waypoints
                         : (dji_profile(o).app == DjiApp::Fly ? kDjiFlyMaxWaypoints : kPilot2MaxWaypoints);
}
int litchi_ceiling(const ExportOptions& o) { return o.max_waypoints ? *o.max_waypoints : kLitchiMaxWaypoints; }

CeilingPlan ceiling_plan(const RoutesDocument& r, const UavRoute& u, const ExportOptions& o, int ceiling) {
  return plan_waypoint_ceiling(u, r, ceiling, o.camera_trigger, o.amsl);
}

// The parts of one UAV's route as files: write(part mission, photo stem) per part; the
// operator is told on stderr (an information line, not a warning: nothing is wrong) when
// the route was thinned or split.
template <typename Write>
std::vector<std::string> part_files(const ExportJob& job, const UavRoute& u, int ceiling, const std::string& app,
                                    Write write) {
  const CeilingPlan plan = ceiling_plan(job.routes, u, job.options, ceiling);
  const std::string notice = ceiling_notice(u, job.routes.sorties, plan, ceiling, app);
  if (!notice.empty()) log_info(notice);
  const UavMission mission = build_uav_mission(u, job.routes, job.options, job.dem);
  const std::string stem = uav_file_stem(u, job.routes.sorties);
  std::vector<std::string> files;
  for (size_t k = 0; k < plan.parts.size(); ++k)
    files.push_back(write(part_mission(mission, u, plan.parts[k]),
                          stem + (plan.parts.size() > 1 ? "-part" + std::to_string(k + 1) : std::string())));
  return files;
}

std::vector<std::string> dji_files(const ExportJob& job, const UavRoute& u) {
  const DjiProfile profile = dji_profile(job.options);
  return part_files(job, u, dji_ceiling(job.options), dji_app_name(profile.app),
                    [&](const PartMission& m, const std::string& stem) { return dji_kmz_bytes(m, profile, stem, job.target); });
}
size_t dji_file_count(const RoutesDocument& r, const UavRoute& u, const ExportOptions& o) {
  return ceiling_plan(r, u, o, dji_ceiling(o)).parts.size();
}

std::vector<std::string> litchi_files(const ExportJob& job, const UavRoute& u) {
  return part_files(job, u, litchi_ceiling(job.options), "Litchi",
                    [&](const PartMission& m, const std::string&) { return litchi_csv_text(m, u.uav); });
}
size_t litchi_file_count(const RoutesDocument& r, const UavRoute& u, const ExportOptions& o) {
  return ceiling_plan(r, u, o, litchi_ceiling(o)).parts.size();
}

}  // namespace

std::deque<ExportFormat> builtin_export_formats() {
  return {
      {"kml", {"libkml"}, {"kml"}, "Google Earth / QGIS: one Folder per UAV, styles, ExtendedData (covered cells with --heat)", false, through_vsimem<write_kml, kKml>, nullptr, nullptr, nullptr},
      {"gpx", {}, {"gpx"}, "GPX 1.1: one <rte> per UAV", false, through_vsimem<write_gpx, kGpx>, nullptr, nullptr, nullptr},
      {"plan", {"qgc", "qgroundcontrol"}, {"plan"}, "QGroundControl mission (geofence from the no-fly zones)", true, nullptr, qgc_plan, nullptr, nullptr},
      {"waypoints", {"wpl", "qgc-wpl", "mission-planner"}, {"waypoints"}, "QGC WPL 110 for Mission Planner / ArduPilot", true, nullptr, wpl, nullptr, nullptr},
      {"gpkg", {"geopackage"}, {"gpkg"}, "GeoPackage: layers routes, waypoints (cells with --heat)", false, through_vsimem<write_gpkg, kGpkg>, nullptr, nullptr, nullptr},
      {"geojson", {}, {"geojson", "json"}, "a copy of the routes file, filtered by --uav", false, geojson_copy, nullptr, nullptr, nullptr},
      {"dji", {"wpml", "dji-wpml"}, {"kmz"}, "DJI WPML waypoint mission for DJI Pilot 2 / DJI Fly (--dji-drone, --dji-app)", true, nullptr, nullptr, dji_files, dji_file_count},
      {"litchi", {"litchi-csv"}, {"csv"}, "Litchi mission CSV (Litchi Mission Hub import)", true, nullptr, nullptr, litchi_files, litchi_file_count},
  };
}

}  // namespace heatcover::out
