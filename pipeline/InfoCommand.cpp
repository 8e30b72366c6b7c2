// heatcover info IMAGE: what heatcover will do with a raster, as JSON on stdout.
#include <iostream>

#include "core/Error.hpp"
#include "core/Units.hpp"
#include "geo/Raster.hpp"
#include "geo/RasterInfoJson.hpp"
#include "geo/StdinRaster.hpp"
#include "pipeline/Cli.hpp"
#include "pipeline/Commands.hpp"

namespace heatcover::cli {

int info_command(int argc, char** argv) {
  CommonOptions common;
  std::string image, cell_size = "40m", t_srs;
  po::options_description desc("Options");
  desc.add_options()
      ("image", po::value(&image), "input raster (GeoTIFF or anything GDAL reads; - = stdin)")
      ("cell-size", po::value(&cell_size), "cell side on the ground (default 40m; units m, km, ft...)")
      ("t_srs", po::value(&t_srs), "grid CRS (projected, metres) instead of the automatic choice");
  add_common_options(desc, common);
  po::positional_options_description pos;
  pos.add("image", 1);
  const ParsedArgs args = parse("info", argc, argv, desc, pos, common);
  if (args.help) {
    print_help("info", "[options] IMAGE",
               "Prints, as JSON on stdout, what heatcover will do with IMAGE: size, bands and their\n"
               "roles (R, G, B, NIR, gray, alpha), data type, CRS, the grid CRS and why, ground pixel\n"
               "size, the cell grid (origin, rows x cols) and how valid pixels are known.",
               desc);
    return 0;
  }
  if (image.empty()) fail(ExitCode::Usage, "info", "", "missing IMAGE (see heatcover info --help)");
  geo::GridOptions grid;
  grid.cell_size_m = parse_length_m(cell_size, "--cell-size");
  if (!(grid.cell_size_m > 0))
    fail(ExitCode::Usage, "info", "", "--cell-size must be positive, got '" + cell_size + "'");
  grid.target_srs = t_srs;
  grid.stage = "info";
  const geo::StdinRaster input(image, "info");
  geo::RasterInfo info = geo::describe_raster(input.path(), grid);
  info.path = image;
  std::cout << geo::raster_info_json(info) << "\n";
  return 0;
}

}  // namespace heatcover::cli
