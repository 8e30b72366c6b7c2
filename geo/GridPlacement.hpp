#pragma once
// Where the cell grid lies: one global lattice of cells shared by shards cut from different
// files or windows (--grid-origin X,Y --grid-crs EPSG:N, or --grid-from REF.tif), and the
// window of it one run processes (--srcwin in cells, --projwin in the grid CRS, as in
// gdal_translate). docs/large-imagery.md ("Sharded runs") gives the rules:
// - the lattice: cell (i, j) of the lattice spans [x0 + j s, x0 + (j+1) s] x
//   [y0 - (i+1) s, y0 - i s]; without a lattice option the lattice starts at the image's
//   top-left corner (the grid of `tile`);
// - the full grid of an image: the fewest lattice cells covering its footprint;
// - a window selects the cells of the full grid whose index range it contains (--srcwin:
//   columns XOFF .. XOFF+XSIZE-1, rows YOFF .. YOFF+YSIZE-1; --projwin: the cells whose
//   centre lies in [ULX, LRX) x (LRY, ULY]), clipped to the full grid. Windows that tile the
//   grid without overlap give every cell to exactly one shard.
#include <array>
#include <optional>
#include <string>

#include "geo/CellGrid.hpp"

namespace heatcover::geo {

struct GridPlacement {
  std::optional<XY> origin;   // --grid-origin X,Y: a lattice corner in the grid CRS
  std::string grid_crs;       // --grid-crs: the grid CRS (lattice at 0,0 without --grid-origin)
  std::string grid_from;      // --grid-from REF.tif: CRS, cell size and lattice of a raster
  // --srcwin XOFF YOFF XSIZE YSIZE in cells of the full grid.
  std::optional<std::array<long long, 4>> srcwin;
  // --projwin ULX ULY LRX LRY in the grid CRS.
  std::optional<std::array<double, 4>> projwin;

  bool has_lattice() const { return origin || !grid_crs.empty() || !grid_from.empty(); }
  bool has_window() const { return srcwin || projwin; }
};

// The lattice a raster defines (--grid-from): its CRS, pixel size (= cell size) and
// top-left corner. Refuses what is not a cell grid (no geotransform, rotated or
// south-up, non-square pixels, no CRS or one not projected in metres): Error(Data);
// unreadable: Error(Input).
struct GridReference {
  std::string crs_wkt;
  double origin_x = 0, origin_y = 0;
  double cell_size_m = 0;
};
GridReference read_grid_reference(const std::string& path);

// A window of the full grid, in its cells.
struct GridWindow {
  int col_off = 0, row_off = 0;
  int cols = 0, rows = 0;
};

// The window of placement on full (whole grid when no window is given). Throws
// Error(Usage) for a window that selects no cell of the grid.
GridWindow window_of(const CellGrid& full, const GridPlacement& placement, const std::string& path);

// Window w of full: the same lattice, origin moved by whole cells.
CellGrid sub_grid(const CellGrid& full, const GridWindow& w);

// w grown by halo cells on every side, clipped to full (for features that look at the
// neighbouring cells: a shard reads them so that its border cells match the one-shot run).
GridWindow grow_window(const CellGrid& full, const GridWindow& w, int halo);

}  // namespace heatcover::geo
