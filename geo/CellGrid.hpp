#pragma once
// The 40 m cell grid in a metric CRS (the "grid CRS"). Row 0 is the top row, col 0 the
// left column; cell (row, col) spans [origin_x + col*s, origin_x + (col+1)*s] x
// [origin_y - (row+1)*s, origin_y - row*s]. The geotransform of a heat raster with one
// pixel per cell is exactly geotransform().
#include <array>
#include <optional>
#include <string>

namespace heatcover::geo {

struct XY {
  double x = 0;
  double y = 0;
};

struct CellGrid {
  std::string crs_wkt;   // grid CRS, WKT2 (projected, metres that are ground metres)
  double origin_x = 0;   // top-left corner of the grid in the grid CRS
  double origin_y = 0;
  double cell_size_m = 40.0;
  int rows = 0;
  int cols = 0;

  long long cell_count() const { return static_cast<long long>(rows) * cols; }
  XY center(int row, int col) const {
    return {origin_x + (col + 0.5) * cell_size_m, origin_y - (row + 0.5) * cell_size_m};
  }
  // Corners: top-left and bottom-right of the cell.
  XY top_left(int row, int col) const {
    return {origin_x + col * cell_size_m, origin_y - row * cell_size_m};
  }
  std::array<double, 6> geotransform() const {
    return {origin_x, cell_size_m, 0.0, origin_y, 0.0, -cell_size_m};
  }
  // The cell containing grid-CRS point (x, y), if it is inside the grid.
  std::optional<std::array<int, 2>> cell_at(double x, double y) const;
};

}  // namespace heatcover::geo
