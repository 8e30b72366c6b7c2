#include "geo/GridPlacement.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "core/Error.hpp"
#include "geo/Gdal.hpp"

namespace heatcover::geo {

GridReference read_grid_reference(const std::string& path) {
  DatasetPtr ds = open_raster(path);
  auto not_grid = [&](const std::string& why) {
    fail(ExitCode::Data, path, "--grid-from: not a cell grid: " + why);
  };
  double gt[6];
  if (ds->GetGeoTransform(gt) != CE_None) not_grid("no geotransform");
  if (gt[2] != 0 || gt[4] != 0) not_grid("rotated geotransform");
  if (!(gt[5] < 0)) not_grid("south-up geotransform");
  if (!(gt[1] > 0) || std::fabs(gt[1] + gt[5]) > 1e-9 * gt[1]) {
    char buf[120];
    std::snprintf(buf, sizeof buf, "pixels are not square (%g x %g); one pixel must be one cell", gt[1], -gt[5]);
    not_grid(buf);
  }
  const OGRSpatialReference* srs = ds->GetSpatialRef();
  if (!srs || srs->IsEmpty()) not_grid("no CRS");
  if (!srs->IsProjected() || std::fabs(srs->GetLinearUnits() - 1.0) > 1e-9)
    not_grid("its CRS is not projected in metres");
  if (gt[1] > 10000) not_grid("its pixels are larger than 10 km");
  GridReference r;
  char* wkt = nullptr;
  const char* opts[] = {"FORMAT=WKT2_2019", nullptr};
  srs->exportToWkt(&wkt, opts);
  r.crs_wkt = wkt ? wkt : "";
  CPLFree(wkt);
  r.origin_x = gt[0];
  r.origin_y = gt[3];
  r.cell_size_m = gt[1];
  return r;
}

namespace {

// Index of the cell whose centre is the first at or after position v (in cells):
// ceil(v - 0.5), with a hair of tolerance for coordinates typed as lattice lines.
long long first_centre_at_or_after(double v) {
  return static_cast<long long>(std::ceil(v - 0.5 - 1e-9 * std::max(1.0, std::fabs(v))));
}

std::string rows_cols(const CellGrid& g) {
  return "the grid has " + std::to_string(g.cols) + " columns x " + std::to_string(g.rows) + " rows";
}

}  // namespace

GridWindow window_of(const CellGrid& full, const GridPlacement& p, const std::string& path) {
  GridWindow w{0, 0, full.cols, full.rows};
  if (!p.has_window()) return w;
  long long c0 = 0, r0 = 0, c1 = 0, r1 = 0;  // half-open cell ranges in the full grid
  std::string what;
  if (p.srcwin) {
    const auto& s = *p.srcwin;
    if (s[2] <= 0 || s[3] <= 0)
      fail(ExitCode::Usage, "", "--srcwin XOFF YOFF XSIZE YSIZE: the sizes must be positive, got " +
                                           std::to_string(s[2]) + " x " + std::to_string(s[3]));
    c0 = s[0];
    r0 = s[1];
    c1 = s[0] + s[2];
    r1 = s[1] + s[3];
    what = "--srcwin " + std::to_string(s[0]) + " " + std::to_string(s[1]) + " " + std::to_string(s[2]) + " " +
           std::to_string(s[3]);
  } else {
    const auto& q = *p.projwin;
    if (!(q[0] < q[2])) fail(ExitCode::Usage, "", "--projwin ULX ULY LRX LRY: ULX must be less than LRX");
    if (!(q[1] > q[3])) fail(ExitCode::Usage, "", "--projwin ULX ULY LRX LRY: ULY must be greater than LRY");
    const double s = full.cell_size_m;
    c0 = first_centre_at_or_after((q[0] - full.origin_x) / s);
    c1 = first_centre_at_or_after((q[2] - full.origin_x) / s);
    r0 = first_centre_at_or_after((full.origin_y - q[1]) / s);
    r1 = first_centre_at_or_after((full.origin_y - q[3]) / s);
    char buf[200];
    std::snprintf(buf, sizeof buf, "--projwin %.10g %.10g %.10g %.10g", q[0], q[1], q[2], q[3]);
    what = buf;
    if (c1 <= c0 || r1 <= r0)
      fail(ExitCode::Usage, path, what + " contains no cell centre (cells are " + std::to_string(s) + " m)");
  }
  // Clipped to the full grid.
  const long long cc0 = std::max(0LL, c0), rr0 = std::max(0LL, r0);
  const long long cc1 = std::min<long long>(full.cols, c1), rr1 = std::min<long long>(full.rows, r1);
  if (cc1 <= cc0 || rr1 <= rr0) fail(ExitCode::Usage, path, what + " is outside the grid (" + rows_cols(full) + ")");
  w.col_off = int(cc0);
  w.row_off = int(rr0);
  w.cols = int(cc1 - cc0);
  w.rows = int(rr1 - rr0);
  return w;
}

CellGrid sub_grid(const CellGrid& full, const GridWindow& w) {
  CellGrid g = full;
  g.origin_x = full.origin_x + w.col_off * full.cell_size_m;
  g.origin_y = full.origin_y - w.row_off * full.cell_size_m;
  g.cols = w.cols;
  g.rows = w.rows;
  return g;
}

GridWindow grow_window(const CellGrid& full, const GridWindow& w, int halo) {
  GridWindow g;
  g.col_off = std::max(0, w.col_off - halo);
  g.row_off = std::max(0, w.row_off - halo);
  g.cols = std::min(full.cols, w.col_off + w.cols + halo) - g.col_off;
  g.rows = std::min(full.rows, w.row_off + w.rows + halo) - g.row_off;
  return g;
}

}  // namespace heatcover::geo
