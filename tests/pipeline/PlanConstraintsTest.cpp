// `heatcover plan` with the mission constraints through the real binary: --no-fly (a
// GeoJSON in WGS84 over a UTM heat raster), --launch-file (a GeoPackage in Web Mercator
// with a `uavs` field), --return and a time budget. The routes file is read back with OGR
// and checked against the polygons, the launch points and the budget, and with
// check-outputs; bad vector inputs give their exit codes and leave no output.
#include <gtest/gtest.h>

#include <cmath>
#include <fstream>

#include "geo/Gdal.hpp"
#include "geo/HeatRaster.hpp"
#include "plan/RandomMaps.hpp"
#include "support/Grids.hpp"
#include "support/TestSupport.hpp"
#include "support/Vectors.hpp"

using namespace heatcover;
using heatcover::test::run_heatcover;
using heatcover::test::run_shell;
using heatcover::test::shell_quote;
using heatcover::test::utm18n;

namespace {

struct Files {
  std::string dir, heat, nofly, sites;
};

// 40 x 50 cells of 40 m, origin (780000, 2040000) in UTM 18N.
const Files& files() {
  static const Files f = [] {
    geo::init_gdal();
    Files x;
    x.dir = test::temp_dir("plan-constraints");
    const geo::HeatRaster h = test::heat_on_grid(test::utm_grid(40, 50), plan::random_heat(40, 50, plan::MapKind::Clustered, 9));
    x.heat = x.dir + "/heat.tif";
    geo::write_heat_raster(h, x.heat, {});
    // A wall with a gap and a diagonal strip, written in WGS84.
    geo::TransformPtr to_wgs = geo::make_transform(utm18n(), geo::wgs84());
    const char* zones[] = {"POLYGON ((780800 2039950, 780880 2039950, 780880 2038700, 780800 2038700, 780800 2039950))",
                           "POLYGON ((781200 2039600, 781240 2039600, 781800 2038600, 781760 2038600, 781200 2039600))"};
    x.nofly = x.dir + "/nofly.geojson";
    std::ofstream nf(x.nofly);
    nf << "{\"type\":\"FeatureCollection\",\"features\":[";
    for (int i = 0; i < 2; ++i) {
      OGRGeometry* g = nullptr;
      OGRGeometryFactory::createFromWkt(zones[i], nullptr, &g);
      g->transform(to_wgs.get());
      char* json = g->exportToJson();
      nf << (i ? "," : "") << "{\"type\":\"Feature\",\"properties\":{},\"geometry\":" << json << "}";
      CPLFree(json);
      OGRGeometryFactory::destroyGeometry(g);
    }
    nf << "]}\n";
    nf.close();
    // Two launch sites in Web Mercator: 2 UAVs west of the wall, 1 east of it.
    x.sites = x.dir + "/sites.gpkg";
    const test::VectorLayerSpec spec = test::launch_sites_layer(test::epsg(3857), utm18n());
    test::write_vector(x.sites, spec, {{"POINT (780300 2039300)", {{"uavs", "2"}}},
                                       {"POINT (781500 2039700)", {{"uavs", "1"}}}});
    return x;
  }();
  return f;
}

std::vector<std::unique_ptr<OGRGeometry>> zones_in_utm(const std::string& path) {
  geo::DatasetPtr ds(GDALDataset::Open(path.c_str(), GDAL_OF_VECTOR));
  geo::TransformPtr t = geo::make_transform(geo::wgs84(), utm18n());
  std::vector<std::unique_ptr<OGRGeometry>> out;
  for (auto& f : *ds->GetLayer(0)) {
    std::unique_ptr<OGRGeometry> g(f->GetGeometryRef()->clone());
    g->transform(t.get());
    out.push_back(std::move(g));
  }
  return out;
}

}  // namespace

TEST(PlanConstraints, NoFlyReturnTimeBudgetLaunchFile) {
  const Files& f = files();
  for (const char* algorithm : {"best", "svrec"}) {
    const std::string out = f.dir + "/routes-" + algorithm + ".geojson";
    const auto r = run_heatcover({"plan", f.heat, "-o", out, "--algorithm", algorithm, "--launch-file", f.sites,
                                  "--no-fly", f.nofly, "--return", "--endurance", "8min", "--iterations", "60",
                                  "--vehicle", "paper", "--overwrite", "-q"});
    ASSERT_EQ(r.exit_code, 0) << algorithm << ": " << r.err;
    const auto chk = run_shell(std::string(HEATCOVER_CHECK_OUTPUTS) + " " + shell_quote(out));
    EXPECT_EQ(chk.exit_code, 0) << chk.out << chk.err;

    const auto zones = zones_in_utm(f.nofly);
    geo::DatasetPtr ds(GDALDataset::Open(out.c_str(), GDAL_OF_VECTOR));
    ASSERT_TRUE(ds);
    geo::TransformPtr t = geo::make_transform(geo::wgs84(), utm18n());
    int lines = 0;
    for (auto& feat : *ds->GetLayer(0)) {
      const OGRGeometry* g = feat->GetGeometryRef();
      if (wkbFlatten(g->getGeometryType()) != wkbLineString) continue;
      ++lines;
      OGRLineString ls(*g->toLineString());
      ls.transform(t.get());
      const int uav = feat->GetFieldAsInteger("uav");
      // Ends where it started (--return), and the start is the launch site's cell centre.
      ASSERT_GE(ls.getNumPoints(), 1);
      EXPECT_NEAR(ls.getX(0), ls.getX(ls.getNumPoints() - 1), 0.5) << algorithm << " uav " << uav;
      EXPECT_NEAR(ls.getY(0), ls.getY(ls.getNumPoints() - 1), 0.5);
      const double site_x = uav <= 2 ? 780300 : 781500, site_y = uav <= 2 ? 2039300 : 2039700;
      EXPECT_LE(std::fabs(ls.getX(0) - site_x), 20.5) << algorithm << " uav " << uav;
      EXPECT_LE(std::fabs(ls.getY(0) - site_y), 20.5);
      // No segment (and so no waypoint) touches a zone.
      for (int i = 1; i < ls.getNumPoints(); ++i) {
        OGRLineString seg;
        seg.addPoint(ls.getX(i - 1), ls.getY(i - 1));
        seg.addPoint(ls.getX(i), ls.getY(i));
        for (const auto& z : zones) EXPECT_FALSE(z->Intersects(&seg)) << algorithm << " uav " << uav << " segment " << i;
      }
      // Time budget (the paper's model): ground length / 15 m/s + 2 s per covered cell within
      // 8 min; the ground length is at most 0.6% above the grid length near 18.4 N.
      const double dur = feat->GetFieldAsDouble("duration_s");
      const double len = ls.get_Length();
      const int cells = feat->GetFieldAsInteger("covered_cells");
      // Coordinates are stored at 1e-7 degrees (RFC 7946 precision): a few cm per vertex.
      const double tol = 0.5 + 2e-4 * len;
      EXPECT_NEAR(len, feat->GetFieldAsDouble("length_m"), tol);
      EXPECT_GE(dur, feat->GetFieldAsDouble("length_m") / 15.0 + 2.0 * cells - 0.01);
      EXPECT_LE(dur, 1.006 * feat->GetFieldAsDouble("length_m") / 15.0 + 2.0 * cells + 0.01);
      EXPECT_GE(dur, len / 15.0 + 2.0 * cells - tol / 15.0);
      EXPECT_LE(dur, 480 + 1e-6) << algorithm << " uav " << uav;
    }
    EXPECT_EQ(lines, 3) << algorithm;  // 2 + 1 UAVs from the launch file
  }
}

TEST(PlanConstraints, BadVectorInputs) {
  const Files& f = files();
  const std::string out = f.dir + "/bad.geojson";
  // Launch points are not polygons.
  auto r = run_heatcover({"plan", f.heat, "-o", out, "--no-fly", f.sites, "--endurance", "5km", "-q"});
  EXPECT_EQ(r.exit_code, 4) << r.err;
  EXPECT_NE(r.err.find("no polygon"), std::string::npos) << r.err;
  EXPECT_FALSE(test::file_exists(out));
  r = run_heatcover({"plan", f.heat, "-o", out, "--no-fly", f.dir + "/missing.geojson", "--endurance", "5km"});
  EXPECT_EQ(r.exit_code, 3) << r.err;
  EXPECT_FALSE(test::file_exists(out));
  r = run_heatcover({"plan", f.heat, "-o", out, "--launch-file", f.nofly, "--endurance", "5km"});
  EXPECT_EQ(r.exit_code, 4) << r.err;
  EXPECT_FALSE(test::file_exists(out));
  r = run_heatcover({"plan", f.heat, "-o", out, "--launch-file", f.sites, "--launch", "-72.3,18.4", "--endurance", "5km"});
  EXPECT_EQ(r.exit_code, 2) << r.err;
}
