#pragma once
// `heatcover export`: routes.geojson -> the registered formats (export/FormatRegistry.hpp:
// KML, GPX, QGroundControl .plan, QGC WPL 110 .waypoints, GeoPackage, a filtered GeoJSON
// copy, DJI WPML .kmz, Litchi .csv). One library function per use: export_routes() writes
// one target (one file per UAV for per-UAV formats), export_all() writes a set of formats
// into one folder (`run`'s).
#include <optional>
#include <string>
#include <vector>

#include "export/RoutesGeoJson.hpp"

namespace heatcover::out {

struct ExportFormat;  // export/FormatRegistry.hpp
enum class Firmware { ArduPilot, Px4 };
// How a ground-station mission ends after its last waypoint (--end). Rtl flies home in a
// straight line, so it is only allowed when the routes budgeted that way back.
enum class MissionEnd { Land, Loiter, Rtl };
// "land", "loiter", "rtl" -> MissionEnd; throws Error(Usage) otherwise.
MissionEnd mission_end_from_name(const std::string& name);

// "ardupilot" (or "apm"), "px4" -> Firmware; throws Error(Usage) otherwise.
Firmware firmware_from_name(const std::string& name);

// A registered format's name, alias or extension ("kml", "LIBKML", "qgc", "wpl", "json"...)
// -> its entry. Throws Error(Usage) naming the text and listing the formats otherwise.
const ExportFormat& export_format_from_name(const std::string& name);
// From the target's extension (matched like a name); throws Error(Usage) when it has none
// or an unknown one.
const ExportFormat& export_format_from_path(const std::string& path);

struct ExportOptions {
  bool overwrite = false;
  std::string format;                      // -of: a format name or alias; "": from the target's extension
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
  // DJI WPML (.kmz) and Litchi (.csv), docs/fly-dji-litchi.md.
  std::string dji_drone;              // --dji-drone (export/Dji.hpp); "": the app's default aircraft
  std::string dji_app;                // --dji-app pilot2|fly; "": the drone's app (pilot2 without --dji-drone)
  std::optional<int> max_waypoints;   // --max-waypoints N (>= 2); unset: the format's and app's ceiling
};

// The checks of the option values (export/ExportOptionsCheck.cpp), one line each,
// Error(Usage) naming the open stage (DefaultStage "export"): --uav >= 1 (0 = every UAV), --altitude and --speed
// positive, --hover not negative, --amsl needs --dem, --max-waypoints >= 2, --dji-drone and --dji-app
// known and matching. export_routes and export_all call it.
void validate(const ExportOptions& options);

// Writes one export target ("-" = stdout for single-file formats). For per-UAV formats
// (.plan, .waypoints, .kmz, .csv) without --uav, one file per UAV: <stem>-uav<K>.<ext> beside target;
// with --uav K exactly target; a route over the waypoint ceiling of .kmz/.csv adds -part<K>
// per consecutive mission. All files appear together or none (AtomicOutputSet).
// Returns the paths written.
std::vector<std::string> export_routes(const RoutesDocument& routes, const std::string& target,
                                       const ExportOptions& options);

// "uav3", or "uav3-riverbed" when the route has a launch site name: the name as lower-case
// ASCII letters and digits joined by '-', at most 40 characters (safe on every file system).
// With several sorties (sorties > 1) every sortie's file is named uavN-sK (uav2-s1, uav2-s2),
// the site's slug after it; with one sortie the names stay uavN (uav2, uav2-north).
std::string uav_file_stem(const UavRoute& route, int sorties = 1);

// One format of export_all(): single-file formats write `name`; per-UAV formats write
// <uav_file_stem>.<extension> per UAV (name unused).
struct ExportAllFile {
  std::string format;  // a registered format's name
  std::string name;
};

// A set of formats into one folder, all files together or none. By default what `run`
// writes (pipeline/RunOutputs.cpp passes its own table): routes.kml, uav<K>.plan,
// uav<K>.waypoints and, when heat_path is set, quicklook.png (rendered from the heat
// raster and the routes).
struct ExportAllOptions {
  ExportOptions export_options;   // format and uav are ignored
  std::vector<ExportAllFile> files = {{"kml", "routes.kml"}, {"plan", ""}, {"waypoints", ""}};
  bool quicklook = true;          // needs export_options.heat_path
  std::string quicklook_name = "quicklook.png";
};
std::vector<std::string> export_all(const RoutesDocument& routes, const std::string& folder,
                                    const ExportAllOptions& options);
// The file names (no folder) export_all() writes for these routes, in its order.
std::vector<std::string> export_all_names(const RoutesDocument& routes, const ExportAllOptions& options);
// The file names of one ExportAllFile for these routes (one per UAV for per-UAV formats,
// one per consecutive mission for a route over its format's waypoint ceiling).
std::vector<std::string> export_all_names(const RoutesDocument& routes, const ExportAllFile& file,
                                          const ExportOptions& options = ExportOptions{});

}  // namespace heatcover::out
