// plan --covered (records, routes, flown tracks), the record's coverage view and
// missions --progress / --positions-at, plan --resume: through the library and the binary.
#include <gtest/gtest.h>

#include <ogr_geometry.h>
#include <ogr_spatialref.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <map>
#include <set>
#include <sstream>

#include "export/RoutesGeoJson.hpp"
#include "geo/Gdal.hpp"
#include "pipeline/CoveredCells.hpp"
#include "robustness/RobustnessSupport.hpp"
#include "support/TestSupport.hpp"

namespace heatcover::test {
namespace {

constexpr double kOx = 792988, kOy = 2050382, kCell = 40;
constexpr int kRows = 30, kCols = 30;

std::string utm_wkt() {
  OGRSpatialReference s;
  s.importFromEPSG(32618);
  char* w = nullptr;
  s.exportToWkt(&w);
  std::string out = w;
  CPLFree(w);
  return out;
}

geo::CellGrid grid() {
  geo::CellGrid g;
  g.crs_wkt = utm_wkt();
  g.origin_x = kOx, g.origin_y = kOy, g.cell_size_m = kCell, g.rows = kRows, g.cols = kCols;
  return g;
}

// utm <-> lon/lat with the traditional axis order.
struct Utm {
  geo::TransformPtr to_wgs, to_utm;
  Utm() {
    geo::init_gdal();
    OGRSpatialReference u;
    u.importFromEPSG(32618);
    u.SetAxisMappingStrategy(OAMS_TRADITIONAL_GIS_ORDER);
    to_wgs = geo::make_transform(u, geo::wgs84());
    to_utm = geo::make_transform(geo::wgs84(), u);
  }
};

std::vector<float> varied_heat() {
  std::vector<float> h(size_t(kRows) * kCols);
  for (int r = 0; r < kRows; ++r)
    for (int c = 0; c < kCols; ++c) h[size_t(r) * kCols + c] = float(((r * 7 + c * 13) % 11) / 10.0);
  return h;
}

// Distance from point (px, py) to segment a-b.
double point_segment(double px, double py, double ax, double ay, double bx, double by) {
  const double dx = bx - ax, dy = by - ay, l2 = dx * dx + dy * dy;
  const double t = l2 > 0 ? std::clamp(((px - ax) * dx + (py - ay) * dy) / l2, 0.0, 1.0) : 0.0;
  return std::hypot(px - (ax + t * dx), py - (ay + t * dy));
}
bool segments_cross(double ax, double ay, double bx, double by, double cx, double cy, double dx, double dy) {
  auto o = [](double px, double py, double qx, double qy, double rx, double ry) {
    return (qx - px) * (ry - py) - (qy - py) * (rx - px);
  };
  const double d1 = o(cx, cy, dx, dy, ax, ay), d2 = o(cx, cy, dx, dy, bx, by);
  const double d3 = o(ax, ay, bx, by, cx, cy), d4 = o(ax, ay, bx, by, dx, dy);
  return ((d1 > 0) != (d2 > 0)) && ((d3 > 0) != (d4 > 0));
}
// Distance from segment a-b to the closed square [x0, x1] x [y0, y1], computed here
// independently of GEOS.
double segment_square(double ax, double ay, double bx, double by, double x0, double y0, double x1, double y1) {
  auto inside = [&](double x, double y) { return x >= x0 && x <= x1 && y >= y0 && y <= y1; };
  if (inside(ax, ay) || inside(bx, by)) return 0;
  const double cx[4] = {x0, x1, x1, x0}, cy[4] = {y0, y0, y1, y1};
  double d = 1e300;
  for (int i = 0; i < 4; ++i) {
    const int j = (i + 1) % 4;
    if (segments_cross(ax, ay, bx, by, cx[i], cy[i], cx[j], cy[j])) return 0;
    d = std::min({d, point_segment(cx[i], cy[i], ax, ay, bx, by), point_segment(ax, ay, cx[i], cy[i], cx[j], cy[j]),
                  point_segment(bx, by, cx[i], cy[i], cx[j], cy[j])});
  }
  return d;
}

TEST(CoveredTrack, GpxTrackMarksExactlyTheCellsTheSwathOverlaps) {
  const std::string dir = temp_dir("covered-gpx");
  Utm utm;
  // A track of three legs (diagonal, east, south-west) over the 30 x 30 grid, in lon/lat.
  std::vector<std::pair<double, double>> pts = {
      {kOx + 110.31, kOy - 135.73}, {kOx + 905.17, kOy - 690.37}, {kOx + 1010.91, kOy - 690.37}, {kOx + 450.23, kOy - 1100.61}};
  std::string gpx = "<?xml version=\"1.0\"?>\n<gpx version=\"1.1\" creator=\"test\"><trk><name>flown</name><trkseg>\n";
  std::vector<std::pair<double, double>> back;  // what the file says, in UTM again
  for (auto [x, y] : pts) {
    double lon = x, lat = y;
    ASSERT_TRUE(utm.to_wgs->Transform(1, &lon, &lat));
    char b[160];
    std::snprintf(b, sizeof b, "<trkpt lat=\"%.9f\" lon=\"%.9f\"><ele>40</ele></trkpt>\n", lat, lon);
    gpx += b;
    char lb[64];
    std::snprintf(lb, sizeof lb, "%.9f %.9f", lon, lat);
    double l2 = 0, a2 = 0;
    std::sscanf(lb, "%lf %lf", &l2, &a2);
    ASSERT_TRUE(utm.to_utm->Transform(1, &l2, &a2));
    back.push_back({l2, a2});
  }
  gpx += "</trkseg></trk></gpx>\n";
  write_text(dir + "/track.gpx", gpx);
  for (double footprint : {40.0, 90.0}) {
    std::vector<uint8_t> covered;
    pipeline::CoverageReadOptions o;
    o.footprint_m = footprint;
    const auto r = pipeline::mark_covered(dir + "/track.gpx", grid(), o, covered);
    EXPECT_EQ(r.kind, "track");
    std::set<std::pair<int, int>> expected, got;
    for (int row = 0; row < kRows; ++row)
      for (int col = 0; col < kCols; ++col) {
        const double x0 = kOx + col * kCell, x1 = x0 + kCell, y1 = kOy - row * kCell, y0 = y1 - kCell;
        double d = 1e300;
        for (size_t i = 0; i + 1 < back.size(); ++i)
          d = std::min(d, segment_square(back[i].first, back[i].second, back[i + 1].first, back[i + 1].second, x0, y0, x1, y1));
        ASSERT_GT(std::fabs(d - footprint / 2), 1e-3) << "test line too close to a cell boundary";
        if (d < footprint / 2) expected.insert({row, col});
        if (covered[size_t(row) * kCols + col]) got.insert({row, col});
      }
    EXPECT_EQ(got, expected) << "footprint " << footprint;
    EXPECT_EQ(r.cells, long(expected.size()));
    EXPECT_GT(expected.size(), 30u);
  }
}

TEST(CoveredTrack, CsvOfLonLatPointsIsATrack) {
  const std::string dir = temp_dir("covered-csv");
  Utm utm;
  std::string csv = "time,lon,lat\n";
  for (int i = 0; i <= 10; ++i) {
    double x = kOx + 20 + i * 80, y = kOy - 60;  // the centre line of row 1, cols 0..20
    ASSERT_TRUE(utm.to_wgs->Transform(1, &x, &y));
    char b[96];
    std::snprintf(b, sizeof b, "%d,%.9f,%.9f\n", i, x, y);
    csv += b;
  }
  write_text(dir + "/log.csv", csv);
  std::vector<uint8_t> covered;
  pipeline::CoverageReadOptions o;
  o.footprint_m = 39;  // narrower than a cell: only row 1
  const auto r = pipeline::mark_covered(dir + "/log.csv", grid(), o, covered);
  EXPECT_EQ(r.cells, 21);
  for (int c = 0; c <= 20; ++c) EXPECT_TRUE(covered[size_t(1) * kCols + c]) << c;
  EXPECT_FALSE(covered[size_t(0) * kCols + 5]);
  EXPECT_FALSE(covered[size_t(2) * kCols + 5]);
}

// KML LineString and a GeoJSON line in UTM (its own CRS): the same rule, reprojected.
TEST(CoveredTrack, KmlAndProjectedGeoJsonLines) {
  const std::string dir = temp_dir("covered-kml");
  Utm utm;
  // Along the centre line of column 4, rows 2..12 (y from oy - 100 to oy - 500).
  double x0 = kOx + 180, y0 = kOy - 100, x1 = kOx + 180, y1 = kOy - 500;
  char geojson[512];
  std::snprintf(geojson, sizeof geojson,
                "{\"type\":\"FeatureCollection\",\"crs\":{\"type\":\"name\",\"properties\":{\"name\":\"EPSG:32618\"}},"
                "\"features\":[{\"type\":\"Feature\",\"properties\":{},\"geometry\":{\"type\":\"LineString\","
                "\"coordinates\":[[%.3f,%.3f],[%.3f,%.3f]]}}]}",
                x0, y0, x1, y1);
  write_text(dir + "/line.geojson", geojson);
  ASSERT_TRUE(utm.to_wgs->Transform(1, &x0, &y0));
  ASSERT_TRUE(utm.to_wgs->Transform(1, &x1, &y1));
  char kml[800];
  std::snprintf(kml, sizeof kml,
                "<?xml version=\"1.0\" encoding=\"UTF-8\"?><kml xmlns=\"http://www.opengis.net/kml/2.2\"><Document>"
                "<Placemark><name>flown</name><LineString><coordinates>%.9f,%.9f,40 %.9f,%.9f,40</coordinates></LineString>"
                "</Placemark></Document></kml>",
                x0, y0, x1, y1);
  write_text(dir + "/track.kml", kml);
  for (const std::string f : {"track.kml", "line.geojson"}) {
    std::vector<uint8_t> covered;
    pipeline::CoverageReadOptions o;
    o.footprint_m = 30;  // 15 m each side of the centre line: column 4 only
    const auto r = pipeline::mark_covered(dir + "/" + f, grid(), o, covered);
    EXPECT_EQ(r.kind, "track") << f;
    EXPECT_EQ(r.cells, 11) << f;
    for (int row = 0; row < kRows; ++row)
      for (int col = 0; col < kCols; ++col) {
        // The segment runs from y = -100 (row 2, 20 m below its top) to y = -500 (row 12, 20 m
        // above its bottom): rows 2..12 of column 4; rows 1 and 13 and columns 3 and 5 are 20 m
        // away, more than 15 m.
        const bool want = col == 4 && row >= 2 && row <= 12;
        EXPECT_EQ(covered[size_t(row) * kCols + col] != 0, want) << f << " row " << row << " col " << col;
      }
  }
}

struct Cli : ::testing::Test {
  std::string dir;
  void SetUp() override {
    dir = temp_dir("covered-cli");
    make_heat(dir + "/heat.tif", kRows, kCols, varied_heat());
  }
  RunResult hc(const std::string& args) { return run_shell("cd " + shell_quote(dir) + " && " HEATCOVER_BIN " " + args); }
  std::string sql(const std::string& q) {
    const RunResult r = run_shell("sqlite3 " + shell_quote(dir + "/rec.gpkg") + " " + shell_quote(q));
    EXPECT_EQ(r.exit_code, 0) << r.err;
    std::string out = r.out;
    while (!out.empty() && (out.back() == '\n' || out.back() == '\r')) out.pop_back();
    return out;
  }
  static constexpr const char* kFleet = "--uavs 3 --endurance 2km --start-cell 5,5 --start-cell 20,8 --start-cell 12,24 --iterations 200";
};

// The "all" row of missions --progress: cells and R.
std::pair<long, double> progress_total(const std::string& out) {
  std::istringstream in(out);
  std::string line;
  while (std::getline(in, line))
    if (line.rfind("all", 0) == 0) {
      std::istringstream l(line.substr(3));
      long cells = 0;
      double r = 0;
      l >> cells >> r;
      return {cells, r};
    }
  return {-1, -1};
}

TEST_F(Cli, SecondPlanCoversNoCellOfTheFirstAndTheRecordAddsUp) {
  ASSERT_EQ(hc(std::string("plan heat.tif -o m1.geojson ") + kFleet + " --record rec.gpkg").exit_code, 0);
  const RunResult p2 = hc(std::string("plan heat.tif -o m2.geojson ") + kFleet + " --record rec.gpkg --covered rec.gpkg");
  ASSERT_EQ(p2.exit_code, 0) << p2.err;
  EXPECT_NE(p2.err.find("covered before (record): rec.gpkg: "), std::string::npos) << p2.err;
  EXPECT_EQ(sql("SELECT COUNT(*) FROM waypoint a JOIN waypoint b ON a.row = b.row AND a.col = b.col WHERE a.mission = 1 "
                "AND b.mission = 2 AND a.kind != 'transit' AND b.kind != 'transit'"),
            "0");
  EXPECT_EQ(sql("SELECT MAX(times_covered) FROM coverage"), "1");
  const double r1 = std::stod(sql("SELECT total_reward FROM mission WHERE id = 1"));
  const double r2 = std::stod(sql("SELECT total_reward FROM mission WHERE id = 2"));
  EXPECT_GT(r2, 0);
  const RunResult pr = hc("missions rec.gpkg --progress");
  ASSERT_EQ(pr.exit_code, 0) << pr.err;
  const auto [cells, total] = progress_total(pr.out);
  EXPECT_NEAR(total, r1 + r2, 1e-6) << pr.out;
  EXPECT_EQ(std::to_string(cells), sql("SELECT COUNT(*) FROM waypoint WHERE kind != 'transit'"));
  // The coverage layer: one polygon per searched cell, with a QGIS default style.
  ASSERT_EQ(hc("missions rec.gpkg --coverage -o covered.gpkg").exit_code, 0);
  const RunResult info = run_shell("ogrinfo -so " + shell_quote(dir + "/covered.gpkg") + " coverage");
  EXPECT_NE(info.out.find("Feature Count: " + std::to_string(cells)), std::string::npos) << info.out;
  EXPECT_NE(info.out.find("Polygon"), std::string::npos);
  EXPECT_EQ(run_shell("sqlite3 " + shell_quote(dir + "/covered.gpkg") + " \"SELECT COUNT(*) FROM layer_styles WHERE f_table_name = 'coverage' AND useAsDefault\"").out,
            "1\n");
  // A routes file as the source: the same cells as the record's mission 1.
  const RunResult p3 = hc(std::string("plan heat.tif -o m3.geojson ") + kFleet + " --covered m1.geojson");
  ASSERT_EQ(p3.exit_code, 0);
  EXPECT_NE(p3.err.find("covered before (routes): m1.geojson: " + sql("SELECT COUNT(*) FROM coverage WHERE mission = 1") + " cells"),
            std::string::npos)
      << p3.err;
}

TEST_F(Cli, ResumeStartsAtThePositionsReturnsHomeAndTakesOverTheLostUav) {
  ASSERT_EQ(hc(std::string("plan heat.tif -o m1.geojson ") + kFleet + " --record rec.gpkg").exit_code, 0);
  ASSERT_EQ(hc("missions rec.gpkg --positions-at 4min -o pos.csv").exit_code, 0);
  // UAV 2 is lost at 4 min.
  ASSERT_EQ(run_shell("cd " + shell_quote(dir) + " && grep -v '^2,' pos.csv > left.csv").exit_code, 0);
  const RunResult r = hc(std::string("plan heat.tif -o resumed.geojson ") + kFleet +
                         " --resume left.csv --covered rec.gpkg:1@4min --record rec.gpkg");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const auto doc = out::read_routes_geojson(dir + "/resumed.geojson");
  ASSERT_EQ(doc.uavs.size(), 2u);
  EXPECT_EQ(doc.uavs[0].uav, 1);
  EXPECT_EQ(doc.uavs[1].uav, 3);
  // Each route starts in the cell of its position and ends at its launch cell.
  Utm utm;
  std::map<int, std::pair<double, double>> pos;
  {
    std::istringstream in(read_file(dir + "/left.csv"));
    std::string line;
    std::getline(in, line);
    while (std::getline(in, line)) {
      int uav = 0;
      double lon = 0, lat = 0;
      ASSERT_EQ(std::sscanf(line.c_str(), "%d,%lf,%lf", &uav, &lon, &lat), 3);
      pos[uav] = {lon, lat};
    }
  }
  const std::map<int, std::pair<int, int>> launch = {{1, {5, 5}}, {3, {12, 24}}};
  for (const auto& u : doc.uavs) {
    double x = pos.at(u.uav).first, y = pos.at(u.uav).second;
    ASSERT_TRUE(utm.to_utm->Transform(1, &x, &y));
    EXPECT_EQ(u.points.front().row, int(std::floor((kOy - y) / kCell))) << u.uav;
    EXPECT_EQ(u.points.front().col, int(std::floor((x - kOx) / kCell))) << u.uav;
    EXPECT_EQ(std::make_pair(u.points.back().row, u.points.back().col), launch.at(u.uav)) << u.uav;
  }
  // No cell searched twice over the first mission's flown part and the resumed plan.
  EXPECT_EQ(sql("SELECT resumes_mission || ',' || resumes_at_s FROM mission WHERE id = 2"), "1,240.0");
  EXPECT_EQ(sql("SELECT MAX(times_covered) FROM coverage"), "1");
  // The lost UAV's unflown cells are taken over: R of the resumed plan >= 80% of them.
  const double lost = std::stod(sql("SELECT COALESCE(SUM(reward), 0) FROM waypoint WHERE mission = 1 AND uav = 2 AND eta_s > 240"));
  const double others = std::stod(sql("SELECT COALESCE(SUM(reward), 0) FROM waypoint WHERE mission = 1 AND uav != 2 AND eta_s > 240"));
  ASSERT_GT(lost, 0);
  EXPECT_GE(doc.total_reward, 0.8 * lost) << "lost " << lost << ", others' unflown " << others;
  std::printf("resumed R %.1f, lost UAV's unflown R %.1f, the others' unflown R %.1f\n", doc.total_reward, lost, others);
  // The whole record as a source: exactly the cells of its coverage view (mission 1's
  // waypoints after 4 min, never flown, are not taken as searched).
  const RunResult p3 = hc(std::string("plan heat.tif -o m3.geojson ") + kFleet + " --covered rec.gpkg");
  ASSERT_EQ(p3.exit_code, 0) << p3.err;
  EXPECT_NE(p3.err.find("covered before (record): rec.gpkg: " + sql("SELECT COUNT(*) FROM coverage") + " cells"), std::string::npos)
      << p3.err;
}

// On a map the fleet can search whole, the others have the budget: the resumed plan collects
// what they had left to do and at least 80% of what the lost UAV had left to do.
TEST_F(Cli, WithBudgetToSpareTheOthersTakeOverTheLostUavsCells) {
  std::vector<float> h(100);
  for (int i = 0; i < 100; ++i) h[size_t(i)] = float(0.3 + 0.7 * ((i * 37) % 10) / 9.0);
  make_heat(dir + "/small.tif", 10, 10, h);
  const std::string fleet = " --uavs 3 --endurance 3km --start-cell 1,1 --start-cell 8,2 --start-cell 5,8 --iterations 200";
  ASSERT_EQ(hc("plan small.tif -o m1.geojson --record rec.gpkg" + fleet).exit_code, 0);
  ASSERT_EQ(hc("missions rec.gpkg --positions-at 60s -o pos.csv").exit_code, 0);
  ASSERT_EQ(run_shell("cd " + shell_quote(dir) + " && grep -v '^2,' pos.csv > left.csv").exit_code, 0);
  const RunResult r = hc("plan small.tif -o resumed.geojson --resume left.csv --covered rec.gpkg:1@60s --record rec.gpkg" + fleet);
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const auto doc = out::read_routes_geojson(dir + "/resumed.geojson");
  const double lost = std::stod(sql("SELECT COALESCE(SUM(reward), 0) FROM waypoint WHERE mission = 1 AND uav = 2 AND eta_s > 60"));
  const double others = std::stod(sql("SELECT COALESCE(SUM(reward), 0) FROM waypoint WHERE mission = 1 AND uav != 2 AND eta_s > 60"));
  ASSERT_GT(lost, 0);
  EXPECT_GE(doc.total_reward - others, 0.8 * lost) << "resumed " << doc.total_reward << ", others' unflown " << others;
  EXPECT_EQ(sql("SELECT MAX(times_covered) FROM coverage"), "1");
  std::printf("resumed R %.1f, the others' unflown R %.1f, the lost UAV's unflown R %.1f\n", doc.total_reward, others, lost);
}

TEST_F(Cli, BadCoveredSourcesAreRefusedWithoutTrace) {
  ASSERT_EQ(hc(std::string("plan heat.tif -o m1.geojson ") + kFleet + " --record rec.gpkg").exit_code, 0);
  // The same area on 50 m cells, and on 40 m cells shifted by half a cell: other grids.
  make_heat(dir + "/heat50.tif", 24, 24, std::vector<float>(24 * 24, 0.7f), {kOx, 50, 0, kOy, 0, -50});
  make_heat(dir + "/shifted.tif", kRows, kCols, varied_heat(), {kOx + 20, 40, 0, kOy, 0, -40});
  EXPECT_TRUE(refused_without_trace(dir, {"plan", "heat50.tif", "-o", "x.geojson", "--endurance", "2km", "--start-cell", "5,5",
                                          "--covered", "rec.gpkg"},
                                    4, {"rec.gpkg", "another grid", "cell size"}));
  EXPECT_TRUE(refused_without_trace(dir, {"plan", "shifted.tif", "-o", "x.geojson", "--endurance", "2km", "--start-cell", "5,5",
                                          "--covered", "rec.gpkg"},
                                    4, {"rec.gpkg", "another grid"}));
  EXPECT_TRUE(refused_without_trace(dir, {"plan", "shifted.tif", "-o", "x.geojson", "--endurance", "2km", "--start-cell", "5,5",
                                          "--covered", "m1.geojson"},
                                    4, {"m1.geojson", "another grid"}));
  EXPECT_TRUE(refused_without_trace(dir, {"plan", "heat.tif", "-o", "x.geojson", "--endurance", "2km", "--start-cell", "5,5",
                                          "--covered", "rec.gpkg:7"},
                                    4, {"rec.gpkg", "no mission 7"}));
  write_text(dir + "/bad.gpx", "<?xml version=\"1.0\"?><gpx><trk><trkseg><trkpt lat=\"18.5\" lon=");
  EXPECT_TRUE(refused_without_trace(dir, {"plan", "heat.tif", "-o", "x.geojson", "--endurance", "2km", "--start-cell", "5,5",
                                          "--covered", "bad.gpx"},
                                    3, {"bad.gpx"}));
  write_text(dir + "/nocoords.csv", "time,speed\n1,12\n2,13\n");
  EXPECT_TRUE(refused_without_trace(dir, {"plan", "heat.tif", "-o", "x.geojson", "--endurance", "2km", "--start-cell", "5,5",
                                          "--covered", "nocoords.csv"},
                                    4, {"nocoords.csv", "no track", "lon"}));
  EXPECT_TRUE(refused_without_trace(dir, {"plan", "heat.tif", "-o", "x.geojson", "--endurance", "2km", "--start-cell", "5,5",
                                          "--covered", "missing.gpx"},
                                    3, {"missing.gpx", "no such file"}));
  EXPECT_TRUE(refused_without_trace(dir, {"plan", "heat.tif", "-o", "x.geojson", "--endurance", "2km", "--start-cell", "5,5",
                                          "--covered", "m1.geojson@soon"},
                                    2, {"covered", "soon"}));
}

TEST_F(Cli, BadMissionsRequestsAreRefusedWithoutTrace) {
  ASSERT_EQ(hc(std::string("plan heat.tif -o m1.geojson ") + kFleet + " --record rec.gpkg").exit_code, 0);
  EXPECT_TRUE(refused_without_trace(dir, {"missions", "rec.gpkg", "--coverage"}, 2, {"--coverage", "-o"}));
  EXPECT_TRUE(refused_without_trace(dir, {"missions", "rec.gpkg", "--positions-at", "soon", "-o", "p.csv"}, 2, {"positions-at"}));
  EXPECT_TRUE(refused_without_trace(dir, {"missions", "rec.gpkg", "--positions-at", "1min", "--mission", "5", "-o", "p.csv"}, 4,
                                    {"rec.gpkg", "no mission 5"}));
  EXPECT_TRUE(refused_without_trace(dir, {"missions", "rec.gpkg", "--coverage", "-o", "m1.geojson"}, 7, {"m1.geojson"}));
  EXPECT_TRUE(refused_without_trace(dir, {"missions", "heat.tif", "--progress"}, 4, {"heat.tif"}));
}

TEST_F(Cli, APositionOnANoDataCellStartsAtTheNearestCellWithData) {
  std::vector<float> h = varied_heat();
  h[size_t(10) * kCols + 10] = -1;  // no data
  make_heat(dir + "/hole.tif", kRows, kCols, h);
  Utm utm;
  double x = kOx + 10.5 * kCell, y = kOy - 10.5 * kCell;
  ASSERT_TRUE(utm.to_wgs->Transform(1, &x, &y));
  char line[128];
  std::snprintf(line, sizeof line, "uav,lon,lat,endurance_left\n1,%.9f,%.9f,1km\n", x, y);
  write_text(dir + "/p.csv", line);
  const RunResult r = hc("plan hole.tif -o r.geojson --endurance 2km --start-cell 2,2 --iterations 50 --resume p.csv");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const auto doc = out::read_routes_geojson(dir + "/r.geojson");
  ASSERT_EQ(doc.uavs.size(), 1u);
  const auto& first = doc.uavs[0].points.front();
  EXPECT_EQ(std::abs(first.row - 10) + std::abs(first.col - 10), 1) << first.row << "," << first.col;
  EXPECT_EQ(doc.uavs[0].points.back().row, 2);
  EXPECT_EQ(doc.uavs[0].points.back().col, 2);
  EXPECT_LE(doc.uavs[0].length_m, 1000 + 1e-6);
}

TEST_F(Cli, BadPositionsAreRefusedWithoutTrace) {
  const std::vector<std::string> base = {"plan", "heat.tif", "-o", "x.geojson", "--uavs", "3", "--endurance", "2km",
                                         "--start-cell", "5,5", "--start-cell", "20,8", "--start-cell", "12,24",
                                         "--iterations", "50", "--resume"};
  auto with = [&](const std::string& file) {
    auto a = base;
    a.push_back(file);
    return a;
  };
  Utm utm;
  double x = kOx + 300, y = kOy - 300;
  ASSERT_TRUE(utm.to_wgs->Transform(1, &x, &y));
  char inside[64];
  std::snprintf(inside, sizeof inside, "%.7f,%.7f", x, y);
  write_text(dir + "/outside.csv", "uav,lon,lat\n1,-72.5,18.0\n");
  EXPECT_TRUE(refused_without_trace(dir, with("outside.csv"), 6, {"outside.csv", "uav 1", "outside the heat raster"}));
  write_text(dir + "/toomuch.csv", std::string("uav,lon,lat,endurance_left\n1,") + inside + ",2.5km\n");
  EXPECT_TRUE(refused_without_trace(dir, with("toomuch.csv"), 4, {"toomuch.csv", "endurance_left", "more than"}));
  write_text(dir + "/twice.csv", std::string("uav,lon,lat\n1,") + inside + "\n1," + inside + "\n");
  EXPECT_TRUE(refused_without_trace(dir, with("twice.csv"), 4, {"twice.csv", "uav 1", "twice"}));
  write_text(dir + "/unknown.csv", std::string("uav,lon,lat\n9,") + inside + "\n");
  EXPECT_TRUE(refused_without_trace(dir, with("unknown.csv"), 4, {"unknown.csv", "uav 9", "not in the fleet"}));
  write_text(dir + "/nouav.csv", std::string("id,lon,lat\n1,") + inside + "\n");
  EXPECT_TRUE(refused_without_trace(dir, with("nouav.csv"), 4, {"nouav.csv", "uav"}));
  write_text(dir + "/badleft.csv", std::string("uav,lon,lat,endurance_left\n1,") + inside + ",lots\n");
  EXPECT_TRUE(refused_without_trace(dir, with("badleft.csv"), 4, {"badleft.csv", "endurance_left"}));
}

}  // namespace
}  // namespace heatcover::test
