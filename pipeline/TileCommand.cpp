// heatcover tile IMAGE -o CELLS: the cell grid in real coordinates (see geo/Tiler.hpp).
#include "core/Error.hpp"
#include "core/Log.hpp"
#include "core/Units.hpp"
#include "geo/Tiler.hpp"
#include "pipeline/Cli.hpp"
#include "pipeline/Commands.hpp"
#include "pipeline/GridCli.hpp"
#include "pipeline/QgisOutputs.hpp"
#include "pipeline/StageOptions.hpp"

namespace heatcover::cli {
int tile_command(int argc, char** argv) {
  CommonOptions common;
  int max_pixels = 0;
  std::string src_nodata, image, output, cell_size = "40m", t_srs, threads;
  po::options_description desc("Options");
  desc.add_options()
      ("image", po::value(&image), "input raster (GeoTIFF or anything GDAL reads; - = stdin)")
      ("output,o", po::value(&output), "cell grid: .gpkg (grid CRS), .geojson (RFC 7946, WGS84), - = GeoJSON on stdout")
      ("cell-size", po::value(&cell_size), "cell side on the ground (default 40m; units m, km, ft...)")
      ("t_srs", po::value(&t_srs), "grid CRS (projected, metres) instead of the automatic choice")
      ("src-nodata", po::value(&src_nodata), "no-data value of the image's bands (overrides its own; for untagged black or white fill)")
      ("max-pixels-per-cell", po::value(&max_pixels)->default_value(0),
       "read at most N x N samples per cell (finer imagery is averaged down, from an overview when the image has one; 0 = up to 128)");
  GridCli grid_cli;
  add_grid_options(desc, grid_cli);
  add_threads_option(desc, threads);
  add_common_options(desc, common);
  po::positional_options_description pos;
  pos.add("image", 1).add("output", 1);
  const ParsedArgs args = parse("tile", argc, argv, desc, pos, common);
  if (args.help) {
    print_help("tile", "[options] IMAGE -o CELLS",
               "Cuts IMAGE into square cells of --cell-size ground metres in a metric grid CRS and\n"
               "writes one polygon per cell with row, col, center_x, center_y (grid CRS), lon, lat\n"
               "(WGS84), valid_fraction and the mean and standard deviation of every band.\n"
               "-co options are layer creation options of the output driver.",
               desc);
    return 0;
  }
  if (image.empty()) fail(ExitCode::Usage, "tile", "", "missing IMAGE (see heatcover tile --help)");
  if (output.empty()) fail(ExitCode::Usage, "tile", "", "missing -o CELLS (see heatcover tile --help)");
  geo::TileOptions opt;
  opt.image = image;
  opt.output = output;
  opt.format = common.output_format;
  opt.creation_options = common.creation_options;
  opt.overwrite = common.overwrite;
  opt.grid.cell_size_m = cell_size_option(cell_size, "tile");
  opt.grid.target_srs = t_srs;
  opt.threads = threads_option(args.vm, threads, "tile");
  if (!src_nodata.empty()) {
    try {
      opt.read.src_nodata = parse_number(src_nodata, "src-nodata");
    } catch (const Error& e) {
      fail(ExitCode::Usage, "tile", "", e.message());
    }
  }
  finish_grid_options(grid_cli, args.vm, opt.grid, "tile");
  if (max_pixels < 0 || max_pixels > 128)
    fail(ExitCode::Usage, "tile", "", "--max-pixels-per-cell must be from 1 to 128, or 0 for the default");
  opt.read.max_pixels_per_cell = max_pixels;
  const geo::TileResult r = geo::tile_image(opt, make_progress(common));
  pipeline::style_cell_grid(output, r.driver, "tile");
  log_info("tile", std::to_string(r.info.grid.rows) + " x " + std::to_string(r.info.grid.cols) +
                       " cells of " + format_length(r.info.grid.cell_size_m) + " in " +
                       r.info.grid_crs_id + " (" + std::to_string(r.cells_with_data) +
                       " with data) -> " + (output == "-" ? std::string("stdout") : output));
  return 0;
}

}  // namespace heatcover::cli
