#include "geo/GridCrs.hpp"

#include <gtest/gtest.h>

#include <cmath>

#include "core/Error.hpp"
#include "geo/Gdal.hpp"

using namespace heatcover;
using namespace heatcover::geo;

namespace {
OGRSpatialReference epsg(int code) {
  init_gdal();
  OGRSpatialReference s;
  s.importFromEPSG(code);
  s.SetAxisMappingStrategy(OAMS_TRADITIONAL_GIS_ORDER);
  return s;
}
const double kPi = std::acos(-1.0);
}  // namespace

TEST(GridCrs, UtmZoneOfPoint) {
  EXPECT_EQ(utm_epsg_for(-72.2, 18.5), 32618);   // Haiti
  EXPECT_EQ(utm_epsg_for(20.5, -34.0), 32734);   // Swellendam
  EXPECT_EQ(utm_epsg_for(120.98, 14.6), 32651);  // Manila
  EXPECT_EQ(utm_epsg_for(-180.0, 10.0), 32601);
  EXPECT_EQ(utm_epsg_for(179.99, -1.0), 32760);
  EXPECT_EQ(utm_epsg_for(0.0, 0.0), 32631);
}

TEST(GridCrs, GeodesicDistanceAndArea) {
  // One degree of latitude at the equator on WGS84: 110574.4 m.
  EXPECT_NEAR(geodesic_distance_m(0, 0, 0, 1), 110574.4, 0.5);
  // A 0.001 deg square at the equator: 111.3195 m x 110.574 m.
  const double lons[] = {0, 0.001, 0.001, 0, 0};
  const double lats[] = {0, 0, 0.001, 0.001, 0};
  EXPECT_NEAR(geodesic_area_m2(lons, lats, 5), 111.3195 * 110.5744, 1.0);
}

TEST(GridCrs, WorldMercatorScaleErrorIsSecantOfLatitude) {
  const OGRSpatialReference merc = epsg(3395);
  // Mercator on the ellipsoid: k = sqrt(1 - e^2 sin^2(lat)) / cos(lat).
  const double e2 = 0.00669437999014;
  for (double lat : {0.0, 14.6, 45.0, 60.0}) {
    OGRSpatialReference ll = wgs84();
    TransformPtr t = make_transform(ll, merc);
    double x = 121.0, y = lat;
    ASSERT_TRUE(t->Transform(1, &x, &y));
    const double phi = lat * kPi / 180;
    const double k = std::sqrt(1 - e2 * std::sin(phi) * std::sin(phi)) / std::cos(phi);
    EXPECT_NEAR(scale_error_at(merc, x, y), k - 1, 1e-4) << lat;
  }
}

TEST(GridCrs, UtmCentralMeridianScaleErrorIsK0) {
  // UTM zone 33N, on the central meridian (x = 500000): map/ground = 0.9996.
  EXPECT_NEAR(scale_error_at(epsg(32633), 500000, 5000000), 0.0004, 2e-5);
}

TEST(GridCrs, RuleKeepsMetricImageCrs) {
  const OGRSpatialReference utm = epsg(32618);
  GridCrsChoice c = choose_grid_crs(utm, 793000, 2050000, -72.2, 18.5, "", "a.tif");
  EXPECT_TRUE(c.is_image_crs);
  EXPECT_TRUE(c.image_crs_is_metric);
  EXPECT_EQ(srs_label(c.srs), "EPSG:32618");
  EXPECT_NE(c.reason.find("< 1%"), std::string::npos);
}

TEST(GridCrs, RuleDegreesGoToUtm) {
  const OGRSpatialReference ll = epsg(4326);
  GridCrsChoice c = choose_grid_crs(ll, 20.5, -34.0, 20.5, -34.0, "", "a.tif");
  EXPECT_FALSE(c.is_image_crs);
  EXPECT_FALSE(c.image_crs_is_metric);
  EXPECT_EQ(srs_label(c.srs), "EPSG:32734");
  EXPECT_NE(c.reason.find("not projected"), std::string::npos);
}

TEST(GridCrs, RuleWorldMercatorFarFromEquatorGoesToUtm) {
  const OGRSpatialReference merc = epsg(3395);
  OGRSpatialReference ll = wgs84();
  TransformPtr t = make_transform(ll, merc);
  double x = 120.98, y = 14.6;
  ASSERT_TRUE(t->Transform(1, &x, &y));
  GridCrsChoice c = choose_grid_crs(merc, x, y, 120.98, 14.6, "", "a.tif");
  EXPECT_FALSE(c.image_crs_is_metric);
  EXPECT_GT(c.image_scale_error, 0.03);
  EXPECT_EQ(srs_label(c.srs), "EPSG:32651");
  EXPECT_NE(c.reason.find(">= 1%"), std::string::npos);
}

TEST(GridCrs, RuleWorldMercatorAtEquatorIsMetric) {
  const OGRSpatialReference merc = epsg(3395);
  GridCrsChoice c = choose_grid_crs(merc, 1000, 20000, 0.01, 0.2, "", "a.tif");
  EXPECT_TRUE(c.image_crs_is_metric);
  EXPECT_TRUE(c.is_image_crs);
}

TEST(GridCrs, TargetSrsOverridesAndMustBeMetric) {
  const OGRSpatialReference utm = epsg(32618);
  GridCrsChoice c = choose_grid_crs(utm, 793000, 2050000, -72.2, 18.5, "EPSG:32619", "a.tif");
  EXPECT_EQ(srs_label(c.srs), "EPSG:32619");
  EXPECT_FALSE(c.is_image_crs);
  try {
    choose_grid_crs(utm, 793000, 2050000, -72.2, 18.5, "EPSG:4326", "a.tif");
    FAIL() << "degrees accepted as grid CRS";
  } catch (const Error& e) {
    EXPECT_EQ(e.code(), ExitCode::Crs);
    EXPECT_NE(std::string(e.what()).find("not a projected CRS in metres"), std::string::npos);
  }
  EXPECT_THROW(choose_grid_crs(utm, 793000, 2050000, -72.2, 18.5, "EPSG:nonsense", "a.tif"), Error);
}

TEST(GridCrs, PolarImagesNeedTargetSrs) {
  const OGRSpatialReference ll = epsg(4326);
  EXPECT_THROW(choose_grid_crs(ll, 10, 86, 10, 86, "", "a.tif"), Error);
  // A polar stereographic grid given with -t_srs is accepted.
  GridCrsChoice c = choose_grid_crs(ll, 10, 86, 10, 86, "EPSG:3413", "a.tif");
  EXPECT_EQ(srs_label(c.srs), "EPSG:3413");
}
