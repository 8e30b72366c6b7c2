// describe_raster: validates an image and decides the cell grid (grid CRS, origin, size).
#include "geo/Raster.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>

#include "core/Error.hpp"
#include "core/ErrorContext.hpp"
#include "geo/BandLayout.hpp"
#include "geo/Gdal.hpp"
#include "geo/Georef.hpp"
#include "geo/GridCrs.hpp"
#include "geo/GridPlacement.hpp"
#include "geo/Overview.hpp"
#include "geo/PixelSampling.hpp"

namespace heatcover::geo {
namespace {

// ceil() that does not add a cell for a floating-point hair (2560 / 40 = 64, not 65).
int cells_covering(double length, double cell, const std::string& path) {
  const double n = length / cell;
  const double c = std::ceil(n - 1e-9 * std::max(1.0, n));
  if (!(c >= 1) || c > 1e7) fail(ExitCode::Data, path, "cell grid would have " +
                                                                  std::to_string(c) + " cells on a side");
  return static_cast<int>(c);
}

std::string wkt2(const OGRSpatialReference& srs) {
  char* wkt = nullptr;
  const char* opts[] = {"FORMAT=WKT2_2019", nullptr};
  srs.exportToWkt(&wkt, opts);
  std::string out = wkt ? wkt : "";
  CPLFree(wkt);
  return out;
}

}  // namespace

RasterInfo describe_raster(const std::string& path, const GridOptions& options) {
  return describe_raster(path, options, PixelReadOptions{});
}

RasterInfo describe_raster(const std::string& path, const GridOptions& grid_options,
                           const PixelReadOptions& read) {
  const DefaultStage stage("tile");
  validate(grid_options);
  validate(read);
  // The lattice options decide the grid CRS and the cell size (README "Sharded runs").
  GridOptions options = grid_options;
  const GridPlacement& placement = grid_options.placement;
  std::optional<GridReference> reference;
  if (!placement.grid_from.empty()) {
    reference = read_grid_reference(placement.grid_from);
    options.target_srs = reference->crs_wkt;
    options.cell_size_m = reference->cell_size_m;
  } else if (!placement.grid_crs.empty()) {
    options.target_srs = placement.grid_crs;
  }
  if (!(options.cell_size_m > 0) || !std::isfinite(options.cell_size_m))
    fail(ExitCode::Usage, "", "--cell-size must be a positive length, got " +
                                         std::to_string(options.cell_size_m));
  const OpenedImage image = open_image(path, read.src_nodata);
  GDALDataset* ds = image.get();
  const Georef g = checked_georef(*ds, path);
  RasterInfo info;
  info.path = path;
  info.width = ds->GetRasterXSize();
  info.height = ds->GetRasterYSize();
  info.band_count = ds->GetRasterCount();
  info.data_type = GDALGetDataTypeName(ds->GetRasterBand(1)->GetRasterDataType());
  for (int b = 1; b <= info.band_count; ++b)
    info.band_descriptions.push_back(
        GDALGetColorInterpretationName(ds->GetRasterBand(b)->GetColorInterpretation()));
  const BandLayout layout = band_layout(*ds);
  info.roles = layout.roles;
  info.band_roles_reason = layout.roles_reason;
  info.mask_kind = layout.mask_kind;
  int has_nodata = 0;
  const double nodata =
      ds->GetRasterBand(layout.colour_bands.empty() ? 1 : layout.colour_bands[0])->GetNoDataValue(&has_nodata);
  info.has_nodata = has_nodata != 0;
  info.nodata = info.has_nodata ? nodata : 0;
  info.crs_name = g.srs.GetName() ? g.srs.GetName() : srs_label(g.srs);
  info.crs_wkt = wkt2(g.srs);

  // Centre of the image and its ground pixel size (geodesic, WGS84).
  const auto& gt = g.gt;
  const double cx = gt[0] + gt[1] * info.width / 2.0;
  const double cy = gt[3] + gt[5] * info.height / 2.0;
  const OGRSpatialReference ll = wgs84();
  TransformPtr to_ll = make_transform(g.srs, ll);
  double xs[5] = {cx, cx - gt[1] / 2, cx + gt[1] / 2, cx, cx};
  double ys[5] = {cy, cy, cy, cy - gt[5] / 2, cy + gt[5] / 2};
  int ok[5] = {0, 0, 0, 0, 0};
  if (!to_ll->Transform(5, xs, ys, nullptr, ok) || !(ok[0] && ok[1] && ok[2] && ok[3] && ok[4]))
    fail(ExitCode::Crs, path, "cannot transform the image centre to WGS84");
  info.center_lon = xs[0];
  info.center_lat = ys[0];
  info.pixel_size_x_m = geodesic_distance_m(xs[1], ys[1], xs[2], ys[2]);
  info.pixel_size_y_m = geodesic_distance_m(xs[3], ys[3], xs[4], ys[4]);
  // Cells much smaller than a pixel carry no information and make grids of millions of
  // cells out of a small image (a unit typo like --cell-size 0.5 instead of 50).
  const double pixel_m = std::min(info.pixel_size_x_m, info.pixel_size_y_m);
  if (options.cell_size_m * 2 < pixel_m) {
    char buf[160];
    std::snprintf(buf, sizeof buf, "--cell-size %g m is smaller than half the ground pixel (%.3g m); use cells of at least one pixel",
                  options.cell_size_m, pixel_m);
    fail(ExitCode::Usage, path, buf);
  }

  // Grid CRS and extent.
  const GridCrsChoice choice =
      choose_grid_crs(g.srs, cx, cy, info.center_lon, info.center_lat, options.target_srs, path);
  info.crs_is_metric = choice.image_crs_is_metric;
  info.scale_error = choice.image_scale_error;
  info.grid_crs_name = choice.name;
  info.grid_crs_id = srs_label(choice.srs);
  info.grid_crs_reason = choice.reason;

  CellGrid grid;
  grid.cell_size_m = options.cell_size_m;
  grid.crs_wkt = wkt2(choice.srs);
  const double x0 = gt[0], x1 = gt[0] + gt[1] * info.width;
  const double y1 = gt[3], y0 = gt[3] + gt[5] * info.height;
  // The footprint's bounding box in the grid CRS.
  double bx0 = x0, by0 = y0, bx1 = x1, by1 = y1;
  if (!choice.is_image_crs) {
    TransformPtr to_grid = make_transform(g.srs, choice.srs);
    // Footprint edges densified (21 points per edge) so curved edges are inside the bbox.
    if (!to_grid->TransformBounds(x0, y0, x1, y1, &bx0, &by0, &bx1, &by1, 21))
      fail(ExitCode::Crs, path, "cannot transform the image footprint to " + info.grid_crs_id +
                                           (last_gdal_error().empty() ? "" : " (" + last_gdal_error() + ")"));
  }
  // The lattice: the image's top-left corner, or a global one (--grid-origin, --grid-crs
  // alone = 0,0, --grid-from); the grid is then the fewest lattice cells covering the box.
  double lx = bx0, ly = by1;
  if (reference) {
    lx = reference->origin_x;
    ly = reference->origin_y;
  } else if (placement.origin) {
    lx = placement.origin->x;
    ly = placement.origin->y;
  } else if (placement.has_lattice()) {
    lx = ly = 0;
  }
  const double s = grid.cell_size_m;
  auto cells_before = [](double v) {
    return std::floor(v + 1e-9 * std::max(1.0, std::fabs(v)));
  };
  const double col0 = placement.has_lattice() ? cells_before((bx0 - lx) / s) : 0;
  const double row0 = placement.has_lattice() ? cells_before((ly - by1) / s) : 0;
  if (std::fabs(col0) > 1e9 || std::fabs(row0) > 1e9)
    fail(ExitCode::Data, path, "the image is more than 1e9 cells from the grid origin");
  grid.origin_x = lx + col0 * s;
  grid.origin_y = ly - row0 * s;
  grid.cols = cells_covering(bx1 - grid.origin_x, s, path);
  grid.rows = cells_covering(grid.origin_y - by0, s, path);
  info.full_grid = grid;
  info.window = window_of(grid, placement, path);
  info.grid = sub_grid(grid, info.window);
  if (info.grid.cell_count() > 200'000'000LL)
    fail(ExitCode::Data, path, "cell grid of " + std::to_string(info.grid.rows) + " x " +
                                          std::to_string(info.grid.cols) + " cells is too large; use a larger --cell-size");

  PixelSampling sampling = plan_sampling(*ds, g.srs, choice.srs, info.grid, path);
  if (read.max_pixels_per_cell > 0) sampling.ppc = std::min(sampling.ppc, read.max_pixels_per_cell);
  info.pixels_per_cell = sampling.ppc;
  info.warped = !sampling.same_crs;
  const OverviewChoice ov = choose_overview(*ds, sampling);
  info.overview_level = ov.level;
  info.overview_count = ov.count;
  info.read_pixel_size = std::fabs(gt[1]) * ov.factor_x;
  return info;
}

}  // namespace heatcover::geo
