// .plan (QGroundControl) and .waypoints (QGC WPL 110): the files pass the checks real
// ground stations apply (check-outputs), round-trip (parsed back independently, coordinates
// to 1e-7 degrees, hold times), and the real sample files pass / the broken ones fail the
// same checks.
#include <cpl_json.h>
#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <sstream>

#include "support/Exports.hpp"
#include "core/Error.hpp"
#include "export/Export.hpp"
#include "geo/Gdal.hpp"
#include "support/TestSupport.hpp"

using namespace heatcover;
using namespace heatcover::out;
using heatcover::test::check_outputs;

namespace {

struct Parsed {
  int command, frame;
  double p[7];
  bool p4_null = false;
};

std::vector<Parsed> parse_plan_items(const std::string& path, CPLJSONObject* root_out = nullptr) {
  CPLJSONDocument doc;
  EXPECT_TRUE(doc.Load(path));
  CPLJSONObject root = doc.GetRoot();
  if (root_out) *root_out = root;
  std::vector<Parsed> out;
  for (const auto& item : root.GetArray("mission/items")) {
    Parsed p{};
    p.command = item.GetInteger("command");
    p.frame = item.GetInteger("frame");
    CPLJSONArray params = item.GetArray("params");
    EXPECT_EQ(params.Size(), 7);
    for (int i = 0; i < 7 && i < params.Size(); ++i) {
      if (params[i].GetType() == CPLJSONObject::Type::Null) {
        p.p[i] = NAN;
        if (i == 3) p.p4_null = true;
      } else {
        p.p[i] = params[i].ToDouble();
      }
    }
    out.push_back(p);
  }
  return out;
}

std::vector<std::vector<std::string>> parse_wpl(const std::string& path, std::string* header) {
  std::ifstream in(path);
  std::string line;
  std::getline(in, *header);
  std::vector<std::vector<std::string>> rows;
  while (std::getline(in, line)) {
    std::vector<std::string> f;
    std::stringstream ss(line);
    std::string cell;
    while (std::getline(ss, cell, '\t')) f.push_back(cell);
    rows.push_back(f);
  }
  return rows;
}

class GroundStationTest : public ::testing::Test {
 protected:
  void SetUp() override {
    geo::init_gdal();
    heat = test::sample_heat();
    routes = test::sample_routes(heat, 2);
    dir = test::temp_dir("gcs");
  }
  geo::HeatRaster heat;
  RoutesDocument routes;
  std::string dir;
};

TEST_F(GroundStationTest, PlanPerUavRoundTripsCoordinatesAndHoldTimes) {
  ExportOptions o;
  o.hover_s = 3.5;
  const auto written = export_routes(routes, dir + "/mission.plan", o);
  ASSERT_EQ(written.size(), 2u);
  EXPECT_EQ(written[0], dir + "/mission-uav1.plan");
  EXPECT_EQ(written[1], dir + "/mission-uav2.plan");
  for (size_t k = 0; k < 2; ++k) {
    std::string log;
    EXPECT_EQ(check_outputs(written[k], &log), 0) << log;
    EXPECT_EQ(log.find(": warning"), std::string::npos) << log;
    CPLJSONObject root;
    const auto items = parse_plan_items(written[k], &root);
    const UavRoute& u = routes.uavs[k];
    EXPECT_EQ(root.GetString("fileType"), "Plan");
    EXPECT_EQ(root.GetInteger("version"), 1);
    EXPECT_EQ(root.GetString("groundStation"), "QGroundControl");
    EXPECT_EQ(root.GetInteger("mission/version"), 2);
    EXPECT_EQ(root.GetInteger("mission/firmwareType"), 3);  // ArduPilot by default
    EXPECT_EQ(root.GetInteger("mission/vehicleType"), 2);
    EXPECT_DOUBLE_EQ(root.GetDouble("mission/cruiseSpeed"), 15);
    EXPECT_DOUBLE_EQ(root.GetDouble("mission/hoverSpeed"), 15);
    CPLJSONArray home = root.GetArray("mission/plannedHomePosition");
    ASSERT_EQ(home.Size(), 3);
    EXPECT_NEAR(home[0].ToDouble(), u.points[0].lat, 1e-7);
    EXPECT_NEAR(home[1].ToDouble(), u.points[0].lon, 1e-7);
    EXPECT_EQ(root.GetInteger("geoFence/version"), 2);
    EXPECT_EQ(root.GetArray("geoFence/polygons").Size(), 1);  // the no-fly zone
    EXPECT_FALSE(root.GetArray("geoFence/polygons")[0].GetBool("inclusion", true));
    EXPECT_EQ(root.GetArray("geoFence/polygons")[0].GetArray("polygon").Size(), 4);  // open ring
    EXPECT_EQ(root.GetInteger("rallyPoints/version"), 2);

    ASSERT_EQ(items.size(), u.points.size() + 3);
    EXPECT_EQ(items[0].command, 22);
    EXPECT_EQ(items[0].frame, 3);
    EXPECT_DOUBLE_EQ(items[0].p[6], 40);
    EXPECT_EQ(items[1].command, 178);
    EXPECT_DOUBLE_EQ(items[1].p[1], 15);
    // An open route (planned without the return): it lands at its last waypoint.
    EXPECT_EQ(items.back().command, 21);
    EXPECT_NEAR(items.back().p[4], u.points.back().lat, 1e-7);
    EXPECT_NEAR(items.back().p[5], u.points.back().lon, 1e-7);
    for (size_t i = 0; i < u.points.size(); ++i) {
      const Parsed& it = items[i + 2];
      const RoutePoint& p = u.points[i];
      EXPECT_EQ(it.command, 16);
      EXPECT_EQ(it.frame, 3);
      EXPECT_NEAR(it.p[4], p.lat, 1e-7) << i;
      EXPECT_NEAR(it.p[5], p.lon, 1e-7) << i;
      EXPECT_DOUBLE_EQ(it.p[6], 40);
      EXPECT_DOUBLE_EQ(it.p[0], p.kind == "transit" ? 0.0 : 3.5) << p.kind;
      EXPECT_TRUE(it.p4_null);  // yaw unset, as QGC writes it
    }
  }
}

TEST_F(GroundStationTest, PlanSingleUavPx4AndAltitude) {
  ExportOptions o;
  o.uav = 2;
  o.firmware = Firmware::Px4;
  o.altitude_m = 55;
  o.speed_mps = 9;
  const auto written = export_routes(routes, dir + "/two.plan", o);
  ASSERT_EQ(written, std::vector<std::string>{dir + "/two.plan"});
  CPLJSONObject root;
  const auto items = parse_plan_items(written[0], &root);
  EXPECT_EQ(root.GetInteger("mission/firmwareType"), 12);
  EXPECT_DOUBLE_EQ(root.GetDouble("mission/cruiseSpeed"), 9);
  EXPECT_DOUBLE_EQ(items[2].p[6], 55);
  EXPECT_NEAR(items[2].p[4], routes.uavs[1].points[0].lat, 1e-7);
  EXPECT_EQ(check_outputs(written[0]), 0);
}

TEST_F(GroundStationTest, UnknownUavIsAUsageError) {
  ExportOptions o;
  o.uav = 7;
  try {
    export_routes(routes, dir + "/x.plan", o);
    FAIL() << "no error";
  } catch (const Error& e) {
    EXPECT_EQ(e.code(), ExitCode::Usage);
    EXPECT_NE(std::string(e.what()).find("--uav 7"), std::string::npos);
  }
  EXPECT_TRUE(test::list_dir(dir).empty());
}

TEST_F(GroundStationTest, WaypointsRoundTripWithHomeOnRowZero) {
  ExportOptions o;
  const auto written = export_routes(routes, dir + "/m.waypoints", o);
  ASSERT_EQ(written.size(), 2u);
  for (size_t k = 0; k < 2; ++k) {
    std::string log;
    EXPECT_EQ(check_outputs(written[k], &log), 0) << log;
    EXPECT_EQ(log.find(": warning"), std::string::npos) << log;
    std::string header;
    const auto rows = parse_wpl(written[k], &header);
    const UavRoute& u = routes.uavs[k];
    EXPECT_EQ(header, "QGC WPL 110");
    ASSERT_EQ(rows.size(), u.points.size() + 4);  // home, takeoff, speed, waypoints, RTL
    for (size_t i = 0; i < rows.size(); ++i) {
      ASSERT_EQ(rows[i].size(), 12u) << i;
      EXPECT_EQ(std::stoi(rows[i][0]), static_cast<int>(i));
    }
    EXPECT_EQ(rows[0][1], "1");
    EXPECT_EQ(rows[0][2], "0");
    EXPECT_EQ(rows[0][3], "16");
    EXPECT_NEAR(std::stod(rows[0][8]), u.points[0].lat, 1e-7);
    EXPECT_EQ(rows[1][3], "22");
    EXPECT_EQ(rows[2][3], "178");
    EXPECT_EQ(rows.back()[3], "21");  // an open route lands at its last waypoint
    EXPECT_NEAR(std::stod(rows.back()[8]), u.points.back().lat, 1e-7);
    for (size_t i = 0; i < u.points.size(); ++i) {
      const auto& r = rows[i + 3];
      EXPECT_EQ(r[3], "16");
      EXPECT_EQ(r[2], "3");
      EXPECT_NEAR(std::stod(r[8]), u.points[i].lat, 1e-7);
      EXPECT_NEAR(std::stod(r[9]), u.points[i].lon, 1e-7);
      EXPECT_DOUBLE_EQ(std::stod(r[4]), u.points[i].kind == "transit" ? 0.0 : 2.0);
      EXPECT_DOUBLE_EQ(std::stod(r[10]), 40);
    }
  }
}

TEST_F(GroundStationTest, AmslAltitudesFollowTheDem) {
  // A DEM in EPSG:32618 rising 1 m per 10 m eastwards: z = 100 + (x - 779000) / 10.
  const std::string dem = dir + "/dem.tif";
  {
    GDALDriver* drv = GetGDALDriverManager()->GetDriverByName("GTiff");
    geo::DatasetPtr ds(drv->Create(dem.c_str(), 300, 300, 1, GDT_Float32, nullptr));
    double gt[6] = {779000, 10, 0, 2053000, 0, -10};
    ds->SetGeoTransform(gt);
    OGRSpatialReference s;
    s.importFromEPSG(32618);
    ds->SetSpatialRef(&s);
    std::vector<float> z(300 * 300);
    for (int r = 0; r < 300; ++r)
      for (int c = 0; c < 300; ++c) z[r * 300 + c] = 100.0f + (c + 0.5f);
    ASSERT_EQ(ds->GetRasterBand(1)->RasterIO(GF_Write, 0, 0, 300, 300, z.data(), 300, 300, GDT_Float32, 0, 0), CE_None);
  }
  ExportOptions o;
  o.amsl = true;
  o.dem_path = dem;
  o.uav = 1;
  const auto written = export_routes(routes, dir + "/amsl.plan", o);
  CPLJSONObject root;
  const auto items = parse_plan_items(written[0], &root);
  EXPECT_EQ(root.GetInteger("mission/globalPlanAltitudeMode"), 2);
  const auto& u = routes.uavs[0];
  for (size_t i = 0; i < u.points.size(); ++i) {
    const geo::XY xy = heat.grid.center(u.points[i].row, u.points[i].col);
    const double expected = 100 + (xy.x - 779000) / 10 + 40;
    EXPECT_EQ(items[i + 2].frame, 0);
    EXPECT_NEAR(items[i + 2].p[6], expected, 0.05) << i;
  }
  const double home = root.GetArray("mission/plannedHomePosition")[2].ToDouble();
  EXPECT_NEAR(home, 100 + (heat.grid.center(u.points[0].row, u.points[0].col).x - 779000) / 10, 0.05);
  std::string log;
  EXPECT_EQ(check_outputs(written[0], &log), 0) << log;
  EXPECT_EQ(log.find(": warning"), std::string::npos) << log;

  ExportOptions bad;
  bad.amsl = true;
  EXPECT_THROW(export_routes(routes, dir + "/nodem.plan", bad), Error);
  ExportOptions outside = o;
  RoutesDocument far = routes;
  for (auto& p : far.uavs[0].points) p.lon += 1.0;
  try {
    export_routes(far, dir + "/far.waypoints", outside);
    FAIL() << "no error";
  } catch (const Error& e) {
    EXPECT_EQ(e.code(), ExitCode::Data);
    EXPECT_NE(std::string(e.what()).find("outside the DEM"), std::string::npos) << e.what();
  }
  EXPECT_FALSE(test::file_exists(dir + "/far.waypoints"));
}

TEST_F(GroundStationTest, ExistingFilesAreNotOverwritten) {
  ExportOptions o;
  export_routes(routes, dir + "/m.plan", o);
  const std::string before = test::read_file(dir + "/m-uav1.plan");
  o.altitude_m = 99;
  EXPECT_THROW(export_routes(routes, dir + "/m.plan", o), Error);
  EXPECT_EQ(test::read_file(dir + "/m-uav1.plan"), before);
  o.overwrite = true;
  export_routes(routes, dir + "/m.plan", o);
  EXPECT_NE(test::read_file(dir + "/m-uav1.plan"), before);
}

// The real files written by QGroundControl / ArduPilot pass the checks our files pass;
// the broken ones fail them.
TEST(GroundStationSamples, RealFilesPassAndBrokenOnesFail) {
  for (const char* good : {"reference_uav1_coverage_qgc4.plan", "qgc_custom_geofence_home_base.plan"}) {
    std::string log;
    EXPECT_EQ(check_outputs(test::gcs_sample(good), &log), 0) << good << ": " << log;
  }
  for (const char* good : {"qgc_MissionPlanner.waypoints", "ardupilot_copter_mission_CHIAI.waypoints"}) {
    std::string log;
    EXPECT_EQ(check_outputs(test::gcs_sample(good), &log), 0) << good << ": " << log;
  }
  for (const char* bad : {"negative_broken.plan", "negative_bad.waypoints"}) {
    std::string log;
    EXPECT_NE(check_outputs(test::gcs_sample(bad), &log), 0) << bad << " passed: " << log;
  }
  // The legacy item encoding (4 params + coordinate) is refused on purpose.
  EXPECT_NE(check_outputs(test::gcs_sample("qgc_SectionTest_legacy_mission_v2.plan")), 0);
}

// How a mission ends: RTL only when the return was budgeted; land or loiter otherwise.
TEST_F(GroundStationTest, TheEndFollowsTheBudgetedReturn) {
  // Open routes: land by default, loiter on request, RTL refused and nothing written.
  ExportOptions o;
  o.uav = 1;
  o.end = MissionEnd::Loiter;
  export_routes(routes, dir + "/loiter.plan", o);
  auto items = parse_plan_items(dir + "/loiter.plan", nullptr);
  EXPECT_EQ(items.back().command, 17);
  EXPECT_DOUBLE_EQ(items.back().p[6], 40);
  EXPECT_NEAR(items.back().p[4], routes.uavs[0].points.back().lat, 1e-7);
  o.end = MissionEnd::Rtl;
  try {
    export_routes(routes, dir + "/rtl.plan", o);
    ADD_FAILURE() << "rtl on an open route was accepted";
  } catch (const Error& e) {
    EXPECT_EQ(e.code(), ExitCode::Usage);
    EXPECT_NE(e.message().find("--no-return"), std::string::npos) << e.message();
  }
  EXPECT_FALSE(test::file_exists(dir + "/rtl.plan"));
  // A route that returns to its launch with the return budgeted: RTL by default, land on request.
  RoutesDocument closed = routes;
  closed.return_to_launch = true;
  RoutePoint home = closed.uavs[0].points.front();
  home.kind = "transit";
  home.reward = 0;
  home.seq = int(closed.uavs[0].points.size());
  closed.uavs[0].points.push_back(home);
  o.end.reset();
  export_routes(closed, dir + "/closed.waypoints", o);
  const std::string wpl = test::read_file(dir + "/closed.waypoints");
  EXPECT_NE(wpl.find("\t0\t2\t20\t"), std::string::npos) << wpl;
  o.end = MissionEnd::Land;
  export_routes(closed, dir + "/closed-land.plan", o);
  EXPECT_EQ(parse_plan_items(dir + "/closed-land.plan", nullptr).back().command, 21);
  // UAV 2 did not come home: still open, RTL still refused for it.
  o.uav = 2;
  o.end = MissionEnd::Rtl;
  EXPECT_THROW(export_routes(closed, dir + "/u2.plan", o), Error);
}

TEST_F(GroundStationTest, CameraTriggersAtLaunchAndCoverWaypoints) {
  ExportOptions o;
  o.uav = 1;
  o.camera_trigger = true;
  export_routes(routes, dir + "/camera.plan", o);
  const auto items = parse_plan_items(dir + "/camera.plan", nullptr);
  int shots = 0;
  for (size_t i = 0; i < items.size(); ++i)
    if (items[i].command == 2000) {
      ++shots;
      EXPECT_EQ(items[i].frame, 2);          // no position
      EXPECT_EQ(items[i - 1].command, 16);   // right after its waypoint, during the hold
      EXPECT_GT(items[i - 1].p[0], 0);       // which is a hover, not a transit
      EXPECT_DOUBLE_EQ(items[i].p[2], 1);    // one image
    }
  EXPECT_EQ(shots, routes.uavs[0].covered_cells);
  std::string log;
  EXPECT_EQ(check_outputs(dir + "/camera.plan", &log), 0) << log;
  // The same items in the .waypoints.
  export_routes(routes, dir + "/camera.waypoints", o);
  const std::string wpl = test::read_file(dir + "/camera.waypoints");
  size_t n = 0;
  for (size_t at = wpl.find("\t2000\t"); at != std::string::npos; at = wpl.find("\t2000\t", at + 1)) ++n;
  EXPECT_EQ(int(n), routes.uavs[0].covered_cells);
}

// Our reader-side expectations hold on the reference plan too: 7 params, lat/lon in 5-6.
TEST(GroundStationSamples, ReferencePlanHasTheShapeWeWrite) {
  CPLJSONObject root;
  const auto items = parse_plan_items(test::gcs_sample("reference_uav1_coverage_qgc4.plan"), &root);
  ASSERT_GE(items.size(), 4u);
  EXPECT_EQ(items.front().command, 22);
  EXPECT_EQ(items[1].command, 178);
  EXPECT_EQ(items.back().command, 20);
  EXPECT_EQ(items[3].p[0], 2);  // hold time in param 1
}

}  // namespace
