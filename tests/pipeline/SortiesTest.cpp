// plan --sorties K --turnaround T through the real binary: every sortie starts and ends at
// its launch cell within its budget, no cell is covered twice across sorties and UAVs
// (in routes.geojson and through the record with sqlite3), waypoint rewards add up to the
// reported R, eta_s rises across turnarounds, the first sorties keep the single-sortie
// plan's R, and the per-sortie ground-station files pass check-outputs. The routes are
// parsed here with GDAL's JSON reader, not with heatcover's.
#include <gtest/gtest.h>

#include <cpl_json.h>

#include <cmath>
#include <map>
#include <set>

#include "support/Exports.hpp"
#include "export/RoutesGeoJson.hpp"
#include "geo/Gdal.hpp"
#include "support/HaitiFixture.hpp"
#include "support/TestSupport.hpp"

using namespace heatcover;
using test::run_heatcover;

namespace {

struct Line {
  int uav = 0, sortie = 0;
  double length_m = 0, endurance_m = 0, start_s = 0, duration_s = 0, reward = 0;
  std::vector<int> row, col;
  std::vector<std::string> kind;
  std::vector<double> eta, reward_at, lon, lat;
};

struct Parsed {
  CPLJSONObject root;
  std::map<std::pair<int, int>, Line> lines;  // (uav, sortie)
};

Parsed parse(const std::string& path) {
  CPLJSONDocument doc;
  EXPECT_TRUE(doc.Load(path)) << path;
  Parsed p;
  p.root = doc.GetRoot();
  const CPLJSONArray features = p.root.GetArray("features");
  std::map<std::pair<int, int>, std::map<int, CPLJSONObject>> points;
  for (int i = 0; i < features.Size(); ++i) {
    const CPLJSONObject props = features[i].GetObj("properties");
    const std::string type = features[i].GetObj("geometry").GetString("type");
    EXPECT_TRUE(props.GetObj("sortie").IsValid()) << "feature " << i << " has no sortie";
    const std::pair<int, int> key{props.GetInteger("uav"), props.GetInteger("sortie")};
    if (type == "LineString") {
      Line& l = p.lines[key];
      l.uav = key.first, l.sortie = key.second;
      l.length_m = props.GetDouble("length_m");
      l.endurance_m = props.GetDouble("endurance_m");
      l.start_s = props.GetDouble("start_s");
      l.duration_s = props.GetDouble("duration_s");
      l.reward = props.GetDouble("reward");
    } else {
      points[key][props.GetInteger("seq")] = features[i];
    }
  }
  for (auto& [key, pts] : points) {
    Line& l = p.lines[key];
    for (const auto& [seq, f] : pts) {
      const CPLJSONObject props = f.GetObj("properties");
      l.row.push_back(props.GetInteger("row"));
      l.col.push_back(props.GetInteger("col"));
      l.kind.push_back(props.GetString("kind"));
      l.eta.push_back(props.GetDouble("eta_s"));
      l.reward_at.push_back(props.GetDouble("reward"));
      const CPLJSONArray xy = f.GetObj("geometry").GetArray("coordinates");
      l.lon.push_back(xy[0].ToDouble());
      l.lat.push_back(xy[1].ToDouble());
    }
  }
  return p;
}

double haversine_m(double lon1, double lat1, double lon2, double lat2) {
  const double k = M_PI / 180, R = 6371008.8;
  const double a = std::pow(std::sin((lat2 - lat1) * k / 2), 2) +
                   std::cos(lat1 * k) * std::cos(lat2 * k) * std::pow(std::sin((lon2 - lon1) * k / 2), 2);
  return 2 * R * std::asin(std::sqrt(a));
}

std::string sql(const std::string& db, const std::string& query) {
  const auto r = test::run_shell("sqlite3 -batch -noheader " + test::shell_quote(db) + " " + test::shell_quote(query));
  EXPECT_EQ(r.exit_code, 0) << r.err;
  std::string out = r.out;
  while (!out.empty() && (out.back() == '\n' || out.back() == '\r')) out.pop_back();
  return out;
}

// The invariants of a K-sortie plan; returns the R of the first sorties.
double check_sorties(const Parsed& p, int uavs, int sorties, double endurance_m, double turnaround_s) {
  EXPECT_EQ(p.root.GetInteger("heatcover_routes"), 2);
  EXPECT_EQ(p.root.GetInteger("sorties"), sorties);
  EXPECT_EQ(p.root.GetInteger("uav_count"), uavs);
  EXPECT_EQ(int(p.lines.size()), uavs * sorties);
  std::set<std::pair<int, int>> covered;
  double sum = 0, first = 0;
  for (const auto& [key, l] : p.lines) {
    SCOPED_TRACE("uav " + std::to_string(key.first) + " sortie " + std::to_string(key.second));
    EXPECT_GE(l.row.size(), 1u);
    if (l.row.empty()) continue;
    // Starts and ends at the launch cell, the same for every sortie of the UAV.
    const Line& s1 = p.lines.at({key.first, 1});
    EXPECT_EQ(l.row.front(), s1.row.front());
    EXPECT_EQ(l.col.front(), s1.col.front());
    EXPECT_EQ(l.row.back(), l.row.front());
    EXPECT_EQ(l.col.back(), l.col.front());
    // Within the budget, by the routes' own length and by a haversine over the points.
    EXPECT_LE(l.length_m, endurance_m + 1e-6);
    double ground = 0;
    for (size_t i = 1; i < l.lon.size(); ++i) ground += haversine_m(l.lon[i - 1], l.lat[i - 1], l.lon[i], l.lat[i]);
    EXPECT_LE(ground, endurance_m * 1.001);
    // No cell covered twice, anywhere.
    double r = 0;
    for (size_t i = 0; i < l.row.size(); ++i) {
      if (l.kind[i] != "transit") EXPECT_TRUE(covered.insert({l.row[i], l.col[i]}).second) << l.row[i] << "," << l.col[i];
      else EXPECT_EQ(l.reward_at[i], 0);
      r += l.reward_at[i];
    }
    EXPECT_NEAR(r, l.reward, 1e-6);
    sum += r;
    if (key.second == 1) first += r;
    // eta_s rises along the sortie, and the next sortie takes off after the turnaround.
    for (size_t i = 1; i < l.eta.size(); ++i) EXPECT_GE(l.eta[i], l.eta[i - 1]);
    EXPECT_GE(l.eta.front(), l.start_s);
    if (key.second > 1) {
      const Line& prev = p.lines.at({key.first, key.second - 1});
      EXPECT_NEAR(l.start_s, prev.start_s + prev.duration_s + turnaround_s, 0.01);
      EXPECT_GE(l.eta.front(), prev.eta.back() + turnaround_s);
    }
  }
  EXPECT_NEAR(sum, p.root.GetDouble("total_reward"), 1e-6);
  const CPLJSONArray by_sortie = p.root.GetArray("reward_by_sortie");
  EXPECT_EQ(by_sortie.Size(), sorties);
  EXPECT_NEAR(by_sortie[0].ToDouble(), first, 1e-6);
  // The R-over-time curve rises to the total.
  const CPLJSONArray by_time = p.root.GetArray("reward_by_time");
  EXPECT_EQ(by_time.Size(), 4);
  for (int i = 1; i < by_time.Size(); ++i) EXPECT_GE(by_time[i].ToDouble(), by_time[i - 1].ToDouble());
  EXPECT_NEAR(by_time[3].ToDouble(), sum, 1e-6);
  return first;
}

TEST(Sorties, SyntheticRasterThreeSortiesAndTheirFiles) {
  geo::init_gdal();
  const std::string dir = test::write_sample_inputs(test::temp_dir("sorties-synthetic"));
  const std::vector<std::string> common = {"--uavs", "2", "--start-cell", "3,4", "--start-cell", "8,10", "--endurance",
                                           "1km", "--iterations", "60"};
  std::vector<std::string> single = {"plan", dir + "/heat.tif", "-o", dir + "/one.geojson"};
  single.insert(single.end(), common.begin(), common.end());
  const auto r1 = run_heatcover(single);
  ASSERT_EQ(r1.exit_code, 0) << r1.err;
  std::vector<std::string> three = {"plan", dir + "/heat.tif", "-o", dir + "/three.geojson", "--sorties", "3",
                                    "--turnaround", "5min", "--record", dir + "/mission.gpkg"};
  three.insert(three.end(), common.begin(), common.end());
  const auto r3 = run_heatcover(three);
  ASSERT_EQ(r3.exit_code, 0) << r3.err;
  EXPECT_NE(r3.err.find("3 sorties per UAV, turnaround 5.0 min"), std::string::npos) << r3.err;
  EXPECT_NE(r3.err.find("uav 2 sortie 3:"), std::string::npos) << r3.err;

  const Parsed one = parse(dir + "/one.geojson");
  EXPECT_EQ(one.root.GetInteger("heatcover_routes"), 2);
  EXPECT_FALSE(one.root.GetObj("sorties").IsValid());  // K = 1: no sortie members
  for (const auto& [key, l] : one.lines) EXPECT_EQ(key.second, 1);
  const double first = check_sorties(parse(dir + "/three.geojson"), 2, 3, 1000, 300);
  // With --iterations the first sorties are at least the single-sortie plan.
  EXPECT_GE(first, one.root.GetDouble("total_reward") - 1e-6);
  EXPECT_GT(parse(dir + "/three.geojson").root.GetDouble("total_reward"), one.root.GetDouble("total_reward"));

  // The record: one sortie column, no cell covered twice, R adds up.
  const std::string db = dir + "/mission.gpkg";
  EXPECT_EQ(sql(db, "SELECT COUNT(DISTINCT sortie) FROM waypoint"), "3");
  EXPECT_EQ(sql(db, "SELECT COUNT(*) FROM uav"), "6");
  EXPECT_EQ(sql(db, "SELECT uav_count FROM mission"), "2");
  EXPECT_EQ(sql(db, "SELECT COUNT(*) FROM (SELECT row, col FROM waypoint WHERE kind != 'transit' "
                    "GROUP BY row, col HAVING COUNT(*) > 1)"),
            "0");
  EXPECT_EQ(sql(db, "SELECT ROUND(SUM(reward), 3) = ROUND((SELECT total_reward FROM mission), 3) FROM waypoint"), "1");
  EXPECT_EQ(sql(db, "SELECT value FROM heatcover_meta WHERE key = 'schema_version'"), "2");

  // One ground-station file per UAV and sortie, each accepted by check-outputs.
  const auto ex = run_heatcover({"export", dir + "/three.geojson", "-o", dir + "/m.plan"});
  ASSERT_EQ(ex.exit_code, 0) << ex.err;
  const auto wp = run_heatcover({"export", dir + "/three.geojson", "-o", dir + "/m.waypoints"});
  ASSERT_EQ(wp.exit_code, 0) << wp.err;
  for (int u = 1; u <= 2; ++u)
    for (int s = 1; s <= 3; ++s)
      for (const char* ext : {".plan", ".waypoints"}) {
        const std::string f = dir + "/m-uav" + std::to_string(u) + "-s" + std::to_string(s) + ext;
        ASSERT_TRUE(test::file_exists(f)) << f;
        // check-outputs on the first and the last UAV-sortie (the others are made alike).
        if (!((u == 1 && s == 1) || (u == 2 && s == 3))) continue;
        std::string log;
        EXPECT_EQ(test::check_outputs(f, &log), 0) << log;
      }
  // KML: a folder per UAV holding a folder per sortie.
  const auto kml = run_heatcover({"export", dir + "/three.geojson", "-o", dir + "/m.kml"});
  ASSERT_EQ(kml.exit_code, 0) << kml.err;
  const std::string text = test::read_file(dir + "/m.kml");
  EXPECT_NE(text.find("<name>UAV 2</name>"), std::string::npos);
  EXPECT_NE(text.find("UAV 2 sortie 3"), std::string::npos);
  std::string log;
  EXPECT_EQ(test::check_outputs(dir + "/m.kml", &log), 0) << log;
}

TEST(Sorties, HaitiSixUavsThreeSorties) {
  const auto& h = test::haiti();
  const std::string dir = test::temp_dir("sorties-haiti");
  const std::vector<std::string> common = {"--uavs", "6", "--endurance", "8km", "--launch-file", h.launch,
                                           "--iterations", "100"};
  std::vector<std::string> single = {"plan", h.heat, "-o", dir + "/one.geojson"};
  single.insert(single.end(), common.begin(), common.end());
  ASSERT_EQ(run_heatcover(single).exit_code, 0);
  std::vector<std::string> three = {"plan", h.heat, "-o", dir + "/three.geojson", "--sorties", "3", "--turnaround",
                                    "5min", "--record", dir + "/mission.sqlite"};
  three.insert(three.end(), common.begin(), common.end());
  const auto r = run_heatcover(three);
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const double first = check_sorties(parse(dir + "/three.geojson"), 6, 3, 8000, 300);
  const double single_r = parse(dir + "/one.geojson").root.GetDouble("total_reward");
  EXPECT_GE(first, 0.98 * single_r);
  const std::string db = dir + "/mission.sqlite";
  EXPECT_EQ(sql(db, "SELECT COUNT(*) FROM (SELECT row, col FROM waypoint WHERE kind != 'transit' "
                    "GROUP BY row, col HAVING COUNT(*) > 1)"),
            "0");
  EXPECT_EQ(sql(db, "SELECT COUNT(*) FROM uav WHERE sortie = 3"), "6");
  // Every sortie's first and last waypoint in the record is its launch cell.
  EXPECT_EQ(sql(db, "SELECT COUNT(*) FROM uav u WHERE (SELECT row || ',' || col FROM waypoint w WHERE w.mission = "
                    "u.mission AND w.uav = u.uav AND w.sortie = u.sortie ORDER BY seq LIMIT 1) != (SELECT row || ',' "
                    "|| col FROM waypoint w WHERE w.mission = u.mission AND w.uav = u.uav AND w.sortie = u.sortie "
                    "ORDER BY seq DESC LIMIT 1)"),
            "0");
}

// Files written before sorties (format 1, no sortie property) still read, as sortie 1.
TEST(Sorties, FormatOneRoutesReadAsSortieOne) {
  const auto& h = test::haiti();
  const std::string dir = test::temp_dir("sorties-old");
  ASSERT_EQ(run_heatcover({"plan", h.heat, "-o", dir + "/new.geojson", "--endurance", "2km", "--iterations", "10"})
                .exit_code,
            0);
  std::string text = test::read_file(dir + "/new.geojson");
  auto replace_all = [&](const std::string& from, const std::string& to) {
    for (size_t at = text.find(from); at != std::string::npos; at = text.find(from, at + to.size()))
      text.replace(at, from.size(), to);
  };
  replace_all("\"heatcover_routes\": 2", "\"heatcover_routes\": 1");
  replace_all(", \"sortie\": 1", "");
  ASSERT_EQ(text.find("sortie"), std::string::npos);
  test::run_shell("printf '%s' " + test::shell_quote(text) + " > " + test::shell_quote(dir + "/old.geojson"));
  const out::RoutesDocument doc = out::read_routes_geojson(dir + "/old.geojson");
  ASSERT_EQ(doc.uavs.size(), 1u);
  EXPECT_EQ(doc.uavs[0].sortie, 1);
  EXPECT_EQ(doc.sorties, 1);
  const auto ex = run_heatcover({"export", dir + "/old.geojson", "-o", dir + "/old.plan"});
  ASSERT_EQ(ex.exit_code, 0) << ex.err;
  EXPECT_TRUE(test::file_exists(dir + "/old-uav1.plan"));
}

// A schema 1 record (before sorties: no sortie column) gets the column, 1 in its rows, when a
// mission with sorties is appended. The old record is made by removing the column (and the
// coverage view, which came with the same release) with sqlite3.
TEST(Sorties, SchemaOneRecordGetsTheSortieColumn) {
  const auto& h = test::haiti();
  const std::string dir = test::temp_dir("sorties-record");
  const std::string db = dir + "/old.gpkg";
  // Mission 1 searches another part of the map, so that the coverage view (first visit of a
  // cell) credits both of mission 2's sorties.
  ASSERT_EQ(run_heatcover({"plan", h.heat, "-o", dir + "/a.geojson", "--endurance", "2km", "--iterations", "10",
                           "--start-cell", "5,5", "--record", db})
                .exit_code,
            0);
  sql(db, "DROP VIEW coverage; DROP VIEW mission_1_routes; DROP VIEW mission_1_waypoints; ALTER TABLE uav DROP COLUMN sortie; "
          "ALTER TABLE waypoint DROP COLUMN sortie; UPDATE heatcover_meta SET value = '1' WHERE key = "
          "'schema_version'; CREATE VIEW mission_1_routes AS SELECT fid, geom, mission, uav, length_m FROM uav "
          "WHERE mission = 1; CREATE VIEW mission_1_waypoints AS SELECT fid, geom, mission, uav, seq FROM waypoint "
          "WHERE mission = 1");
  ASSERT_EQ(sql(db, "SELECT COUNT(*) FROM pragma_table_info('waypoint') WHERE name = 'sortie'"), "0");
  const auto r = run_heatcover({"plan", h.heat, "-o", dir + "/b.geojson", "--endurance", "2km", "--iterations", "10",
                                "--sorties", "2", "--record", db});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_EQ(sql(db, "SELECT value FROM heatcover_meta WHERE key = 'schema_version'"), "2");
  EXPECT_EQ(sql(db, "SELECT COUNT(*) FROM waypoint WHERE mission = 1 AND sortie IS NOT 1"), "0");
  EXPECT_EQ(sql(db, "SELECT COUNT(DISTINCT sortie) FROM waypoint WHERE mission = 2"), "2");
  EXPECT_EQ(sql(db, "SELECT COUNT(*) FROM uav WHERE mission = 1 AND sortie = 1"), "1");
  EXPECT_EQ(sql(db, "SELECT COUNT(DISTINCT sortie) FROM coverage WHERE mission = 2"), "2");
  EXPECT_EQ(sql(db, "PRAGMA integrity_check"), "ok");
}

}  // namespace
