// heatcover render HEAT.tif [ROUTES.geojson] -o PNG: a thin command over out::render_quicklook().
#include "core/Error.hpp"
#include "core/Log.hpp"
#include "export/Render.hpp"
#include "pipeline/Cli.hpp"
#include "pipeline/Commands.hpp"

namespace heatcover::cli {

int render_command(int argc, char** argv) {
  const std::string stage = "render";
  CommonOptions common;
  std::string heat, routes_path, output;
  out::RenderOptions o;
  po::options_description desc("Options");
  desc.add_options()
      ("heat", po::value(&heat), "heat raster (heat.tif from classify, - = stdin)")
      ("routes", po::value(&routes_path), "routes file from plan (optional)")
      ("output,o", po::value(&output), "PNG file to write (- = stdout)")
      ("size", po::value(&o.map_size_px), "longer side of the map area in pixels (default 1000)")
      ("title", po::value(&o.title), "title line (default: algorithm, UAVs, R, cover rate)");
  add_common_options(desc, common);
  po::positional_options_description pos;
  pos.add("heat", 1).add("routes", 1);
  ParsedArgs args = parse(stage, argc, argv, desc, pos, common);
  if (args.help) {
    print_help(stage, "HEAT.tif [ROUTES.geojson] -o PNG [options]",
               "Draws a quick look: heat in a colour scale with a legend, each UAV's route in its own colour\n"
               "(launch = triangle), scale bar, north arrow and the fleet totals.",
               desc);
    return 0;
  }
  if (heat.empty()) fail(ExitCode::Usage, "", "missing the heat raster (heatcover render HEAT.tif [ROUTES] -o PNG)");
  if (output.empty()) fail(ExitCode::Usage, "", "missing -o PNG");
  if (o.map_size_px < 50 || o.map_size_px > 20000) fail(ExitCode::Usage, "", "--size must be in 50..20000");
  if (heat == "-" && routes_path == "-") fail(ExitCode::Usage, "", "only one input can come from stdin");
  o.overwrite = common.overwrite;
  if (routes_path.empty()) {
    out::render_quicklook(heat, nullptr, output, o);
  } else {
    const out::RoutesDocument routes = out::read_routes_geojson(routes_path);
    out::render_quicklook(heat, &routes, output, o);
  }
  if (output != "-") log_info("wrote " + output);
  return 0;
}

}  // namespace heatcover::cli
