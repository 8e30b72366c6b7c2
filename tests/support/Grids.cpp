#include "support/Grids.hpp"

#include <cpl_conv.h>

#include <stdexcept>

namespace heatcover::test {

OGRSpatialReference utm18n() {
  OGRSpatialReference s;
  if (s.importFromEPSG(32618) != OGRERR_NONE) throw std::runtime_error("EPSG:32618 unknown to PROJ");
  s.SetAxisMappingStrategy(OAMS_TRADITIONAL_GIS_ORDER);
  return s;
}

std::string utm18n_wkt(bool wkt2) {
  char* wkt = nullptr;
  const char* opts[] = {"FORMAT=WKT2", nullptr};
  utm18n().exportToWkt(&wkt, wkt2 ? opts : nullptr);
  std::string out = wkt ? wkt : "";
  CPLFree(wkt);
  return out;
}

geo::CellGrid utm_grid(int rows, int cols, double origin_x, double origin_y, double cell_size_m, bool wkt2) {
  geo::CellGrid g;
  g.crs_wkt = utm18n_wkt(wkt2);
  g.origin_x = origin_x;
  g.origin_y = origin_y;
  g.cell_size_m = cell_size_m;
  g.rows = rows;
  g.cols = cols;
  return g;
}

geo::HeatRaster heat_on_grid(const geo::CellGrid& grid, std::vector<float> heat) {
  if (heat.size() != size_t(grid.cell_count())) throw std::invalid_argument("heat_on_grid: one value per cell");
  geo::HeatRaster h;
  h.grid = grid;
  h.heat = std::move(heat);
  return h;
}

}  // namespace heatcover::test
