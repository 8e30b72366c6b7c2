// heatcover info IMAGE: what heatcover will do with a raster, as JSON on stdout.
#include <iostream>

#include "core/Error.hpp"
#include "core/Units.hpp"
#include "geo/Raster.hpp"
#include "geo/RasterInfoJson.hpp"
#include "geo/StdinRaster.hpp"
#include "pipeline/Cli.hpp"
#include "pipeline/Commands.hpp"
#include "pipeline/GridCli.hpp"
#include "pipeline/StageOptions.hpp"

namespace heatcover::cli {
int info_command(int argc, char** argv) {
  CommonOptions common;
  int max_pixels = 0;
  std::string src_nodata, image, cell_size = "40m", t_srs;
  po::options_description desc("Options");
  desc.add_options()
      ("image", po::value(&image), "input raster (GeoTIFF or anything GDAL reads; - = stdin)")
      ("cell-size", po::value(&cell_size), "cell side on the ground (default 40m; units m, km, ft...)")
      ("t_srs", po::value(&t_srs), "grid CRS (projected, metres) instead of the automatic choice")
      ("src-nodata", po::value(&src_nodata), "no-data value of the image's bands (overrides its own; for untagged black or white fill)")
      ("max-pixels-per-cell", po::value(&max_pixels)->default_value(0),
       "read at most N x N samples per cell (finer imagery is averaged down, from an overview when the image has one; 0 = up to 128)");
  GridCli grid_cli;
  add_grid_options(desc, grid_cli);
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
  geo::PixelReadOptions read;
  grid.cell_size_m = cell_size_option(cell_size, "info");
  grid.target_srs = t_srs;
  if (!src_nodata.empty()) {
    try {
      read.src_nodata = parse_number(src_nodata, "src-nodata");
    } catch (const Error& e) {
      fail(ExitCode::Usage, "info", "", e.message());
    }
  }
  finish_grid_options(grid_cli, args.vm, grid, "info");
  if (max_pixels < 0 || max_pixels > 128)
    fail(ExitCode::Usage, "info", "", "--max-pixels-per-cell must be from 1 to 128, or 0 for the default");
  read.max_pixels_per_cell = max_pixels;
  const geo::StdinRaster input(image, "info");
  geo::RasterInfo info = geo::describe_raster(input.path(), grid, read);
  info.path = image;
  std::cout << geo::raster_info_json(info) << "\n";
  return 0;
}

}  // namespace heatcover::cli
