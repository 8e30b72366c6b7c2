// The flight group (plan, export) and the export group (export, run) of options, declared
// once here (pipeline/StageOptions.hpp).
#include "core/Error.hpp"
#include "core/Units.hpp"
#include "export/Dji.hpp"
#include "pipeline/StageOptions.hpp"

namespace heatcover::cli {

void add_flight_options(po::options_description& desc, FlightCli& f, FlightFor what) {
  const bool plan = what == FlightFor::Plan;
  desc.add_options()
      ("altitude", po::value(&f.altitude),
       plan ? "flight altitude above launch (default 40m)"
            : "flight altitude above launch (or terrain with --amsl), e.g. 40m (default: the routes file's)")
      ("speed", po::value(&f.speed),
       plan ? "cruise speed (default: the vehicle profile's, 15m/s)"
            : "cruise speed, e.g. 15 or 54km/h (default: the routes file's)")
      ("hover", po::value(&f.hover),
       plan ? "hover time over each covered cell (default: the vehicle profile's, 2s)"
            : "hold time on launch and cover waypoints, e.g. 2s (default: the routes file's)");
}

void add_export_options(po::options_description& desc, ExportCli& e, StageScope scope) {
  out::ExportOptions& o = e.options;
  if (scope == StageScope::Command) {
    desc.add_options()
        ("uav", po::value(&o.uav), "export only UAV K (1-based); .plan/.waypoints then write exactly OUT")
        ("heat", po::value(&o.heat_path), "heat raster: adds the cells layer (.gpkg: all cells; .kml: covered cells)");
    add_flight_options(desc, e.flight, FlightFor::Export);
  }
  desc.add_options()
      ("amsl", po::bool_switch(&o.amsl), "terrain-following absolute altitudes: DEM elevation + --altitude (needs --dem)")
      ("dem", po::value(&o.dem_path), "ground elevation raster (any GDAL raster, metres); also gives the home altitude AMSL")
      ("firmware", po::value(&e.firmware), "autopilot of .plan files: ardupilot (default; also apm) or px4")
      ("end", po::value(&e.end), "after the last waypoint of .plan/.waypoints: rtl (default when the return was budgeted), land (default for open routes) or loiter; rtl is refused for open routes")
      ("camera", po::bool_switch(&o.camera_trigger), ".plan/.waypoints: take one image (MAV_CMD_IMAGE_START_CAPTURE) at the launch and every covered cell; .kmz/.csv: a photo there")
      ("dji-drone", po::value(&o.dji_drone), ("aircraft of .kmz files: " + out::dji_drone_list() + " (default: m3t with pilot2, mini4 with fly)").c_str())
      ("dji-app", po::value(&o.dji_app), "app that flies .kmz files: pilot2 (enterprise aircraft, the default) or fly (DJI Fly, consumer aircraft)")
      ("max-waypoints", po::value(&e.max_waypoints), "waypoints per .kmz/.csv mission (>= 2; default: Litchi 99, DJI Fly 99, DJI Pilot 2 65535): longer routes are thinned, then split into consecutive missions");
}

void finish_export_options(ExportCli& e, const po::variables_map& vm, const CommonOptions& common) {
  out::ExportOptions& o = e.options;
  // --uav 0 would read as "every UAV" (the library's unset value).
  if (vm.count("uav") && o.uav == 0) fail(ExitCode::Usage, "", "--uav must be 1 or more");
  if (!e.flight.altitude.empty()) o.altitude_m = parse_length_m(e.flight.altitude, "altitude");
  if (!e.flight.speed.empty()) o.speed_mps = parse_speed_mps(e.flight.speed, "speed");
  if (!e.flight.hover.empty()) o.hover_s = parse_duration_s(e.flight.hover, "hover");
  if (!e.end.empty()) o.end = out::mission_end_from_name(e.end);
  if (!e.firmware.empty()) o.firmware = out::firmware_from_name(e.firmware);
  if (vm.count("max-waypoints")) o.max_waypoints = e.max_waypoints;
  o.overwrite = common.overwrite;
  o.creation_options = common.creation_options;
}

}  // namespace heatcover::cli
