#include "classify/CellsInput.hpp"

#include <algorithm>
#include <cmath>
#include <memory>
#include <vector>

#include "core/Error.hpp"
#include "core/ErrorContext.hpp"
#include "geo/Gdal.hpp"

namespace heatcover::classify {
namespace {
double median(std::vector<double> v) {
  std::nth_element(v.begin(), v.begin() + v.size() / 2, v.end());
  return v[v.size() / 2];
}
}  // namespace

geo::CellGrid read_cell_grid(const std::string& path, const geo::CellGrid& image_grid) {
  const DefaultStage stage("classify");
  const std::string& fallback_crs_wkt = image_grid.crs_wkt;
  geo::DatasetPtr ds = geo::open_vector(path);
  if (ds->GetLayerCount() < 1) fail(ExitCode::Data, path, "no layer in the cell grid file");
  OGRLayer* layer = ds->GetLayer(0);
  const int row_field = layer->GetLayerDefn()->GetFieldIndex("row");
  const int col_field = layer->GetLayerDefn()->GetFieldIndex("col");
  if (row_field < 0 || col_field < 0)
    fail(ExitCode::Data, path, "not a heatcover cell grid (no 'row' and 'col' fields); make one with heatcover tile");

  OGRSpatialReference grid_srs;
  const OGRSpatialReference* layer_srs = layer->GetSpatialRef();
  const bool projected = layer_srs && layer_srs->IsProjected() && std::fabs(layer_srs->GetLinearUnits() - 1.0) < 1e-9;
  if (projected) {
    grid_srs = *layer_srs;
  } else if (grid_srs.importFromWkt(fallback_crs_wkt.c_str()) != OGRERR_NONE) {
    fail(ExitCode::Crs, path, "cannot tell the grid CRS of the cells");
  }
  grid_srs.SetAxisMappingStrategy(OAMS_TRADITIONAL_GIS_ORDER);
  geo::TransformPtr to_grid;
  if (!projected) {
    OGRSpatialReference src = layer_srs ? *layer_srs : geo::wgs84();
    src.SetAxisMappingStrategy(OAMS_TRADITIONAL_GIS_ORDER);
    to_grid = geo::make_transform(src, grid_srs);
  }

  std::vector<double> sizes, ox, oy;
  int max_row = -1, max_col = -1;
  layer->ResetReading();
  for (geo::FeaturePtr f(layer->GetNextFeature()); f; f.reset(layer->GetNextFeature())) {
    const int r = f->GetFieldAsInteger(row_field), c = f->GetFieldAsInteger(col_field);
    if (r < 0 || c < 0) fail(ExitCode::Data, path, "negative row or col in the cell grid");
    max_row = std::max(max_row, r);
    max_col = std::max(max_col, c);
    const OGRGeometry* g = f->GetGeometryRef();
    if (!g || g->IsEmpty()) continue;
    std::unique_ptr<OGRGeometry> copy(g->clone());
    if (to_grid && copy->transform(to_grid.get()) != OGRERR_NONE)
      fail(ExitCode::Crs, path, "cannot transform the cells to the grid CRS");
    // Corners transform exactly; edges written in WGS84 do not stay axis-aligned, so use
    // the corners' mean (the centre) and the area (side^2), not the envelope.
    const OGRPolygon* poly = wkbFlatten(copy->getGeometryType()) == wkbPolygon ? copy->toPolygon() : nullptr;
    const OGRLinearRing* ring = poly ? poly->getExteriorRing() : nullptr;
    if (!ring || ring->getNumPoints() < 4) continue;
    const int corners = ring->getNumPoints() - 1;
    double cx = 0, cy = 0;
    for (int k = 0; k < corners; ++k) {
      cx += ring->getX(k);
      cy += ring->getY(k);
    }
    cx /= corners;
    cy /= corners;
    const double s = std::sqrt(poly->get_Area());
    sizes.push_back(s);
    ox.push_back(cx - (c + 0.5) * s);
    oy.push_back(cy + (r + 0.5) * s);
  }
  if (sizes.empty()) fail(ExitCode::Data, path, "the cell grid has no cells");
  geo::CellGrid g;
  g.cell_size_m = median(sizes);
  // Cells written in WGS84 come back with sub-millimetre noise; round to 1 mm.
  g.cell_size_m = std::round(g.cell_size_m * 1000.0) / 1000.0;
  g.origin_x = std::round(median(ox) * 1000.0) / 1000.0;
  g.origin_y = std::round(median(oy) * 1000.0) / 1000.0;
  g.rows = max_row + 1;
  g.cols = max_col + 1;
  if (!(g.cell_size_m > 0)) fail(ExitCode::Data, path, "cells have no size");
  for (double s : sizes)
    if (std::fabs(s - g.cell_size_m) > 0.01 * g.cell_size_m)
      fail(ExitCode::Data, path, "cells are not squares of one size");
  if (!projected) {
    if (std::fabs(g.origin_x - image_grid.origin_x) < 0.5 && std::fabs(g.origin_y - image_grid.origin_y) < 0.5 &&
        std::fabs(g.cell_size_m - image_grid.cell_size_m) < 1e-3) {
      g.origin_x = image_grid.origin_x;
      g.origin_y = image_grid.origin_y;
      g.cell_size_m = image_grid.cell_size_m;
    }
    g.crs_wkt = image_grid.crs_wkt;
    return g;
  }
  char* wkt = nullptr;
  const char* opts[] = {"FORMAT=WKT2_2019", nullptr};
  grid_srs.exportToWkt(&wkt, opts);
  g.crs_wkt = wkt ? wkt : "";
  CPLFree(wkt);
  return g;
}

}  // namespace heatcover::classify
