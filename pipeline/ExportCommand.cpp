// heatcover export ROUTES.geojson -o OUT: a thin command over out::export_routes().
#include <iostream>

#include "core/Error.hpp"
#include "core/Log.hpp"
#include "core/Units.hpp"
#include "export/Export.hpp"
#include "export/FormatRegistry.hpp"
#include "pipeline/Cli.hpp"
#include "pipeline/Commands.hpp"

namespace heatcover::cli {

int export_command(int argc, char** argv) {
  const std::string stage = "export";
  CommonOptions common;
  std::string input, output, altitude, speed, hover, end, firmware = "ardupilot";
  out::ExportOptions o;
  o.stage = stage;
  bool list_formats = false;
  po::options_description desc("Options");
  desc.add_options()
      ("routes", po::value(&input), "routes file written by plan (- = stdin)")
      ("output,o", po::value(&output), "output file (- = stdout); format from the extension or -of")
      ("uav", po::value(&o.uav), "export only UAV K (1-based); .plan/.waypoints then write exactly OUT")
      ("altitude", po::value(&altitude), "flight altitude above launch (or terrain with --amsl), e.g. 40m (default: the routes file's)")
      ("amsl", po::bool_switch(&o.amsl), "terrain-following absolute altitudes: DEM elevation + --altitude (needs --dem)")
      ("dem", po::value(&o.dem_path), "ground elevation raster (any GDAL raster, metres); also gives the home altitude AMSL")
      ("firmware", po::value(&firmware), "autopilot of .plan files: ardupilot (default) or px4")
      ("speed", po::value(&speed), "cruise speed, e.g. 15 or 54km/h (default: the routes file's)")
      ("hover", po::value(&hover), "hold time on launch and cover waypoints, e.g. 2s (default: the routes file's)")
      ("end", po::value(&end), "after the last waypoint of .plan/.waypoints: rtl (default when the return was budgeted), land (default for open routes) or loiter; rtl is refused for open routes")
      ("camera", po::bool_switch(&o.camera_trigger), ".plan/.waypoints: take one image (MAV_CMD_IMAGE_START_CAPTURE) at the launch and every covered cell")
      ("heat", po::value(&o.heat_path), "heat raster: adds the cells layer (.gpkg: all cells; .kml: covered cells)")
      ("formats", po::bool_switch(&list_formats), "list the formats (name, extensions, files, what, -of aliases) on stdout and exit");
  add_common_options(desc, common);
  po::positional_options_description pos;
  pos.add("routes", 1);
  ParsedArgs args = parse(stage, argc, argv, desc, pos, common);
  if (args.help) {
    print_help(stage, "ROUTES.geojson -o OUT [options]",
               "Writes routes for QGIS and ground stations, in the format of OUT's extension or -of NAME:\n" +
                   out::export_formats_help() +
                   "Per-UAV formats write one file per UAV beside OUT, named after OUT's stem:\n"
                   "-o mission.plan writes mission-uav1.plan, mission-uav2.plan, ... (mission-uav<K>-<site>.plan\n"
                   "when the launch file names the site); with --uav K exactly OUT.",
               desc);
    return 0;
  }
  if (list_formats) {
    std::cout << out::export_formats_help();
    return 0;
  }
  if (input.empty()) fail(ExitCode::Usage, stage, "", "missing the routes file (heatcover export ROUTES.geojson -o OUT)");
  if (output.empty()) fail(ExitCode::Usage, stage, "", "missing -o OUT");
  if (args.vm.count("uav") && o.uav < 1) fail(ExitCode::Usage, stage, "", "--uav must be 1 or more");
  if (!altitude.empty()) o.altitude_m = parse_length_m(altitude, "altitude");
  if (!speed.empty()) o.speed_mps = parse_speed_mps(speed, "speed");
  if (!hover.empty()) o.hover_s = parse_duration_s(hover, "hover");
  if (!end.empty()) o.end = out::mission_end_from_name(end, stage);
  if (firmware == "ardupilot" || firmware == "apm") o.firmware = out::Firmware::ArduPilot;
  else if (firmware == "px4") o.firmware = out::Firmware::Px4;
  else fail(ExitCode::Usage, stage, "", "--firmware must be ardupilot or px4, got '" + firmware + "'");
  if (!common.output_format.empty()) o.format = out::export_format_from_name(common.output_format, stage).name;
  o.overwrite = common.overwrite;
  o.creation_options = common.creation_options;

  const out::RoutesDocument routes = out::read_routes_geojson(input, stage);
  const auto written = out::export_routes(routes, output, o);
  for (const auto& w : written)
    if (w != "-") log_info(stage, "wrote " + w);
  return 0;
}

}  // namespace heatcover::cli
