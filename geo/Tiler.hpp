#pragma once
// `heatcover tile` as a library call: describe the image, read it one row of cells at a
// time (on --threads workers), and write the cell grid with valid_fraction and per-band mean/std per cell.
#include <string>
#include <vector>

#include "core/Progress.hpp"
#include "geo/Raster.hpp"

namespace heatcover::geo {

struct TileOptions {
  std::string image;                          // input raster
  std::string output;                         // .gpkg, .geojson, ..., "-" = GeoJSON on stdout
  std::string format;                         // -of (empty: from the extension)
  std::vector<std::string> creation_options;  // -co, layer creation options
  bool overwrite = false;
  GridOptions grid;                           // cell size, -t_srs, placement
  PixelReadOptions read;                      // --src-nodata
  // --threads: rows of cells read and reduced in parallel, one GDAL dataset handle per
  // thread (core/Threads.hpp parse_threads); the output is the same for any value.
  int threads = 1;
};

struct TileResult {
  RasterInfo info;
  long long cells = 0;            // features written (= grid rows * cols)
  long long cells_with_data = 0;  // cells with valid_fraction > 0
  std::string driver;             // OGR driver used
};

// The range checks of the options (cell size, samples per cell), Error(Usage) naming
// the open stage; tile_image calls it before anything is opened.
void validate(const TileOptions& options);

// Throws Error (input, data, crs, output, interrupted) naming the stage and file.
TileResult tile_image(const TileOptions& options, const ProgressFn& progress = no_progress());

}  // namespace heatcover::geo
