// heatcover info IMAGE: what heatcover will do with a raster, as JSON on stdout.
#include <iostream>

#include "core/Error.hpp"
#include "core/Units.hpp"
#include "geo/Raster.hpp"
#include "geo/RasterInfoJson.hpp"
#include "geo/StdinRaster.hpp"
#include "pipeline/Cli.hpp"
#include "pipeline/Commands.hpp"
#include "pipeline/StageOptions.hpp"

namespace heatcover::cli {
int info_command(int argc, char** argv) {
  CommonOptions common;
  TileCli t;
  std::string image;
  po::options_description desc("Options");
  desc.add_options()
      ("image", po::value(&image), "input raster (GeoTIFF or anything GDAL reads; - = stdin)");
  TileScope scope;
  scope.threads = false;  // info reads no pixels
  add_tile_options(desc, t, scope);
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
  if (image.empty()) fail(ExitCode::Usage, "", "missing IMAGE (see heatcover info --help)");
  geo::GridOptions grid;
  geo::PixelReadOptions read;
  finish_tile_options(t, args.vm, grid, read, nullptr);
  geo::validate(grid);  // the library's range checks (describe_raster makes them too)
  geo::validate(read);
  const geo::StdinRaster input(image);
  geo::RasterInfo info = geo::describe_raster(input.path(), grid, read);
  info.path = image;
  std::cout << geo::raster_info_json(info) << "\n";
  return 0;
}

}  // namespace heatcover::cli
