// DJI WPML KMZ (`export -of dji`): each file opened by an independent client
// (tests/tools/read_kmz.py: python zipfile + xml.etree), the specification's required
// elements present, indices 0..n-1, coordinates and heights equal to the .plan's, the
// finish action from --end, photos with --camera, the aircraft table, bad options refused
// with nothing written.
#include <cpl_json.h>
#include <gdal_priv.h>
#include <gtest/gtest.h>

#include <map>
#include <sstream>

#include "core/Error.hpp"
#include "export/Dji.hpp"
#include "export/Export.hpp"
#include "geo/Gdal.hpp"
#include "support/Exports.hpp"
#include "support/TestSupport.hpp"

using namespace heatcover;
using namespace heatcover::out;

namespace {

struct Wp {
  int index;
  double lon, lat, height;
};

struct Kmz {
  int exit_code = 0;
  std::vector<std::string> missing;
  std::map<std::string, std::string> config, folder, tpl_folder;
  std::vector<Wp> wp, tpl;
  std::vector<std::vector<std::string>> actions;  // index, trigger, func, param
  std::string entries, raw;
};

Kmz read_kmz(const std::string& path) {
  const auto r = test::run_shell("python3 " + test::shell_quote(std::string(HEATCOVER_SOURCE_DIR) + "/tests/tools/read_kmz.py") +
                                 " " + test::shell_quote(path));
  Kmz k;
  k.exit_code = r.exit_code;
  k.raw = r.out + r.err;
  std::istringstream in(r.out);
  std::string line;
  while (std::getline(in, line)) {
    std::istringstream ls(line);
    std::string tag;
    ls >> tag;
    if (tag == "missing") {
      k.missing.push_back(line);
    } else if (tag == "config" || tag == "folder" || tag == "template") {
      std::string name, value;
      ls >> name >> value;
      (tag == "config" ? k.config : tag == "folder" ? k.folder : k.tpl_folder)[name] = value;
    } else if (tag == "wp" || tag == "tpl") {
      Wp w{};
      ls >> w.index >> w.lon >> w.lat >> w.height;
      (tag == "wp" ? k.wp : k.tpl).push_back(w);
    } else if (tag == "action") {
      std::vector<std::string> a(4);
      ls >> a[0] >> a[1] >> a[2] >> a[3];
      k.actions.push_back(a);
    } else if (tag == "entries") {
      k.entries = line.substr(8);
    }
  }
  return k;
}

// The .plan's NAV_WAYPOINT items: lat, lon, altitude.
std::vector<std::array<double, 3>> plan_waypoints(const std::string& path, double* home_alt = nullptr) {
  CPLJSONDocument doc;
  EXPECT_TRUE(doc.Load(path));
  std::vector<std::array<double, 3>> out;
  for (const auto& item : doc.GetRoot().GetArray("mission/items"))
    if (item.GetInteger("command") == 16) {
      const CPLJSONArray p = item.GetArray("params");
      out.push_back({p[4].ToDouble(), p[5].ToDouble(), p[6].ToDouble()});
    }
  if (home_alt) *home_alt = doc.GetRoot().GetArray("mission/plannedHomePosition")[2].ToDouble();
  return out;
}

class DjiWpmlTest : public ::testing::Test {
 protected:
  void SetUp() override {
    geo::init_gdal();
    heat = test::sample_heat();
    routes = test::sample_routes(heat, 2);
    dir = test::temp_dir("dji");
  }
  // UAV k's route closed at its launch, planned with the return (the quick start's kind).
  void close_routes() {
    routes.return_to_launch = true;
    for (auto& u : routes.uavs) {
      RoutePoint back = u.points.front();
      back.kind = "transit";
      back.seq = static_cast<int>(u.points.size());
      u.points.push_back(back);
    }
  }
  void expect_same_as_plan(const Kmz& k, const std::string& plan, double home_alt_offset = 0) {
    EXPECT_EQ(k.exit_code, 0) << k.raw;
    EXPECT_TRUE(k.missing.empty()) << k.raw;
    double home = 0;
    const auto p = plan_waypoints(plan, &home);
    ASSERT_EQ(k.wp.size(), p.size());
    ASSERT_EQ(k.tpl.size(), p.size());
    for (size_t i = 0; i < p.size(); ++i) {
      EXPECT_EQ(k.wp[i].index, static_cast<int>(i));
      EXPECT_EQ(k.tpl[i].index, static_cast<int>(i));
      EXPECT_NEAR(k.wp[i].lat, p[i][0], 1e-8) << i;
      EXPECT_NEAR(k.wp[i].lon, p[i][1], 1e-8) << i;
      EXPECT_NEAR(k.tpl[i].lat, p[i][0], 1e-8) << i;
      EXPECT_DOUBLE_EQ(k.wp[i].height, std::round((p[i][2] - home_alt_offset * home) * 100) / 100) << i;
      EXPECT_DOUBLE_EQ(k.tpl[i].height, k.wp[i].height) << i;
    }
  }
  geo::HeatRaster heat;
  RoutesDocument routes;
  std::string dir;
};

TEST_F(DjiWpmlTest, EveryUavsKmzHoldsThePlansWaypointsAndGoesHome) {
  close_routes();
  ExportOptions o;
  const auto kmz = export_routes(routes, dir + "/mission.kmz", o);
  ASSERT_EQ(kmz, (std::vector<std::string>{dir + "/mission-uav1.kmz", dir + "/mission-uav2.kmz"}));
  const auto plan = export_routes(routes, dir + "/mission.plan", o);
  for (size_t k = 0; k < 2; ++k) {
    const Kmz f = read_kmz(kmz[k]);
    EXPECT_EQ(f.entries, "wpmz/template.kml wpmz/waylines.wpml");
    expect_same_as_plan(f, plan[k]);
    EXPECT_EQ(f.config.at("finishAction"), "goHome");
    EXPECT_EQ(f.config.at("exitOnRCLost"), "executeLostAction");
    EXPECT_EQ(f.config.at("executeRCLostAction"), "goBack");
    EXPECT_EQ(f.config.at("droneEnumValue"), "77");  // default: Mavic 3 Thermal, DJI Pilot 2
    EXPECT_EQ(f.config.at("droneSubEnumValue"), "1");
    EXPECT_EQ(f.config.at("payloadEnumValue"), "67");
    EXPECT_EQ(f.folder.at("executeHeightMode"), "relativeToStartPoint");
    EXPECT_EQ(f.folder.at("autoFlightSpeed"), "15");
    // The hold of launch and cover waypoints is a hover action; transit waypoints have none.
    size_t hovers = 0;
    for (const auto& a : f.actions) hovers += a[2] == "hover" && a[3] == "2";
    size_t held = 0;
    for (const auto& p : routes.uavs[k].points) held += p.kind != "transit";
    EXPECT_EQ(hovers, held);
  }
}

TEST_F(DjiWpmlTest, OpenRoutesLandOrHoverAndTheCameraPhotographsEveryCoverWaypoint) {
  ExportOptions o;
  o.uav = 1;
  o.camera_trigger = true;
  o.dji_drone = "m30t";
  const auto kmz = export_routes(routes, dir + "/one.kmz", o);
  const Kmz f = read_kmz(kmz.at(0));
  expect_same_as_plan(f, export_routes(routes, dir + "/one.plan", o).at(0));
  EXPECT_EQ(f.config.at("finishAction"), "autoLand");  // --end land is the default of open routes
  EXPECT_EQ(f.config.at("droneEnumValue"), "67");
  EXPECT_EQ(f.config.at("droneSubEnumValue"), "1");
  EXPECT_EQ(f.config.at("payloadEnumValue"), "53");
  EXPECT_EQ(f.tpl_folder.at("templateType"), "waypoint");
  EXPECT_EQ(f.tpl_folder.at("heightMode"), "relativeToStartPoint");
  EXPECT_EQ(f.tpl_folder.at("imageFormat"), "wide,ir");  // the M30T's thermal camera keeps both images
  std::vector<std::string> photographed;
  for (const auto& a : f.actions)
    if (a[2] == "takePhoto") photographed.push_back(a[0]);
  std::vector<std::string> expected;
  const auto& pts = routes.uavs[0].points;
  for (size_t i = 0; i < pts.size(); ++i)
    if (pts[i].kind != "transit") expected.push_back(std::to_string(i));
  EXPECT_EQ(photographed, expected);
  o.end = MissionEnd::Loiter;
  EXPECT_EQ(read_kmz(export_routes(routes, dir + "/loiter.kmz", o).at(0)).config.at("finishAction"), "noAction");
}

TEST_F(DjiWpmlTest, AmslHeightsAreThePlansRelativeToTheTakeOffPoint) {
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
      for (int c = 0; c < 300; ++c) z[r * 300 + c] = 100.0f + c * 0.7f;
    ASSERT_EQ(ds->GetRasterBand(1)->RasterIO(GF_Write, 0, 0, 300, 300, z.data(), 300, 300, GDT_Float32, 0, 0), CE_None);
  }
  ExportOptions o;
  o.amsl = true;
  o.dem_path = dem;
  o.uav = 2;
  const Kmz f = read_kmz(export_routes(routes, dir + "/terrain.kmz", o).at(0));
  expect_same_as_plan(f, export_routes(routes, dir + "/terrain.plan", o).at(0), 1.0);
  EXPECT_DOUBLE_EQ(f.wp.front().height, 40);  // the take-off point's own altitude above itself
  EXPECT_NE(f.wp.back().height, 40);         // the terrain rises eastwards
}

TEST_F(DjiWpmlTest, DjiFlyProfileWritesTheMini4WithoutPayload) {
  ExportOptions o;
  o.uav = 1;
  o.dji_app = "fly";
  const Kmz f = read_kmz(export_routes(routes, dir + "/fly.kmz", o).at(0));
  EXPECT_EQ(f.exit_code, 0) << f.raw;
  EXPECT_EQ(f.config.at("droneEnumValue"), "68");
  EXPECT_EQ(f.config.count("payloadEnumValue"), 0u);
  EXPECT_EQ(f.tpl_folder.count("imageFormat"), 0u);
  const DjiProfile p = dji_profile(o);
  EXPECT_EQ(p.drone->name, "mini4");
  EXPECT_EQ(p.app, DjiApp::Fly);
  // Every listed aircraft resolves to its own app.
  for (const auto& d : dji_drones()) {
    ExportOptions each;
    each.dji_drone = d.name;
    EXPECT_EQ(dji_profile(each).drone, &d);
    EXPECT_EQ(dji_profile(each).app, d.app);
  }
}

TEST_F(DjiWpmlTest, BadOptionsAreOneLineUsageErrorsAndWriteNothing) {
  auto code = [&](ExportOptions o, const std::string& needle) {
    try {
      export_routes(routes, dir + "/bad.kmz", o);
    } catch (const Error& e) {
      const std::string what = e.what();
      EXPECT_NE(what.find(needle), std::string::npos) << what;
      EXPECT_EQ(what.find('\n'), std::string::npos) << what;
      return e.code();
    }
    return ExitCode::Ok;
  };
  ExportOptions unknown;
  unknown.dji_drone = "phantom9";
  EXPECT_EQ(code(unknown, "--dji-drone 'phantom9': unknown aircraft (m30, m30t"), ExitCode::Usage);
  ExportOptions one;
  one.max_waypoints = 1;
  EXPECT_EQ(code(one, "--max-waypoints must be 2 or more"), ExitCode::Usage);
  ExportOptions mismatch;
  mismatch.dji_drone = "mini4";
  mismatch.dji_app = "pilot2";
  EXPECT_EQ(code(mismatch, "flies with DJI Fly, not DJI Pilot 2"), ExitCode::Usage);
  ExportOptions app;
  app.dji_app = "go4";
  EXPECT_EQ(code(app, "--dji-app 'go4'"), ExitCode::Usage);
  EXPECT_TRUE(test::list_dir(dir).empty());
  // A ceiling on a format that has none is refused too.
  ExportOptions plan;
  plan.max_waypoints = 50;
  EXPECT_THROW(export_routes(routes, dir + "/x.plan", plan), Error);
  EXPECT_TRUE(test::list_dir(dir).empty());
}

}  // namespace
