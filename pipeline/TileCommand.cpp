// heatcover tile IMAGE -o CELLS: the cell grid in real coordinates (see geo/Tiler.hpp).
#include "core/Error.hpp"
#include "core/Log.hpp"
#include "core/Units.hpp"
#include "geo/Tiler.hpp"
#include "pipeline/Cli.hpp"
#include "pipeline/Commands.hpp"
#include "pipeline/QgisOutputs.hpp"
#include "pipeline/StageOptions.hpp"

namespace heatcover::cli {
int tile_command(int argc, char** argv) {
  CommonOptions common;
  TileCli t;
  geo::TileOptions opt;
  po::options_description desc("Options");
  desc.add_options()
      ("image", po::value(&opt.image), "input raster (GeoTIFF or anything GDAL reads; - = stdin)")
      ("output,o", po::value(&opt.output), "cell grid: .gpkg (grid CRS), .geojson (RFC 7946, WGS84), - = GeoJSON on stdout");
  add_tile_options(desc, t, TileScope{});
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
  if (opt.image.empty()) fail(ExitCode::Usage, "", "missing IMAGE (see heatcover tile --help)");
  if (opt.output.empty()) fail(ExitCode::Usage, "", "missing -o CELLS (see heatcover tile --help)");
  opt.format = common.output_format;
  opt.creation_options = common.creation_options;
  opt.overwrite = common.overwrite;
  finish_tile_options(t, args.vm, opt.grid, opt.read, &opt.threads);
  geo::validate(opt);  // the library's range checks (tile_image makes them too)
  const geo::TileResult r = geo::tile_image(opt, make_progress(common));
  pipeline::style_cell_grid(opt.output, r.driver);
  log_info(std::to_string(r.info.grid.rows) + " x " + std::to_string(r.info.grid.cols) +
                       " cells of " + format_length(r.info.grid.cell_size_m) + " in " +
                       r.info.grid_crs_id + " (" + std::to_string(r.cells_with_data) +
                       " with data) -> " + (opt.output == "-" ? std::string("stdout") : opt.output));
  return 0;
}

}  // namespace heatcover::cli
