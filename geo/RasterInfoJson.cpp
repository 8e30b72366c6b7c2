#include "geo/RasterInfoJson.hpp"

#include <cpl_json.h>

namespace heatcover::geo {
namespace {

// Colour band index (alpha excluded) -> GDAL band number.
int gdal_band(int colour_index, int alpha_index) {
  if (colour_index < 0) return 0;
  return colour_index + 1 + (alpha_index >= 0 && alpha_index <= colour_index ? 1 : 0);
}

void add_band(CPLJSONObject& o, const char* name, int gdal_band_number) {
  if (gdal_band_number > 0)
    o.Add(name, gdal_band_number);
  else
    o.AddNull(name);
}

}  // namespace

std::string raster_info_json(const RasterInfo& info) {
  CPLJSONObject root;
  root.Add("file", info.path);
  CPLJSONObject size;
  size.Add("width", info.width);
  size.Add("height", info.height);
  root.Add("size", size);
  root.Add("band_count", info.band_count);
  root.Add("data_type", info.data_type);

  const BandRoles& r = info.roles;
  const int a = r.alpha;
  const int red = gdal_band(r.red, a), green = gdal_band(r.green, a), blue = gdal_band(r.blue, a),
            nir = gdal_band(r.nir, a), gray = gdal_band(r.gray, a), alpha = a >= 0 ? a + 1 : 0;
  CPLJSONArray bands;
  for (int b = 1; b <= info.band_count; ++b) {
    CPLJSONObject band;
    band.Add("band", b);
    band.Add("color_interpretation",
             b - 1 < static_cast<int>(info.band_descriptions.size()) ? info.band_descriptions[b - 1] : "");
    const char* role = b == red     ? "red"
                       : b == green ? "green"
                       : b == blue  ? "blue"
                       : b == nir   ? "nir"
                       : b == gray  ? "gray"
                       : b == alpha ? "alpha"
                                    : "unused";
    band.Add("role", role);
    bands.Add(band);
  }
  root.Add("bands", bands);
  CPLJSONObject roles;
  add_band(roles, "red", red);
  add_band(roles, "green", green);
  add_band(roles, "blue", blue);
  add_band(roles, "nir", nir);
  add_band(roles, "gray", gray);
  add_band(roles, "alpha", alpha);
  roles.Add("reason", info.band_roles_reason);
  root.Add("band_roles", roles);
  if (info.has_nodata)
    root.Add("nodata", info.nodata);
  else
    root.AddNull("nodata");
  root.Add("validity", info.mask_kind);

  CPLJSONObject crs;
  crs.Add("name", info.crs_name);
  crs.Add("projected_in_ground_metres", info.crs_is_metric);
  crs.Add("scale_error", info.scale_error);
  crs.Add("wkt", info.crs_wkt);
  root.Add("crs", crs);
  CPLJSONObject px;
  px.Add("x", info.pixel_size_x_m);
  px.Add("y", info.pixel_size_y_m);
  root.Add("pixel_size_m", px);
  CPLJSONObject centre;
  centre.Add("lon", info.center_lon);
  centre.Add("lat", info.center_lat);
  root.Add("center", centre);

  CPLJSONObject grid;
  CPLJSONObject gcrs;
  gcrs.Add("name", info.grid_crs_name);
  gcrs.Add("id", info.grid_crs_id);
  gcrs.Add("reason", info.grid_crs_reason);
  grid.Add("crs", gcrs);
  grid.Add("cell_size_m", info.grid.cell_size_m);
  grid.Add("origin_x", info.grid.origin_x);
  grid.Add("origin_y", info.grid.origin_y);
  grid.Add("rows", info.grid.rows);
  grid.Add("cols", info.grid.cols);
  grid.Add("cells", static_cast<GInt64>(info.grid.cell_count()));
  grid.Add("pixels_per_cell", info.pixels_per_cell);
  grid.Add("reprojected", info.warped);
  // The window of the full grid this run processes (all of it without --srcwin/--projwin).
  CPLJSONObject full;
  full.Add("origin_x", info.full_grid.origin_x);
  full.Add("origin_y", info.full_grid.origin_y);
  full.Add("rows", info.full_grid.rows);
  full.Add("cols", info.full_grid.cols);
  grid.Add("full", full);
  CPLJSONObject window;
  window.Add("col_off", info.window.col_off);
  window.Add("row_off", info.window.row_off);
  window.Add("cols", info.window.cols);
  window.Add("rows", info.window.rows);
  grid.Add("window", window);
  // The resolution read (geo/Overview.hpp): -1 = full resolution.
  CPLJSONObject ovr;
  ovr.Add("level", info.overview_level);
  ovr.Add("count", info.overview_count);
  ovr.Add("pixel_size", info.read_pixel_size);
  grid.Add("overview", ovr);
  root.Add("grid", grid);
  return root.Format(CPLJSONObject::PrettyFormat::Pretty);
}

}  // namespace heatcover::geo
