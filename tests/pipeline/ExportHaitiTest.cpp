// Integration on the bundled Haiti scene: classify -> plan -> export every format, render and
// record; every output passes check-outputs, the ground-station files match routes.geojson.
#include <gtest/gtest.h>

#include <filesystem>

#include "support/Exports.hpp"
#include "export/RoutesGeoJson.hpp"
#include "support/HaitiFixture.hpp"
#include "support/TestSupport.hpp"

using namespace heatcover;
using test::run_heatcover;

namespace {

TEST(ExportHaiti, EveryOutputOfARealScenePassesTheChecks) {
  const std::string dir = test::temp_dir("haiti-export");
  // The sample's heat raster, classified once per build (support/HaitiFixture.hpp).
  std::filesystem::copy_file(test::haiti().heat, dir + "/heat.tif");
  // A fixed amount of optimiser work (the same routes on every machine), not the default 2 s.
  auto r = run_heatcover({"plan", dir + "/heat.tif", "--uavs", "6", "--endurance", "3km", "--iterations", "300", "-o",
                          dir + "/routes.geojson", "-q"});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  std::vector<std::string> files;
  for (const char* ext : {"kml", "gpx", "gpkg", "plan", "waypoints"}) {
    r = run_heatcover({"export", dir + "/routes.geojson", "-o", dir + "/haiti." + ext, "--heat", dir + "/heat.tif", "-q"});
    ASSERT_EQ(r.exit_code, 0) << ext << ": " << r.err;
  }
  r = run_heatcover({"render", dir + "/heat.tif", dir + "/routes.geojson", "-o", dir + "/quicklook.png", "-q"});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  r = run_heatcover({"missions", dir + "/mission.gpkg", "--add", dir + "/routes.geojson", "--heat", dir + "/heat.tif", "-q"});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  for (const auto& f : test::list_dir(dir)) {
    if (f == "quicklook.png" || f == "heat.tif.aux.xml") continue;
    std::string log;
    EXPECT_EQ(test::check_outputs(dir + "/" + f, &log), 0) << f << ": " << log;
  }
  const out::RoutesDocument doc = out::read_routes_geojson(dir + "/routes.geojson");
  ASSERT_EQ(doc.uavs.size(), 6u);
  for (const auto& u : doc.uavs)
    EXPECT_TRUE(test::file_exists(dir + "/haiti-uav" + std::to_string(u.uav) + ".plan"));
  // The record's R is the routes' R, and the waypoint rewards sum to it.
  const auto s = test::run_shell("sqlite3 " + test::shell_quote(dir + "/mission.gpkg") +
                                 " \"SELECT printf('%.6f %.6f', m.total_reward, (SELECT SUM(reward) FROM waypoint w WHERE w.mission = m.id)) FROM mission m\"");
  char expect[64];
  std::snprintf(expect, sizeof expect, "%.6f %.6f\n", doc.total_reward, doc.total_reward);
  EXPECT_EQ(s.out, expect);
}

}  // namespace
