// Litchi mission CSV (`export -of litchi`): Litchi's header, one row per waypoint with the
// .plan's coordinates and altitudes (relative to the take-off point), the hold and photo
// actions, and altitudes outside Litchi's -200..500 m refused with nothing written.
#include <cpl_json.h>
#include <gtest/gtest.h>

#include <fstream>
#include <sstream>

#include "core/Error.hpp"
#include "export/Export.hpp"
#include "export/Writers.hpp"
#include "geo/Gdal.hpp"
#include "support/Exports.hpp"
#include "support/TestSupport.hpp"

using namespace heatcover;
using namespace heatcover::out;

namespace {

std::vector<std::vector<std::string>> read_csv(const std::string& path) {
  std::ifstream in(path);
  std::vector<std::vector<std::string>> rows;
  std::string line;
  while (std::getline(in, line)) {
    std::vector<std::string> f;
    std::stringstream ss(line);
    std::string cell;
    while (std::getline(ss, cell, ',')) f.push_back(cell);
    rows.push_back(f);
  }
  return rows;
}

class LitchiTest : public ::testing::Test {
 protected:
  void SetUp() override {
    geo::init_gdal();
    routes = test::sample_routes(test::sample_heat(), 2);
    dir = test::temp_dir("litchi");
  }
  RoutesDocument routes;
  std::string dir;
};

TEST_F(LitchiTest, HeaderAndRowsMatchThePlan) {
  ExportOptions o;
  o.camera_trigger = true;
  const auto csv = export_routes(routes, dir + "/mission.csv", o);
  const auto plan = export_routes(routes, dir + "/mission.plan", o);
  ASSERT_EQ(csv, (std::vector<std::string>{dir + "/mission-uav1.csv", dir + "/mission-uav2.csv"}));
  std::vector<std::string> header = {"latitude", "longitude", "altitude(m)", "heading(deg)", "curvesize(m)",
                                     "rotationdir", "gimbalmode", "gimbalpitchangle"};
  for (int i = 1; i <= 15; ++i) header.push_back("actiontype" + std::to_string(i)), header.push_back("actionparam" + std::to_string(i));
  for (const char* h : {"altitudemode", "speed(m/s)", "poi_latitude", "poi_longitude", "poi_altitude(m)", "poi_altitudemode",
                        "photo_timeinterval", "photo_distinterval"})
    header.push_back(h);
  for (size_t k = 0; k < 2; ++k) {
    const auto rows = read_csv(csv[k]);
    ASSERT_FALSE(rows.empty());
    EXPECT_EQ(rows[0], header);
    CPLJSONDocument doc;
    ASSERT_TRUE(doc.Load(plan[k]));
    std::vector<CPLJSONArray> wp;
    for (const auto& item : doc.GetRoot().GetArray("mission/items"))
      if (item.GetInteger("command") == 16) wp.push_back(item.GetArray("params"));
    ASSERT_EQ(rows.size(), wp.size() + 1);
    const auto& pts = routes.uavs[k].points;
    for (size_t i = 0; i < wp.size(); ++i) {
      const auto& r = rows[i + 1];
      ASSERT_EQ(r.size(), header.size()) << i;
      EXPECT_NEAR(std::stod(r[0]), wp[i][4].ToDouble(), 1e-8) << i;
      EXPECT_NEAR(std::stod(r[1]), wp[i][5].ToDouble(), 1e-8) << i;
      const double alt = std::stod(r[2]);
      EXPECT_DOUBLE_EQ(alt, wp[i][6].ToDouble()) << i;
      EXPECT_GE(alt, -200);
      EXPECT_LE(alt, 500);
      const double heading = std::stod(r[3]);
      EXPECT_GE(heading, 0);
      EXPECT_LT(heading, 360);
      EXPECT_EQ(r[38], "0");  // altitudemode: relative to the take-off point
      EXPECT_DOUBLE_EQ(std::stod(r[39]), 15);
      // Actions: a photo (1) and a hold of --hover in ms (0) on launch and cover waypoints.
      if (pts[i].kind == "transit") {
        EXPECT_EQ(r[8], "-1") << i;
      } else {
        EXPECT_EQ(r[8], "1") << i;
        EXPECT_EQ(r[10], "0") << i;
        EXPECT_EQ(r[11], "2000") << i;
      }
    }
  }
}

TEST_F(LitchiTest, AltitudesOutsideLitchisRangeAreRefusedAndNothingIsWritten) {
  ExportOptions o;
  o.altitude_m = 600;
  try {
    export_routes(routes, dir + "/high.csv", o);
    FAIL() << "no error";
  } catch (const Error& e) {
    EXPECT_EQ(e.code(), ExitCode::Data);
    EXPECT_NE(std::string(e.what()).find("outside Litchi's -200..500 m"), std::string::npos) << e.what();
  }
  EXPECT_TRUE(test::list_dir(dir).empty());
  EXPECT_EQ(litchi_header().substr(0, 30), "latitude,longitude,altitude(m)");
}

}  // namespace
