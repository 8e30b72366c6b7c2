// No-fly zones and launch sites from real vector files (GeoJSON in WGS84, GeoPackage in
// Web Mercator) onto a UTM cell grid; the no-fly mask and plans over it are checked
// against the polygon geometry itself with OGR.
#include <gtest/gtest.h>

#include <fstream>

#include "core/Error.hpp"
#include "geo/Gdal.hpp"
#include "geo/MissionVectors.hpp"
#include "plan/Best.hpp"
#include "plan/Metrics.hpp"
#include "plan/RandomMaps.hpp"
#include "support/Grids.hpp"
#include "support/TestSupport.hpp"
#include "support/Vectors.hpp"

using namespace heatcover;
using namespace heatcover::geo;

namespace {

// 40 x 50 cells of 40 m in UTM 18N near Port-au-Prince.
CellGrid make_grid() { return test::utm_grid(40, 50); }

OGRSpatialReference utm() { return test::utm18n(); }

// Polygons given in grid (UTM) coordinates, written to a GeoJSON file in WGS84.
std::string write_no_fly_geojson(const std::string& dir, const std::vector<std::string>& utm_wkt) {
  init_gdal();
  TransformPtr t = make_transform(utm(), wgs84());
  const std::string path = dir + "/nofly.geojson";
  std::ofstream f(path);
  f << "{\"type\":\"FeatureCollection\",\"features\":[";
  for (size_t i = 0; i < utm_wkt.size(); ++i) {
    OGRGeometry* g = nullptr;
    OGRGeometryFactory::createFromWkt(utm_wkt[i].c_str(), nullptr, &g);
    g->transform(t.get());
    char* json = g->exportToJson();
    f << (i ? "," : "") << "{\"type\":\"Feature\",\"properties\":{\"name\":\"zone " << i << "\"},\"geometry\":" << json << "}";
    CPLFree(json);
    OGRGeometryFactory::destroyGeometry(g);
  }
  f << "]}\n";
  return path;
}

// The polygons back in the grid CRS (from the file, as an independent reader would).
std::vector<std::unique_ptr<OGRGeometry>> polygons_in_grid(const std::string& path) {
  DatasetPtr ds(GDALDataset::Open(path.c_str(), GDAL_OF_VECTOR));
  std::vector<std::unique_ptr<OGRGeometry>> out;
  OGRLayer* l = ds->GetLayer(0);
  OGRSpatialReference src = *l->GetSpatialRef();
  src.SetAxisMappingStrategy(OAMS_TRADITIONAL_GIS_ORDER);
  TransformPtr t = make_transform(src, utm());
  for (auto& f : *l) {
    std::unique_ptr<OGRGeometry> g(f->GetGeometryRef()->clone());
    g->transform(t.get());
    out.push_back(std::move(g));
  }
  return out;
}

OGRPolygon cell_square(const CellGrid& g, int r, int c) {
  const XY tl = g.top_left(r, c);
  OGRLinearRing ring;
  ring.addPoint(tl.x, tl.y);
  ring.addPoint(tl.x + g.cell_size_m, tl.y);
  ring.addPoint(tl.x + g.cell_size_m, tl.y - g.cell_size_m);
  ring.addPoint(tl.x, tl.y - g.cell_size_m);
  ring.closeRings();
  OGRPolygon p;
  p.addRing(&ring);
  return p;
}

const std::vector<std::string> kZones = {
    // A triangle and a thin diagonal strip (a segment could slip past a coarse mask).
    "POLYGON ((780300 2039700, 780700 2039300, 780350 2039100, 780300 2039700))",
    "POLYGON ((781000 2039900, 781030 2039900, 781630 2038700, 781600 2038700, 781000 2039900))"};

}  // namespace

TEST(MissionVectors, NoFlyMaskIsExactlyTheTouchedCells) {
  const CellGrid grid = make_grid();
  const std::string dir = test::temp_dir("nofly_mask");
  const std::string path = write_no_fly_geojson(dir, kZones);
  const NoFlyZones z = read_no_fly(path, grid);
  EXPECT_EQ(z.polygons, 2);
  ASSERT_EQ(z.blocked.size(), size_t(grid.rows) * grid.cols);
  EXPECT_GT(z.blocked_cells, 20);
  ASSERT_EQ(z.wgs84_wkt.size(), 2u);
  EXPECT_NE(z.wgs84_wkt[0].find("POLYGON ((-72"), std::string::npos) << z.wgs84_wkt[0];
  const auto polys = polygons_in_grid(path);
  for (int r = 0; r < grid.rows; ++r)
    for (int c = 0; c < grid.cols; ++c) {
      const OGRPolygon sq = cell_square(grid, r, c);
      bool inter = false, interior = false;
      for (const auto& p : polys) {
        inter |= p->Intersects(&sq) != 0;
        // Clearly inside the cell, not just on a shared edge (reprojection rounding).
        OGRGeometry* i = p->Intersection(&sq);
        if (i) {
          interior |= i->toSurface() != nullptr && wkbFlatten(i->getGeometryType()) == wkbPolygon &&
                      i->toPolygon()->get_Area() > 1.0;
          OGRGeometryFactory::destroyGeometry(i);
        }
      }
      const bool blocked = z.blocked[size_t(r) * grid.cols + c] != 0;
      if (interior) {
        EXPECT_TRUE(blocked) << "cell " << r << "," << c << " overlaps a zone but is not blocked";
      }
      if (!inter) {
        EXPECT_FALSE(blocked) << "cell " << r << "," << c << " is blocked but touches no zone";
      }
    }
}

TEST(MissionVectors, PlansAvoidTheZonesGeometrically) {
  const CellGrid grid = make_grid();
  const std::string dir = test::temp_dir("nofly_plan");
  const std::string path = write_no_fly_geojson(dir, kZones);
  const NoFlyZones z = read_no_fly(path, grid);
  const auto polys = polygons_in_grid(path);
  for (uint64_t seed = 1; seed <= 3; ++seed) {
    plan::HeatGraph g = plan::random_heat_graph(grid.rows, grid.cols, plan::MapKind::Clustered, seed);
    g.set_blocked(z.blocked);
    plan::Fleet f;
    for (const auto& s : plan::random_start_cells(g, 3, seed)) {
      plan::Uav u;
      u.start = s;
      u.budget.max_time_s = 600;  // 10 min at 15 m/s with 2 s hover
      u.return_to_start = seed != 2;
      f.uavs.push_back(u);
    }
    plan::PlannerOptions o;
    o.time_limit_s = 0;
    o.max_iterations = 40;
    for (const char* algorithm : {"best", "svrec"}) {
      const plan::Plan p = plan::make_planner(algorithm)->plan(g, f, o, no_progress());
      for (const auto& problem : plan::check_plan(g, f, p)) ADD_FAILURE() << algorithm << ": " << problem;
      for (size_t k = 0; k < p.routes.size(); ++k) {
        const auto& w = p.routes[k].waypoints;
        for (size_t i = 0; i < w.size(); ++i) {
          const XY a = grid.center(w[i].cell.row, w[i].cell.col);
          OGRPoint pt(a.x, a.y);
          for (const auto& poly : polys) EXPECT_FALSE(poly->Intersects(&pt)) << algorithm << " waypoint in a zone";
          if (i == 0) continue;
          const XY b = grid.center(w[i - 1].cell.row, w[i - 1].cell.col);
          OGRLineString seg;
          seg.addPoint(b.x, b.y);
          seg.addPoint(a.x, a.y);
          for (const auto& poly : polys)
            EXPECT_FALSE(poly->Intersects(&seg)) << algorithm << " uav " << k << " segment " << i << " crosses a zone";
        }
        if (f.uavs[k].return_to_start) {
          EXPECT_EQ(w.back().cell, f.uavs[k].start);
        }
      }
    }
  }
}

TEST(MissionVectors, LaunchSitesInAnyCrsWithUavCounts) {
  init_gdal();
  const std::string dir = test::temp_dir("launch_file");
  const std::string path = dir + "/sites.gpkg";
  const test::VectorLayerSpec spec = test::launch_sites_layer(test::epsg(3857), wgs84());
  // lon -72.3, lat 18.5 and lon -72.25, lat 18.45 in Web Mercator; the second has no count: 1 UAV.
  test::write_vector(path, spec, {{"POINT (-72.3 18.5)", {{"uavs", "3"}}}, {"POINT (-72.25 18.45)", {}}});
  const auto sites = read_launch_file(path);
  ASSERT_EQ(sites.size(), 2u);
  EXPECT_NEAR(sites[0].lon, -72.3, 1e-9);
  EXPECT_NEAR(sites[0].lat, 18.5, 1e-9);
  EXPECT_EQ(sites[0].uavs, 3);
  EXPECT_EQ(sites[1].uavs, 1);
  const auto per_uav = launch_points_per_uav(sites);
  ASSERT_EQ(per_uav.size(), 4u);
  EXPECT_NEAR(per_uav[3].first, -72.25, 1e-9);
}

TEST(MissionVectors, BadFilesAreDataErrors) {
  const CellGrid grid = make_grid();
  const std::string dir = test::temp_dir("mission_bad");
  {
    std::ofstream f(dir + "/points.geojson");
    f << R"({"type":"FeatureCollection","features":[{"type":"Feature","properties":{"uavs":0},"geometry":{"type":"Point","coordinates":[-72.3,18.5]}}]})";
  }
  try {
    read_no_fly(dir + "/points.geojson", grid);
    FAIL();
  } catch (const Error& e) {
    EXPECT_EQ(e.code(), ExitCode::Data);
    EXPECT_NE(std::string(e.what()).find("no polygon"), std::string::npos) << e.what();
  }
  try {
    read_launch_file(dir + "/points.geojson");
    FAIL();
  } catch (const Error& e) {
    EXPECT_EQ(e.code(), ExitCode::Data);
    EXPECT_NE(std::string(e.what()).find("uavs"), std::string::npos) << e.what();
  }
  // Counts that are not whole numbers from 1 to kMaxUavs, alone or added up, are refused
  // (not read as 0, 2 or a hundred million UAVs).
  for (const std::string uavs : {"\"many\"", "2.5", "100000000", "6000},\"geometry\":{\"type\":\"Point\",\"coordinates\":[-72.3,18.5]}},{\"type\":\"Feature\",\"properties\":{\"uavs\":6000"}) {
    {
      std::ofstream f(dir + "/counts.geojson");
      f << R"({"type":"FeatureCollection","features":[{"type":"Feature","properties":{"uavs":)" << uavs
        << R"(},"geometry":{"type":"Point","coordinates":[-72.3,18.5]}}]})";
    }
    try {
      read_launch_file(dir + "/counts.geojson");
      ADD_FAILURE() << "accepted uavs " << uavs;
    } catch (const Error& e) {
      EXPECT_EQ(e.code(), ExitCode::Data);
      EXPECT_NE(std::string(e.what()).find("uavs"), std::string::npos) << e.what();
      EXPECT_NE(std::string(e.what()).find(std::to_string(kMaxUavs)), std::string::npos) << e.what();
    }
  }
  try {
    read_launch_file(dir + "/missing.gpkg");
    FAIL();
  } catch (const Error& e) {
    EXPECT_EQ(e.code(), ExitCode::Input);
  }
}
