// KML, GPX, GeoPackage and the filtered GeoJSON copy: each file passes check-outputs and
// ogrinfo, holds what the issue lists (KML: shared styles, one Folder per UAV, ExtendedData,
// altitudeMode; GPX 1.1 valid, one rte per UAV), and its coordinates match the routes to
// 1e-7 degrees when read back through OGR.
#include <gtest/gtest.h>

#include <filesystem>
#include <map>

#include "support/Exports.hpp"
#include "core/Error.hpp"
#include "core/Version.hpp"
#include "export/Export.hpp"
#include "export/FormatRegistry.hpp"
#include "geo/Gdal.hpp"
#include "support/TestSupport.hpp"

using namespace heatcover;
using namespace heatcover::out;

namespace {

class OgrWritersTest : public ::testing::Test {
 protected:
  void SetUp() override {
    geo::init_gdal();
    heat = test::sample_heat();
    routes = test::sample_routes(heat, 3);
    dir = test::temp_dir("ogr");
    geo::HeatWriteOptions ho;
    geo::write_heat_raster(heat, dir + "/heat.tif", ho);
  }
  void expect_checks_pass(const std::string& path) {
    std::string log;
    EXPECT_EQ(test::check_outputs(path, &log), 0) << log;
    const auto info = test::run_shell("ogrinfo -ro -al -so " + test::shell_quote(path));
    EXPECT_EQ(info.exit_code, 0) << info.err;
  }
  // Every Point feature with uav/seq fields, keyed by (uav, seq).
  std::map<std::pair<int, int>, OGRPoint> read_points(const std::string& path) {
    std::map<std::pair<int, int>, OGRPoint> out;
    geo::DatasetPtr ds(GDALDataset::Open(path.c_str(), GDAL_OF_VECTOR));
    EXPECT_TRUE(ds);
    if (!ds) return out;
    for (auto* layer : ds->GetLayers()) {
      const int iu = layer->GetLayerDefn()->GetFieldIndex("uav");
      const int is = layer->GetLayerDefn()->GetFieldIndex("seq");
      if (iu < 0 || is < 0) continue;
      for (auto& f : *layer) {
        const OGRGeometry* g = f->GetGeometryRef();
        if (!g || wkbFlatten(g->getGeometryType()) != wkbPoint || !f->IsFieldSetAndNotNull(is)) continue;
        out[{f->GetFieldAsInteger(iu), f->GetFieldAsInteger(is)}] = *g->toPoint();
      }
    }
    return out;
  }
  void expect_points_match(const std::map<std::pair<int, int>, OGRPoint>& pts, double z = NAN) {
    size_t n = 0;
    for (const auto& u : routes.uavs)
      for (const auto& p : u.points) {
        auto it = pts.find({u.uav, p.seq});
        ASSERT_NE(it, pts.end()) << "uav " << u.uav << " seq " << p.seq;
        EXPECT_NEAR(it->second.getX(), p.lon, 1e-7);
        EXPECT_NEAR(it->second.getY(), p.lat, 1e-7);
        if (!std::isnan(z)) {
          EXPECT_NEAR(it->second.getZ(), z, 1e-6);
        }
        ++n;
      }
    EXPECT_EQ(pts.size(), n);
  }
  geo::HeatRaster heat;
  RoutesDocument routes;
  std::string dir;
};

TEST_F(OgrWritersTest, KmlHasStylesFoldersExtendedDataAndAltitudeMode) {
  ExportOptions o;
  o.altitude_m = 60;
  o.heat_path = dir + "/heat.tif";
  const std::string path = dir + "/routes.kml";
  export_routes(routes, path, o);
  expect_checks_pass(path);
  const std::string kml = test::read_file(path);
  EXPECT_NE(kml.find("<Style id=\"route_uav1\">"), std::string::npos);
  EXPECT_NE(kml.find("<styleUrl>#route_uav2</styleUrl>"), std::string::npos);
  for (int k = 1; k <= 3; ++k) EXPECT_NE(kml.find("<name>UAV " + std::to_string(k) + "</name>"), std::string::npos);
  EXPECT_NE(kml.find("<Folder"), std::string::npos);
  EXPECT_NE(kml.find("<ExtendedData>"), std::string::npos);
  // Untyped <Data> elements, not a Schema with SimpleData (which GDAL's LIBKML writer
  // handles in time quadratic in the placemarks; see OgrWriters.cpp).
  EXPECT_NE(kml.find("<Data name=\"kind\">\n            <value>transit</value>"), std::string::npos);
  EXPECT_EQ(kml.find("<SimpleData"), std::string::npos);
  EXPECT_EQ(kml.find("<Schema "), std::string::npos);
  EXPECT_NE(kml.find("<altitudeMode>relativeToGround</altitudeMode>"), std::string::npos);
  EXPECT_NE(kml.find("Covered cells"), std::string::npos);
  EXPECT_NE(kml.find("No-fly zones"), std::string::npos);
  EXPECT_NE(kml.find("<atom:author>\n      <atom:name>heatcover " + version_string() + "</atom:name>"), std::string::npos)
      << kml.substr(0, 600);
  expect_points_match(read_points(path), 60);
}

TEST_F(OgrWritersTest, GpxIsValidGpx11WithOneRoutePerUav) {
  const std::string path = dir + "/routes.gpx";
  export_routes(routes, path, {});
  expect_checks_pass(path);
  const auto xml = test::run_shell("xmllint --noout --schema " + test::shell_quote(test::gcs_sample("gpx-1.1.xsd")) +
                                   " " + test::shell_quote(path));
  EXPECT_EQ(xml.exit_code, 0) << xml.err;
  const std::string gpx = test::read_file(path);
  size_t rte = 0;
  for (size_t at = gpx.find("<rte>"); at != std::string::npos; at = gpx.find("<rte>", at + 1)) ++rte;
  EXPECT_EQ(rte, 3u);
  EXPECT_NE(gpx.find("<gpx version=\"1.1\" creator=\"heatcover " + version_string() + "\""), std::string::npos)
      << gpx.substr(0, 300);
  // Read back the route points through OGR's GPX reader.
  geo::DatasetPtr ds(GDALDataset::Open(path.c_str(), GDAL_OF_VECTOR));
  ASSERT_TRUE(ds);
  OGRLayer* l = ds->GetLayerByName("route_points");
  ASSERT_NE(l, nullptr);
  std::map<int, std::vector<OGRPoint>> by_route;
  for (auto& f : *l) by_route[f->GetFieldAsInteger("route_fid")].push_back(*f->GetGeometryRef()->toPoint());
  ASSERT_EQ(by_route.size(), 3u);
  size_t k = 0;
  for (const auto& [fid, pts] : by_route) {
    const auto& u = routes.uavs[k++];
    ASSERT_EQ(pts.size(), u.points.size());
    for (size_t i = 0; i < pts.size(); ++i) {
      EXPECT_NEAR(pts[i].getX(), u.points[i].lon, 1e-7);
      EXPECT_NEAR(pts[i].getY(), u.points[i].lat, 1e-7);
    }
  }
}

TEST_F(OgrWritersTest, GeoPackageHasRoutesWaypointsAndCells) {
  ExportOptions o;
  o.heat_path = dir + "/heat.tif";
  const std::string path = dir + "/routes.gpkg";
  export_routes(routes, path, o);
  expect_checks_pass(path);
  geo::DatasetPtr ds(GDALDataset::Open(path.c_str(), GDAL_OF_VECTOR));
  ASSERT_TRUE(ds);
  ASSERT_NE(ds->GetLayerByName("routes"), nullptr);
  ASSERT_NE(ds->GetLayerByName("waypoints"), nullptr);
  ASSERT_NE(ds->GetLayerByName("cells"), nullptr);
  EXPECT_EQ(ds->GetLayerByName("routes")->GetFeatureCount(), 3);
  // All cells with data (one no-data cell left out).
  EXPECT_EQ(ds->GetLayerByName("cells")->GetFeatureCount(), heat.grid.rows * heat.grid.cols - 1);
  // Covered cells know their UAV: count equals the launch + cover waypoints.
  int covered = 0;
  for (const auto& u : routes.uavs) covered += u.covered_cells;
  OGRLayer* sql = ds->ExecuteSQL("SELECT COUNT(*) FROM cells WHERE covered_by IS NOT NULL", nullptr, nullptr);
  ASSERT_NE(sql, nullptr);
  geo::FeaturePtr f(sql->GetNextFeature());
  EXPECT_EQ(f->GetFieldAsInteger(0), covered);
  ds->ReleaseResultSet(sql);
  ds.reset();
  expect_points_match(read_points(path));
}

TEST_F(OgrWritersTest, GeoJsonCopyFilteredByUav) {
  ExportOptions o;
  o.uav = 2;
  const std::string path = dir + "/uav2.geojson";
  export_routes(routes, path, o);
  expect_checks_pass(path);
  // The copy keeps the UAV's number (2), so uav2.geojson and uav2.plan name the same UAV.
  geo::DatasetPtr ds(GDALDataset::Open(path.c_str(), GDAL_OF_VECTOR));
  ASSERT_TRUE(ds);
  OGRLayer* l = ds->GetLayer(0);
  int lines = 0, points = 0;
  for (auto& f : *l) {
    EXPECT_EQ(f->GetFieldAsInteger("uav"), 2);
    const auto t = wkbFlatten(f->GetGeometryRef()->getGeometryType());
    lines += t == wkbLineString;
    points += t == wkbPoint;
  }
  EXPECT_EQ(lines, 1);
  EXPECT_EQ(points, static_cast<int>(routes.uavs[1].points.size()));
  ds.reset();
  std::map<std::pair<int, int>, OGRPoint> pts = read_points(path);
  ASSERT_EQ(pts.size(), routes.uavs[1].points.size());
  for (const auto& p : routes.uavs[1].points) {
    // routes.geojson stores 6 decimals (RFC 7946 precision advice): half a unit of rounding.
    const OGRPoint& q = pts[std::make_pair(2, p.seq)];
    EXPECT_NEAR(q.getX(), p.lon, 5.01e-7);
    EXPECT_NEAR(q.getY(), p.lat, 5.01e-7);
  }
  // Fleet totals of the copy are the selected UAV's.
  const std::string text = test::read_file(path);
  EXPECT_NE(text.find("\"uav_count\": 1"), std::string::npos) << text.substr(0, 400);
}

// A UAV that stays at its launch cell (one waypoint) has no route line but its waypoint.
TEST_F(OgrWritersTest, SingleWaypointUav) {
  routes.uavs[2].points.resize(1);
  for (const char* ext : {"kml", "gpx", "gpkg"}) {
    const std::string path = dir + "/one." + ext;
    export_routes(routes, path, {});
    expect_checks_pass(path);
  }
  ExportOptions o;
  o.uav = 3;
  export_routes(routes, dir + "/one.plan", o);
  std::string log;
  EXPECT_EQ(test::check_outputs(dir + "/one.plan", &log), 0) << log;
}

TEST_F(OgrWritersTest, StdoutAndFormatOption) {
  ExportOptions o;
  o.format = "kml";
  const std::string path = dir + "/noext";
  export_routes(routes, path, o);
  EXPECT_NE(test::read_file(path).find("<kml"), std::string::npos);
  EXPECT_THROW(export_format_from_path(dir + "/x.shp"), Error);
  EXPECT_THROW(export_format_from_name("shapefile"), Error);
  EXPECT_EQ(export_format_from_path("A/B.WAYPOINTS").name, "waypoints");
}

TEST_F(OgrWritersTest, ExportAllWritesTheRunFolderSet) {
  ExportAllOptions a;
  a.export_options.heat_path = dir + "/heat.tif";
  const std::string out = dir + "/run";
  std::filesystem::create_directories(out);
  const auto written = export_all(routes, out, a);
  EXPECT_EQ(written.size(), 1u + 3 + 3 + 1);
  const auto files = test::list_dir(out);
  EXPECT_EQ(files, (std::vector<std::string>{"quicklook.png", "routes.kml", "uav1.plan", "uav1.waypoints",
                                             "uav2.plan", "uav2.waypoints", "uav3.plan", "uav3.waypoints"}));
  for (const auto& f : files) {
    if (f == "quicklook.png") continue;
    std::string log;
    EXPECT_EQ(test::check_outputs(out + "/" + f, &log), 0) << f << ": " << log;
  }
  EXPECT_EQ(test::run_shell("ogrinfo -ro -so " + test::shell_quote(out + "/routes.kml")).exit_code, 0);
  // A second call without overwrite fails and leaves the files as they were.
  EXPECT_THROW(export_all(routes, out, a), Error);
  EXPECT_EQ(test::list_dir(out), files);
}

}  // namespace
