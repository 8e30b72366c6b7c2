// The tile group of options (info, tile, classify, run): the cell grid, how pixels are
// read, the worker threads. Declared once here (pipeline/StageOptions.hpp).
#include "core/Error.hpp"
#include "core/Threads.hpp"
#include "core/Units.hpp"
#include "pipeline/StageOptions.hpp"

namespace heatcover::cli {

double cell_size_option(const std::string& text) {
  try {
    return parse_length_m(text, "cell-size");
  } catch (const Error& e) {
    fail(ExitCode::Usage, "", e.message());
  }
}

void add_threads_option(po::options_description& desc, std::string& threads) {
  desc.add_options()
      ("threads", po::value(&threads), "worker threads: N or ALL_CPUS (default: GDAL_NUM_THREADS if set, else ALL_CPUS; 1 = one thread). tile and classify read and compute rows of cells on them, the optimiser (--algorithm best) searches on them; the outputs are the same for any N (plans: for a given N with --iterations)");
}

int threads_option(const po::variables_map& vm, const std::string& threads) {
  if (vm.count("threads") && threads.empty())
    fail(ExitCode::Usage, "", "--threads '': expected a number of threads or ALL_CPUS");
  return parse_threads(threads);
}

void add_max_pixels_option(po::options_description& desc, int& value, PixelsFor what) {
  desc.add_options()
      ("max-pixels-per-cell", po::value(&value)->default_value(value),
       what == PixelsFor::Statistics
           ? "read at most N x N samples per cell (finer imagery is averaged down, from an overview when the image has one; 0 = up to 128)"
           : "compute features from at most N x N samples per cell (finer imagery is averaged down while reading; 0 = every pixel); in run also the samples of cells.gpkg's statistics");
}

void add_tile_options(po::options_description& desc, TileCli& t, TileScope scope) {
  desc.add_options()
      ("cell-size", po::value(&t.cell_size), "cell side on the ground (default 40m; units m, km, ft...; at most 10 km)")
      ("t_srs", po::value(&t.t_srs), "grid CRS (projected, metres) instead of the automatic choice")
      ("src-nodata", po::value(&t.src_nodata), "no-data value of the image's bands (overrides its own; for untagged black or white fill)");
  if (scope.max_pixels) add_max_pixels_option(desc, t.max_pixels, PixelsFor::Statistics);
  add_grid_options(desc, t.grid);
  if (scope.threads) add_threads_option(desc, t.threads);
}

void finish_tile_options(const TileCli& t, const po::variables_map& vm, geo::GridOptions& grid,
                         geo::PixelReadOptions& read, int* threads) {
  grid.cell_size_m = cell_size_option(t.cell_size);
  grid.target_srs = t.t_srs;
  finish_grid_options(t.grid, vm, grid);
  if (!t.src_nodata.empty()) {
    try {
      read.src_nodata = parse_number(t.src_nodata, "src-nodata");
    } catch (const Error& e) {
      fail(ExitCode::Usage, "", e.message());
    }
  }
  read.max_pixels_per_cell = t.max_pixels;
  if (threads) *threads = threads_option(vm, t.threads);
}

}  // namespace heatcover::cli
