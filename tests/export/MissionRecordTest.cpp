// The mission record: opened with the sqlite3 client (the waypoint rewards sum to the
// mission's R), with ogrinfo and GDAL's GeoPackage validator; two appends give two
// missions; a SIGKILL in the middle of an append leaves a valid database without a
// half-written mission.
#include <gtest/gtest.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <cstdlib>
#include <filesystem>
#include <thread>

#include "support/Exports.hpp"
#include "core/Error.hpp"
#include "core/Version.hpp"
#include "export/MissionRecord.hpp"
#include "export/Sha256.hpp"
#include "geo/Gdal.hpp"
#include "support/TestSupport.hpp"

using namespace heatcover;
using namespace heatcover::out;

namespace {

const char* kValidator = "/usr/lib/python3/dist-packages/osgeo_utils/samples/validate_gpkg.py";

std::string sql(const std::string& db, const std::string& query) {
  const auto r = test::run_shell("sqlite3 -batch -noheader " + test::shell_quote(db) + " " + test::shell_quote(query));
  EXPECT_EQ(r.exit_code, 0) << query << ": " << r.err;
  std::string out = r.out;
  while (!out.empty() && (out.back() == '\n' || out.back() == '\r')) out.pop_back();
  return out;
}

class MissionRecordTest : public ::testing::Test {
 protected:
  void SetUp() override {
    geo::init_gdal();
    dir = test::temp_dir("record");
    heat = test::sample_heat();
    geo::HeatWriteOptions ho;
    geo::write_heat_raster(heat, dir + "/heat.tif", ho);
    record.command_line = {"heatcover", "plan", dir + "/heat.tif", "--uavs", "2", "--record", "m.sqlite"};
    record.options_json = R"({"plan":{"uavs":2,"algorithm":"svrec"}})";
    record.inputs.push_back(describe_input(dir + "/heat.tif", "heat"));
    record.grid_crs_wkt = heat.grid.crs_wkt;
    record.cell_size_m = 40;
    record.routes = test::sample_routes(heat, 2);
    record.cells = cells_from_heat(heat, record.routes, false);
    path = dir + "/mission.sqlite";
  }
  std::string dir, path;
  geo::HeatRaster heat;
  MissionRecord record;
};

TEST_F(MissionRecordTest, Sha256MatchesSha256sum) {
  const auto r = test::run_shell("sha256sum " + test::shell_quote(dir + "/heat.tif"));
  ASSERT_EQ(r.exit_code, 0);
  EXPECT_EQ(record.inputs[0].sha256, r.out.substr(0, 64));
  EXPECT_EQ(record.inputs[0].size_bytes, static_cast<long long>(std::filesystem::file_size(dir + "/heat.tif")));
  EXPECT_EQ(sha256_bytes("abc"), "ba7816bf8f01cfea414140de5dae2223b00361a396177a9cb410ff61f20015ad");
}

TEST_F(MissionRecordTest, TwoAppendsGiveTwoMissionsReadableBySqlite3) {
  EXPECT_EQ(append_mission(path, record), 1);
  MissionRecord second = record;
  second.routes = test::sample_routes(heat, 3);
  second.cells = cells_from_heat(heat, second.routes, false);
  EXPECT_EQ(append_mission(path, second), 2);

  EXPECT_EQ(sql(path, "SELECT COUNT(*) FROM mission"), "2");
  EXPECT_EQ(sql(path, "SELECT value FROM heatcover_meta WHERE key='schema_version'"), "2");
  EXPECT_EQ(sql(path, "PRAGMA application_id"), "1196444487");  // 'GPKG'
  EXPECT_EQ(sql(path, "PRAGMA integrity_check"), "ok");
  // The sum of waypoint rewards equals each mission's R.
  for (int id : {1, 2}) {
    const std::string m = std::to_string(id);
    const double r = std::stod(sql(path, "SELECT total_reward FROM mission WHERE id=" + m));
    const double sum = std::stod(sql(path, "SELECT SUM(reward) FROM waypoint WHERE mission=" + m));
    EXPECT_NEAR(sum, r, 1e-9);
    EXPECT_GT(r, 0);
  }
  EXPECT_NEAR(std::stod(sql(path, "SELECT total_reward FROM mission WHERE id=1")), record.routes.total_reward, 1e-9);
  EXPECT_EQ(sql(path, "SELECT COUNT(*) FROM uav WHERE mission=2"), "3");
  EXPECT_EQ(sql(path, "SELECT COUNT(*) FROM cell WHERE mission=1"), std::to_string(record.cells.size()));
  // Which UAV flew where: launch point of UAV 2 of mission 1.
  const std::string launch = sql(path, "SELECT printf('%.7f,%.7f', launch_lon, launch_lat) FROM uav WHERE mission=1 AND uav=2");
  char expect[64];
  std::snprintf(expect, sizeof expect, "%.7f,%.7f", record.routes.uavs[1].points[0].lon,
                record.routes.uavs[1].points[0].lat);
  EXPECT_EQ(launch, expect);
  // From which input (by SHA-256).
  EXPECT_EQ(sql(path, "SELECT mission FROM input WHERE sha256='" + record.inputs[0].sha256 + "' ORDER BY mission"), "1\n2");
  // Covered cells per UAV agree with the routes.
  EXPECT_EQ(sql(path, "SELECT COUNT(*) FROM cell WHERE mission=1 AND covered_by=1"),
            std::to_string(record.routes.uavs[0].covered_cells));
  EXPECT_EQ(sql(path, "SELECT json_extract(command_line, '$[1]') FROM mission WHERE id=1"), "plan");
  // Which heatcover recorded each mission: this build's release and commit.
  EXPECT_EQ(sql(path, "SELECT DISTINCT heatcover_version FROM mission"), version_string());
}

TEST_F(MissionRecordTest, IsAValidGeoPackage) {
  append_mission(path, record);
  append_mission(path, record);
  const auto info = test::run_shell("ogrinfo -ro -so " + test::shell_quote(path));
  ASSERT_EQ(info.exit_code, 0) << info.err;
  for (const char* layer : {"mission", "uav", "waypoint", "cell", "input"})
    EXPECT_NE(info.out.find(layer), std::string::npos) << info.out;
  const auto features = test::run_shell("ogrinfo -ro -so " + test::shell_quote(path) + " waypoint");
  EXPECT_NE(features.out.find("Feature Count: " + std::to_string(2 * (record.routes.uavs[0].points.size() +
                                                                      record.routes.uavs[1].points.size()))),
            std::string::npos)
      << features.out;
  ASSERT_TRUE(test::file_exists(kValidator)) << "python3-gdal's validate_gpkg.py is missing";
  // The validator's only complaint about mission.sqlite is the name (GeoPackage Req 3
  // wants .gpkg); the same bytes under a .gpkg name pass every requirement.
  const auto v = test::run_shell("/usr/bin/python3 " + std::string(kValidator) + " -k " + test::shell_quote(path));
  EXPECT_EQ(v.out, "Req 3: filename extension isn't .gpkg'\n") << v.out << v.err;
  std::filesystem::copy_file(path, dir + "/copy.gpkg");
  const auto strict = test::run_shell("/usr/bin/python3 " + std::string(kValidator) + " --warning-as-error " +
                                      test::shell_quote(dir + "/copy.gpkg"));
  EXPECT_EQ(strict.exit_code, 0) << strict.out << strict.err;
  // check-outputs reads .sqlite through ogrinfo; a .gpkg also through the validator.
  std::string log;
  EXPECT_EQ(test::check_outputs(path, &log), 0) << log;
  EXPECT_EQ(test::check_outputs(dir + "/copy.gpkg", &log), 0) << log;
}

TEST_F(MissionRecordTest, ListAndShow) {
  append_mission(path, record);
  append_mission(path, record);
  const auto list = list_missions(path);
  ASSERT_EQ(list.size(), 2u);
  EXPECT_EQ(list[1].id, 2);
  EXPECT_EQ(list[0].algorithm, "svrec");
  EXPECT_EQ(list[0].uav_count, 2);
  EXPECT_NEAR(list[0].total_reward, record.routes.total_reward, 1e-9);
  const std::string json = mission_json(path, 2, true);
  EXPECT_NE(json.find("\"sha256\": \"" + record.inputs[0].sha256 + "\""), std::string::npos) << json.substr(0, 500);
  EXPECT_NE(json.find("\"waypoints\""), std::string::npos);
  try {
    mission_json(path, 9, false);
    FAIL();
  } catch (const Error& e) {
    EXPECT_EQ(e.code(), ExitCode::Data);
  }
}

TEST_F(MissionRecordTest, RefusesAFileThatIsNotARecord) {
  const std::string other = dir + "/other.sqlite";
  test::run_shell("sqlite3 " + test::shell_quote(other) + " 'CREATE TABLE t(a)'");
  try {
    append_mission(other, record);
    FAIL();
  } catch (const Error& e) {
    EXPECT_EQ(e.code(), ExitCode::Data);
    EXPECT_NE(std::string(e.what()).find(other), std::string::npos);
  }
  EXPECT_EQ(sql(other, "SELECT COUNT(*) FROM sqlite_master"), "1");
}

// Kill the writer at several moments during an append of a large mission: the database
// stays valid, holds no partial mission, and the next append works.
TEST_F(MissionRecordTest, SurvivesSigkillDuringAppend) {
  append_mission(path, record);  // one complete mission first
  // A big mission: 300 x 300 cells, so that the append takes long enough to be interrupted.
  const geo::HeatRaster big = test::sample_heat(300, 300);
  MissionRecord large = record;
  large.cells = cells_from_heat(big, record.routes, false);
  int interrupted = 0;
  // Each kill lands a while after the append's transaction has opened (its journal file
  // exists): waiting for that instead of a fixed delay keeps the test independent of the
  // machine's speed.
  for (int delay_ms : {0, 30, 120}) {
    const pid_t pid = fork();
    ASSERT_GE(pid, 0);
    if (pid == 0) {
      try {
        append_mission(path, large);
      } catch (...) {
        _exit(3);
      }
      _exit(0);
    }
    int status = 0;
    bool exited = false, journal = false;
    while (!exited && !journal) {
      journal = test::file_exists(path + "-journal") || test::file_exists(path + "-wal");
      exited = waitpid(pid, &status, WNOHANG) == pid;
      if (!exited && !journal) std::this_thread::sleep_for(std::chrono::microseconds(200));
    }
    if (journal) std::this_thread::sleep_for(std::chrono::milliseconds(delay_ms));
    journal = test::file_exists(path + "-journal") || test::file_exists(path + "-wal");
    if (!exited) {
      kill(pid, SIGKILL);
      waitpid(pid, &status, 0);
    }
    const bool killed = WIFSIGNALED(status);
    if (killed && journal) ++interrupted;
    EXPECT_EQ(sql(path, "PRAGMA integrity_check"), "ok");
    // Every mission present is complete: its waypoint rewards sum to its R, cells all there.
    const int missions = std::stoi(sql(path, "SELECT COUNT(*) FROM mission"));
    EXPECT_GE(missions, 1);
    EXPECT_EQ(sql(path, "SELECT COUNT(*) FROM mission m WHERE abs((SELECT SUM(reward) FROM waypoint w WHERE "
                        "w.mission=m.id) - m.total_reward) > 1e-6"),
              "0");
    EXPECT_EQ(sql(path, "SELECT COUNT(*) FROM mission m WHERE m.cell_count != (SELECT COUNT(*) FROM cell c WHERE "
                        "c.mission=m.id)"),
              "0");
    EXPECT_EQ(sql(path, "SELECT COUNT(*) FROM cell WHERE mission NOT IN (SELECT id FROM mission)"), "0");
  }
  EXPECT_GE(interrupted, 1) << "no kill landed inside a transaction; make the mission larger";
  const long long next = append_mission(path, record);
  EXPECT_GE(next, 2);
  EXPECT_EQ(sql(path, "PRAGMA integrity_check"), "ok");
  std::filesystem::copy_file(path, dir + "/after-kill.gpkg");
  const auto v = test::run_shell("/usr/bin/python3 " + std::string(kValidator) + " " +
                                 test::shell_quote(dir + "/after-kill.gpkg"));
  EXPECT_EQ(v.exit_code, 0) << v.out << v.err;
}

}  // namespace

TEST_F(MissionRecordTest, CarriesQgisDefaultStylesForEveryLayer) {
  ASSERT_EQ(append_mission(path, record), 1);
  EXPECT_EQ(sql(path, "SELECT group_concat(f_table_name || ':' || useAsDefault, ' ') FROM layer_styles"),
            "uav:1 waypoint:1 cell:1 mission_1_routes:1 mission_1_waypoints:1 mission_1_cells:1");
  EXPECT_EQ(sql(path, "SELECT data_type FROM gpkg_contents WHERE table_name = 'layer_styles'"), "attributes");
  // A record written before styles existed gets them with its next mission.
  ASSERT_EQ(test::run_shell("sqlite3 " + test::shell_quote(path) +
                            " \"DROP TABLE layer_styles; DELETE FROM gpkg_contents WHERE table_name = 'layer_styles';"
                            " DELETE FROM gpkg_ogr_contents WHERE table_name = 'layer_styles'\"")
                .exit_code,
            0);
  ASSERT_EQ(append_mission(path, record), 2);
  EXPECT_EQ(sql(path, "SELECT group_concat(f_table_name, ' ') FROM layer_styles"),
            "uav waypoint cell mission_2_routes mission_2_waypoints mission_2_cells");
}
