#pragma once
// `heatcover export`: routes.geojson -> KML, GPX, QGroundControl .plan, QGC WPL 110
// .waypoints, GeoPackage, or a filtered GeoJSON copy. One library function per use:
// export_routes() writes one target (one file per UAV for .plan/.waypoints), export_all()
// writes the set `run` puts in its output folder.
#include <optional>
#include <string>
#include <vector>

#include "export/RoutesGeoJson.hpp"

namespace heatcover::out {

enum class ExportFormat { Kml, Gpx, Plan, Waypoints, Gpkg, GeoJson };
enum class Firmware { ArduPilot, Px4 };
// How a ground-station mission ends after its last waypoint (--end). Rtl flies home in a
// straight line, so it is only allowed when the routes budgeted that way back.
enum class MissionEnd { Land, Loiter, Rtl };
// "land", "loiter", "rtl" -> MissionEnd; throws Error(Usage) otherwise.
MissionEnd mission_end_from_name(const std::string& name, const std::string& stage = "export");

// "ardupilot" (or "apm"), "px4" -> Firmware; throws Error(Usage) otherwise.
Firmware firmware_from_name(const std::string& name, const std::string& stage = "export");

// "kml", "LIBKML", "gpx", "plan", "qgc", "waypoints", "wpl", "gpkg", "geojson"... -> format.
// Throws Error(Usage) naming the text when it is none of them.
ExportFormat export_format_from_name(const std::string& name, const std::string& stage = "export");
// From the target's extension; throws Error(Usage) when the extension is unknown.
ExportFormat export_format_from_path(const std::string& path, const std::string& stage = "export");
const char* export_format_extension(ExportFormat format);

struct ExportOptions {
  std::string stage = "export";
  bool overwrite = false;
  std::optional<ExportFormat> format;      // -of; otherwise from the target's extension
  int uav = 0;                             // --uav K (1-based); 0 = every UAV
  // Flight parameters; unset = the value stored in the routes file.
  std::optional<double> altitude_m;        // above the launch point (or above terrain with amsl)
  std::optional<double> speed_mps;
  std::optional<double> hover_s;           // hold time on launch and cover waypoints
  bool amsl = false;                       // terrain-following absolute altitudes (needs dem_path)
  std::string dem_path;                    // any GDAL raster of ground elevation in metres
  Firmware firmware = Firmware::ArduPilot;
  // Unset: rtl for routes that end at their launch with the return budgeted, land otherwise.
  // Rtl on an open route (planned with --no-return) is refused.
  std::optional<MissionEnd> end;
  // --camera: one MAV_CMD_IMAGE_START_CAPTURE (2000, one image) after every launch and cover
  // waypoint, taken during its hover (as QGroundControl's Survey writes hover-and-capture).
  bool camera_trigger = false;
  std::string heat_path;                   // heat raster: adds the cells layer (gpkg, kml)
  std::vector<std::string> creation_options;  // -co, passed to the OGR driver (kml, gpx, gpkg)
};

// The checks of the option values (export/ExportOptionsCheck.cpp), one line each,
// Error(Usage) naming options.stage: --uav >= 1 (0 = every UAV), --altitude and --speed
// positive, --hover not negative, --amsl needs --dem. export_routes and export_all call it.
void validate(const ExportOptions& options);

// Writes one export target ("-" = stdout for single-file formats). For .plan and
// .waypoints without --uav, one file per UAV: <stem>-uav<K>.<ext> beside target; with
// --uav K exactly target. All files appear together or none (AtomicOutputSet).
// Returns the paths written.
std::vector<std::string> export_routes(const RoutesDocument& routes, const std::string& target,
                                       const ExportOptions& options);

// "uav3", or "uav3-riverbed" when the route has a launch site name: the name as lower-case
// ASCII letters and digits joined by '-', at most 40 characters (safe on every file system).
// With several sorties (sorties > 1) every sortie's file is named uavN-sK (uav2-s1, uav2-s2),
// the site's slug after it; with one sortie the names stay uavN (uav2, uav2-north).
std::string uav_file_stem(const UavRoute& route, int sorties = 1);

// What `run` writes into its output folder: routes.kml, uav<K>.plan, uav<K>.waypoints and,
// when heat_path is set, quicklook.png (rendered from the heat raster and the routes).
struct ExportAllOptions {
  ExportOptions export_options;   // format and uav are ignored
  bool quicklook = true;          // needs export_options.heat_path
};
std::vector<std::string> export_all(const RoutesDocument& routes, const std::string& folder,
                                    const ExportAllOptions& options);

}  // namespace heatcover::out
