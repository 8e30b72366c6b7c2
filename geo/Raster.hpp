#pragma once
// What heatcover does with an input raster: band roles, the grid CRS and the cell grid,
// and block-wise access to the pixels of each row of cells (shared by `tile` statistics
// and `classify` features, so both see exactly the same pixels).
//
// CONTRACT: declared here first so every module can build against it; implemented in
// geo/Raster.cpp (grid choice) and geo/CellPixels.cpp (pixel access).
#include <cstdint>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "core/Progress.hpp"
#include "geo/CellGrid.hpp"
#include "geo/GridPlacement.hpp"

namespace heatcover::geo {

struct GridOptions {
  double cell_size_m = 40.0;
  std::string target_srs;  // -t_srs; empty = automatic (image CRS if metric, else UTM zone)
  // Added (additive): the global lattice and the window of one shard (geo/GridPlacement.hpp).
  GridPlacement placement;
};

// Added (additive): how pixels are read (describe_raster and CellPixelReader take the
// same options so they agree on validity).
struct PixelReadOptions {
  // --src-nodata: a no-data value for images whose fill area is not tagged (e.g. black
  // corners), applied to every band, overriding the image's own. Empty = the image's own.
  std::optional<double> src_nodata;
  // Read at most this many samples per cell side (GDAL average resampling of the finer
  // pixels); 0 = the image's own resolution up to kMaxPixelsPerCell. Bounds the work per
  // cell on very fine imagery (0.3 m pixels give 133 per 40 m cell side).
  int max_pixels_per_cell = 0;
};

// Which band is which (0-based band indices, -1 when absent).
struct BandRoles {
  int red = -1, green = -1, blue = -1, nir = -1, gray = -1, alpha = -1;
};

struct RasterInfo {
  std::string path;
  int width = 0, height = 0, band_count = 0;
  std::string data_type;             // GDAL name of band 1's type ("Byte", "UInt16", ...)
  std::vector<std::string> band_descriptions;  // colour interpretation per band
  BandRoles roles;
  bool has_nodata = false;
  double nodata = 0;
  std::string crs_name;              // the image's CRS
  std::string crs_wkt;
  bool crs_is_metric = false;        // projected, metre units, scale error < 1% at the centre
  double scale_error = 0;            // |grid metres / ground metres - 1| at the centre
  double pixel_size_x_m = 0, pixel_size_y_m = 0;  // ground metres at the image centre
  double center_lon = 0, center_lat = 0;
  CellGrid grid;                     // the cell grid heatcover will use
  std::string grid_crs_name;         // e.g. "WGS 84 / UTM zone 34S"
  std::string grid_crs_reason;       // why this grid CRS was chosen
  // Added with the implementation (additive):
  std::string grid_crs_id;           // "EPSG:32634" when the grid CRS has an authority code
  std::string band_roles_reason;     // how the roles were decided (tags, or band count)
  std::string mask_kind;             // how valid pixels are known (alpha, no-data, none)
  int pixels_per_cell = 0;           // CellPixelReader's ppc for this grid
  bool warped = false;               // true when pixels go through GDAL's warper (CRS differs)
  // Added for shards and overviews (additive):
  CellGrid full_grid;                // the whole grid of the image; `grid` is its `window`
  GridWindow window;                 // of full_grid (all of it without --srcwin/--projwin)
  int overview_level = -1;           // overview the cell reader reads (-1: full resolution)
  int overview_count = 0;            // overviews of the image
  double read_pixel_size = 0;        // pixel size of the level read, in image CRS units
};

// The range checks of the grid and read options (geo/RasterOptions.cpp), one line each,
// Error(Usage) naming `stage`: --cell-size positive and at most 10 km (kMaxCellSizeM),
// --max-pixels-per-cell from 0 to 128. describe_raster calls both.
constexpr double kMaxCellSizeM = 10000;
void validate(const GridOptions& options);  // errors carry the open stage (core/ErrorContext)
void validate(const PixelReadOptions& options);

// Opens and validates the image (north-up geotransform, a CRS, non-empty) and decides
// the cell grid. Throws Error(Input/Data/Crs) naming the file.
RasterInfo describe_raster(const std::string& path, const GridOptions& options);
RasterInfo describe_raster(const std::string& path, const GridOptions& options,
                           const PixelReadOptions& read);

// The pixels of one row of cells, resampled onto the grid CRS when the image is in
// another CRS. ppc = pixels per cell side. Values are in the image's units (Byte 0..255,
// UInt16 0..65535, ...); scale() tells the factor that maps them to [0, 1].
struct CellRowPixels {
  int row = 0;
  int cols = 0;
  int ppc = 0;
  int bands = 0;                 // colour bands (alpha excluded)
  std::vector<float> values;     // [band][y][x], y in [0, ppc), x in [0, cols*ppc)
  std::vector<uint8_t> valid;    // [y][x]: inside the image, not no-data, alpha > 0
  float value(int band, int col, int y, int x) const {
    return values[(size_t(band) * ppc + y) * size_t(cols) * ppc + size_t(col) * ppc + x];
  }
  bool is_valid(int col, int y, int x) const {
    return valid[size_t(y) * size_t(cols) * ppc + size_t(col) * ppc + x] != 0;
  }
};

class CellPixelReader {
 public:
  CellPixelReader(const std::string& path, const CellGrid& grid);
  CellPixelReader(const std::string& path, const CellGrid& grid, const PixelReadOptions& options);
  ~CellPixelReader();
  CellPixelReader(const CellPixelReader&) = delete;
  CellPixelReader& operator=(const CellPixelReader&) = delete;

  int pixels_per_cell() const;
  int band_count() const;        // colour bands (alpha excluded)
  BandRoles roles() const;       // indices into the colour bands
  double scale() const;          // multiply values by this to get [0, 1]
  // Rows must be read in increasing order; memory is one row of cells.
  CellRowPixels read_row(int row);

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace heatcover::geo
