// heatcover export ROUTES.geojson -o OUT: a thin command over out::export_routes().
#include <iostream>

#include "core/Error.hpp"
#include "core/Log.hpp"
#include "export/Export.hpp"
#include "export/FormatRegistry.hpp"
#include "pipeline/Cli.hpp"
#include "pipeline/Commands.hpp"
#include "pipeline/StageOptions.hpp"

namespace heatcover::cli {

int export_command(int argc, char** argv) {
  const std::string stage = "export";
  CommonOptions common;
  std::string input, output;
  ExportCli e;
  out::ExportOptions& o = e.options;
  bool list_formats = false;
  po::options_description desc("Options");
  desc.add_options()
      ("routes", po::value(&input), "routes file written by plan (- = stdin)")
      ("output,o", po::value(&output), "output file (- = stdout); format from the extension or -of");
  add_export_options(desc, e, StageScope::Command);
  desc.add_options()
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
  if (input.empty()) fail(ExitCode::Usage, "", "missing the routes file (heatcover export ROUTES.geojson -o OUT)");
  if (output.empty()) fail(ExitCode::Usage, "", "missing -o OUT");
  finish_export_options(e, args.vm, common);
  if (!common.output_format.empty()) o.format = out::export_format_from_name(common.output_format).name;
  out::validate(o);

  const out::RoutesDocument routes = out::read_routes_geojson(input);
  const auto written = out::export_routes(routes, output, o);
  for (const auto& w : written)
    if (w != "-") log_info("wrote " + w);
  return 0;
}

}  // namespace heatcover::cli
