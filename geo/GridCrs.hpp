#pragma once
// The choice of the grid CRS: the metric CRS in which cells are squares of cell_size_m
// ground metres. Scale errors are measured with PROJ (through OGR) and the geodesic on
// the WGS84 ellipsoid (PROJ's geodesic API), never with hand-written projection maths.
#include <string>

#include <ogr_spatialref.h>

#include "geo/CellGrid.hpp"

namespace heatcover::geo {

// The CRS of a cell grid (its WKT), GIS axis order (x = easting); Error(Crs, path)
// "grid CRS is not valid WKT" when it does not parse.
OGRSpatialReference grid_srs(const CellGrid& grid, const std::string& path);

// |map metres / ground metres - 1| at (x, y) of srs (a projected CRS in metres), measured
// along both axes over a 1 km baseline centred on the point; the larger of the two.
double scale_error_at(const OGRSpatialReference& srs, double x, double y);

// True when srs is projected with metre units (any scale error).
bool is_projected_in_metres(const OGRSpatialReference& srs);

// The UTM zone (WGS 84, EPSG:326xx north / 327xx south) of a WGS84 point.
OGRSpatialReference utm_zone_for(double lon, double lat);
int utm_epsg_for(double lon, double lat);

// Geodesic distance in metres between two WGS84 points (PROJ geod_inverse).
double geodesic_distance_m(double lon1, double lat1, double lon2, double lat2);
// Geodesic area in m^2 of a WGS84 ring (lon/lat pairs, open or closed), PROJ geod_polygonarea.
double geodesic_area_m2(const double* lons, const double* lats, int n);

struct GridCrsChoice {
  OGRSpatialReference srs;
  std::string name;
  std::string reason;
  bool is_image_crs = false;
  bool image_crs_is_metric = false;
  double image_scale_error = 0;  // of the image CRS at the centre (0 when not projected)
};

// Applies the rule of the README ("Cell grid (tile)"): target_srs when given; else the
// image CRS when projected in metres with a scale error < 1% at the image centre; else
// the UTM zone of the centre. (cx, cy) is the image centre in the image CRS.
GridCrsChoice choose_grid_crs(const OGRSpatialReference& image_srs, double cx, double cy,
                              double center_lon, double center_lat, const std::string& target_srs,
                              const std::string& path);

// "EPSG:32618" style identifier when the SRS has an authority code, else its name.
std::string srs_label(const OGRSpatialReference& srs);

}  // namespace heatcover::geo
