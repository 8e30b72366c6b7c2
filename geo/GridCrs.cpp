#include "geo/GridCrs.hpp"

#include <geodesic.h>

#include <cmath>
#include <cstdio>
#include <mutex>
#include <set>
#include <vector>

#include "core/Error.hpp"
#include "core/ErrorContext.hpp"
#include "core/Log.hpp"
#include "geo/Gdal.hpp"

namespace heatcover::geo {

OGRSpatialReference grid_srs(const CellGrid& grid, const std::string& path) {
  OGRSpatialReference s;
  if (s.importFromWkt(grid.crs_wkt.c_str()) != OGRERR_NONE) fail(ExitCode::Crs, path, "grid CRS is not valid WKT");
  s.SetAxisMappingStrategy(OAMS_TRADITIONAL_GIS_ORDER);
  return s;
}
namespace {

const geod_geodesic& wgs84_geodesic() {
  static const geod_geodesic g = [] {
    geod_geodesic out;
    geod_init(&out, 6378137.0, 1 / 298.257223563);
    return out;
  }();
  return g;
}

std::string format_percent(double fraction) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.2f%%", fraction * 100);
  return buf;
}

// -t_srs is obeyed, but a grid CRS whose scale error at the image centre is 1% or more
// (Web Mercator away from the equator) makes cells that are not cell_size_m ground metres:
// say so on stderr, once per CRS and stage (the grid is described several times per run).
void warn_on_scale_error(const OGRSpatialReference& grid_srs, const std::string& target_srs,
                         double center_lon, double center_lat) {
  OGRSpatialReference srs = grid_srs;
  srs.SetAxisMappingStrategy(OAMS_TRADITIONAL_GIS_ORDER);
  double error = 0;
  try {
    TransformPtr from_ll = make_transform(wgs84(), srs);
    double x = center_lon, y = center_lat;
    if (!from_ll->Transform(1, &x, &y)) return;
    error = scale_error_at(srs, x, y);
  } catch (const Error&) {
    return;  // not measurable there: no warning rather than a new refusal
  }
  if (!(error >= 0.01)) return;
  static std::mutex mutex;
  static std::set<std::string> warned;
  {
    std::lock_guard<std::mutex> lock(mutex);
    if (!warned.insert(current_stage() + "\n" + target_srs).second) return;
  }
  log_warning("-t_srs " + target_srs + " has a scale error of " + format_percent(error) +
                         " at the image centre: cells of the grid are not true ground squares of the cell size "
                         "(Web Mercator away from the equator); leave -t_srs out to grid in the UTM zone");
}

}  // namespace

double geodesic_distance_m(double lon1, double lat1, double lon2, double lat2) {
  double s12 = 0;
  geod_inverse(&wgs84_geodesic(), lat1, lon1, lat2, lon2, &s12, nullptr, nullptr);
  return s12;
}

double geodesic_area_m2(const double* lons, const double* lats, int n) {
  // geod_polygonarea takes an open ring; drop a closing vertex if present.
  if (n > 1 && lons[0] == lons[n - 1] && lats[0] == lats[n - 1]) --n;
  std::vector<double> la(lats, lats + n), lo(lons, lons + n);
  double area = 0, perimeter = 0;
  geod_polygonarea(&wgs84_geodesic(), la.data(), lo.data(), n, &area, &perimeter);
  return std::fabs(area);
}

bool is_projected_in_metres(const OGRSpatialReference& srs) {
  if (!srs.IsProjected()) return false;
  return std::fabs(srs.GetLinearUnits() - 1.0) < 1e-9;
}

double scale_error_at(const OGRSpatialReference& srs, double x, double y) {
  const OGRSpatialReference ll = wgs84();
  TransformPtr to_ll = make_transform(srs, ll);
  const double half = 500.0;
  double xs[4] = {x - half, x + half, x, x};
  double ys[4] = {y, y, y - half, y + half};
  int ok[4] = {0, 0, 0, 0};
  if (!to_ll->Transform(4, xs, ys, nullptr, ok) || !ok[0] || !ok[1] || !ok[2] || !ok[3])
    fail(ExitCode::Crs, "", "cannot transform the image centre to WGS84 to measure the scale error");
  const double dx = geodesic_distance_m(xs[0], ys[0], xs[1], ys[1]);
  const double dy = geodesic_distance_m(xs[2], ys[2], xs[3], ys[3]);
  if (!(dx > 0) || !(dy > 0))
    fail(ExitCode::Crs, "", "degenerate scale at the image centre");
  return std::max(std::fabs(2 * half / dx - 1), std::fabs(2 * half / dy - 1));
}

int utm_epsg_for(double lon, double lat) {
  // Standard 6-degree zones (the Norway/Svalbard exceptions are not applied: the grid
  // only needs a conformal metric CRS whose scale error is small at the image).
  double l = std::fmod(lon + 180.0, 360.0);
  if (l < 0) l += 360.0;
  int zone = static_cast<int>(std::floor(l / 6.0)) + 1;
  if (zone > 60) zone = 60;
  return (lat >= 0 ? 32600 : 32700) + zone;
}

OGRSpatialReference utm_zone_for(double lon, double lat) {
  OGRSpatialReference s;
  s.importFromEPSG(utm_epsg_for(lon, lat));
  s.SetAxisMappingStrategy(OAMS_TRADITIONAL_GIS_ORDER);
  return s;
}

std::string srs_label(const OGRSpatialReference& srs) {
  const char* auth = srs.GetAuthorityName(nullptr);
  const char* code = srs.GetAuthorityCode(nullptr);
  if (auth && code) return std::string(auth) + ":" + code;
  const char* name = srs.GetName();
  return name ? name : "unnamed CRS";
}

GridCrsChoice choose_grid_crs(const OGRSpatialReference& image_srs, double cx, double cy,
                              double center_lon, double center_lat, const std::string& target_srs,
                              const std::string& path) {
  GridCrsChoice c;
  c.image_crs_is_metric = false;
  if (is_projected_in_metres(image_srs)) {
    c.image_scale_error = scale_error_at(image_srs, cx, cy);
    c.image_crs_is_metric = c.image_scale_error < 0.01;
  }
  const std::string image_label = srs_label(image_srs);
  if (!target_srs.empty()) {
    c.srs = srs_from_user(target_srs);
    if (!is_projected_in_metres(c.srs))
      fail(ExitCode::Crs, path, "-t_srs '" + target_srs + "' is not a projected CRS in metres");
    c.is_image_crs = c.srs.IsSame(&image_srs) != 0;
    c.reason = "-t_srs " + target_srs;
    warn_on_scale_error(c.srs, target_srs, center_lon, center_lat);
  } else if (c.image_crs_is_metric) {
    c.srs = image_srs;
    c.srs.SetAxisMappingStrategy(OAMS_TRADITIONAL_GIS_ORDER);
    c.is_image_crs = true;
    c.reason = "image CRS " + image_label + " is projected in metres with a scale error of " +
               format_percent(c.image_scale_error) + " (< 1%) at the image centre";
  } else {
    if (!(std::fabs(center_lat) <= 84.0))
      fail(ExitCode::Crs, path,
           "image centre latitude outside [-84, 84]: no UTM zone there; give a polar grid CRS with -t_srs");
    c.srs = utm_zone_for(center_lon, center_lat);
    c.is_image_crs = c.srs.IsSame(&image_srs) != 0;
    if (!image_srs.IsProjected())
      c.reason = "image CRS " + image_label + " is not projected: UTM zone of the image centre";
    else if (!is_projected_in_metres(image_srs))
      c.reason = "image CRS " + image_label + " is not in metres: UTM zone of the image centre";
    else
      c.reason = "image CRS " + image_label + " has a scale error of " +
                 format_percent(c.image_scale_error) +
                 " (>= 1%) at the image centre: UTM zone of the image centre";
  }
  const char* name = c.srs.GetName();
  c.name = name ? name : srs_label(c.srs);
  return c;
}


}  // namespace heatcover::geo
