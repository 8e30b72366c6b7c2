// The product's export formats: one line each (name, aliases, extensions, summary, one
// file per UAV or not, writer). A new format is its writer in its own source file, listed
// in export/CMakeLists.txt, and one line here; export_routes(), `export --help`,
// `export --formats` and the messages follow.
#include <cpl_vsi.h>

#include "core/Error.hpp"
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
  RoutesWriteOptions wo;
  wo.overwrite = true;  // temp_path is the caller's temporary
  write_routes_geojson(filtered(job.routes, job.uavs), temp_path, wo);
}

std::string qgc_plan(const ExportJob& job, const UavRoute& u) {
  return qgc_plan_text(build_uav_mission(u, job.routes, job.options, job.dem), job.options.firmware, job.routes.no_fly);
}

std::string wpl(const ExportJob& job, const UavRoute& u) {
  return wpl_text(build_uav_mission(u, job.routes, job.options, job.dem));
}

}  // namespace

std::deque<ExportFormat> builtin_export_formats() {
  return {
      {"kml", {"libkml"}, {"kml"}, "Google Earth / QGIS: one Folder per UAV, styles, ExtendedData (covered cells with --heat)", false, through_vsimem<write_kml, kKml>, nullptr},
      {"gpx", {}, {"gpx"}, "GPX 1.1: one <rte> per UAV", false, through_vsimem<write_gpx, kGpx>, nullptr},
      {"plan", {"qgc", "qgroundcontrol"}, {"plan"}, "QGroundControl mission (geofence from the no-fly zones)", true, nullptr, qgc_plan},
      {"waypoints", {"wpl", "qgc-wpl", "mission-planner"}, {"waypoints"}, "QGC WPL 110 for Mission Planner / ArduPilot", true, nullptr, wpl},
      {"gpkg", {"geopackage"}, {"gpkg"}, "GeoPackage: layers routes, waypoints (cells with --heat)", false, through_vsimem<write_gpkg, kGpkg>, nullptr},
      {"geojson", {}, {"geojson", "json"}, "a copy of the routes file, filtered by --uav", false, geojson_copy, nullptr},
  };
}

}  // namespace heatcover::out
