// routes.geojson: round trip through the writer and reader, the file as real readers see it
// (check-outputs, ogrinfo), and refusal of broken files.
#include "export/RoutesGeoJson.hpp"

#include <gtest/gtest.h>

#include <fstream>

#include "core/Error.hpp"
#include "core/Version.hpp"
#include "support/TestSupport.hpp"

using namespace heatcover;
using namespace heatcover::out;

namespace {

RoutesDocument sample_document() {
  RoutesDocument d;
  d.algorithm = "svrec";
  d.total_reward = 23.5;
  d.cover_rate = 0.125;
  d.total_length_m = 96.5685;
  d.altitude_m = 50;
  for (int u = 1; u <= 2; ++u) {
    UavRoute r;
    r.uav = u;
    r.algorithm = "svrec";
    r.length_m = u == 1 ? 96.5685 : 0;
    r.endurance_m = 400;
    r.reward = u == 1 ? 20 : 3.5;
    r.covered_cells = u == 1 ? 3 : 1;
    r.duration_s = 12.4;
    const int n = u == 1 ? 3 : 1;
    for (int k = 0; k < n; ++k) {
      RoutePoint p;
      p.uav = u;
      p.seq = k;
      p.row = k;
      p.col = k + u;
      p.lon = -72.3 + 0.0003712345 * k;
      p.lat = 18.5 + 0.0002987654 * k;
      p.kind = k == 0 ? "launch" : "cover";
      p.reward = k == 0 ? 3.5 : 10;
      p.cum_length_m = 56.5685 * k;
      p.eta_s = 3 * k;
      r.points.push_back(p);
    }
    d.uavs.push_back(r);
  }
  d.no_fly.push_back({{{-72.31, 18.49}, {-72.30, 18.49}, {-72.30, 18.50}, {-72.31, 18.49}}});
  return d;
}

}  // namespace

TEST(RoutesGeoJson, RoundTripKeepsEveryField) {
  const std::string dir = test::temp_dir("routes");
  const std::string path = dir + "/routes.geojson";
  const RoutesDocument in = sample_document();
  write_routes_geojson(in, path, {});
  const RoutesDocument back = read_routes_geojson(path);
  EXPECT_EQ(back.algorithm, "svrec");
  EXPECT_DOUBLE_EQ(back.total_reward, 23.5);
  EXPECT_DOUBLE_EQ(back.cover_rate, 0.125);
  EXPECT_NEAR(back.total_length_m, 96.5685, 1e-9);
  EXPECT_DOUBLE_EQ(back.altitude_m, 50);
  ASSERT_EQ(back.uavs.size(), 2u);
  ASSERT_EQ(back.uavs[0].points.size(), 3u);
  ASSERT_EQ(back.uavs[1].points.size(), 1u);
  EXPECT_EQ(back.uavs[0].covered_cells, 3);
  EXPECT_DOUBLE_EQ(back.uavs[0].endurance_m, 400);
  for (size_t u = 0; u < 2; ++u)
    for (size_t k = 0; k < in.uavs[u].points.size(); ++k) {
      const auto& a = in.uavs[u].points[k];
      const auto& b = back.uavs[u].points[k];
      EXPECT_EQ(a.seq, b.seq);
      EXPECT_EQ(a.row, b.row);
      EXPECT_EQ(a.col, b.col);
      EXPECT_EQ(a.kind, b.kind);
      EXPECT_DOUBLE_EQ(a.reward, b.reward);
      // Seven decimals are written (1 cm).
      EXPECT_NEAR(a.lon, b.lon, 5.1e-8);
      EXPECT_NEAR(a.lat, b.lat, 5.1e-8);
    }
  ASSERT_EQ(back.no_fly.size(), 1u);
  EXPECT_EQ(back.no_fly[0][0].size(), 4u);
}

TEST(RoutesGeoJson, PassesCheckOutputsAndOgrinfo) {
  const std::string dir = test::temp_dir("routes-check");
  const std::string path = dir + "/routes.geojson";
  write_routes_geojson(sample_document(), path, {});
  const auto chk = test::run_shell(std::string(HEATCOVER_CHECK_OUTPUTS) + " " + test::shell_quote(path));
  EXPECT_EQ(chk.exit_code, 0) << chk.out << chk.err;
  const auto info = test::run_shell("ogrinfo -ro -al -so " + test::shell_quote(path));
  ASSERT_EQ(info.exit_code, 0) << info.err;
  EXPECT_NE(info.out.find("Feature Count: 6"), std::string::npos) << info.out;
  EXPECT_NE(info.out.find("ID[\"EPSG\",4326]"), std::string::npos) << info.out;
}

TEST(RoutesGeoJson, RefusesToOverwriteWithoutOption) {
  const std::string dir = test::temp_dir("routes-ow");
  const std::string path = dir + "/routes.geojson";
  write_routes_geojson(sample_document(), path, {});
  try {
    write_routes_geojson(sample_document(), path, {});
    FAIL() << "expected an error";
  } catch (const Error& e) {
    EXPECT_EQ(e.code(), ExitCode::Output);
  }
  RoutesWriteOptions ow;
  ow.overwrite = true;
  EXPECT_NO_THROW(write_routes_geojson(sample_document(), path, ow));
}

TEST(RoutesGeoJson, ReaderNamesTheBrokenFeature) {
  const std::string dir = test::temp_dir("routes-bad");
  const std::string path = dir + "/routes.geojson";
  write_routes_geojson(sample_document(), path, {});
  std::string text = test::read_file(path);
  const auto pos = text.find("\"kind\": \"cover\"");
  ASSERT_NE(pos, std::string::npos);
  text.replace(pos, 15, "\"kind\": \"hover\"");
  const std::string broken = dir + "/broken.geojson";
  std::ofstream(broken) << text;
  try {
    read_routes_geojson(broken);
    FAIL() << "expected an error";
  } catch (const Error& e) {
    EXPECT_EQ(e.code(), ExitCode::Data);
    EXPECT_NE(std::string(e.what()).find("broken.geojson"), std::string::npos);
    EXPECT_NE(std::string(e.what()).find("feature"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("hover"), std::string::npos) << e.what();
  }
}

TEST(RoutesGeoJson, ReaderRefusesOtherGeoJson) {
  const std::string dir = test::temp_dir("routes-other");
  const std::string path = dir + "/plain.geojson";
  std::ofstream(path) << R"({"type":"FeatureCollection","features":[]})";
  try {
    read_routes_geojson(path);
    FAIL() << "expected an error";
  } catch (const Error& e) {
    EXPECT_EQ(e.code(), ExitCode::Data);
  }
  try {
    read_routes_geojson(dir + "/missing.geojson");
    FAIL() << "expected an error";
  } catch (const Error& e) {
    EXPECT_EQ(e.code(), ExitCode::Input);
  }
}

// Saved again by a Windows editor: a UTF-8 byte-order mark in front is accepted.
TEST(RoutesGeoJson, ReaderSkipsAByteOrderMark) {
  const std::string dir = test::temp_dir("routes-bom");
  write_routes_geojson(sample_document(), dir + "/routes.geojson", {});
  std::ofstream(dir + "/bom.geojson") << "\xEF\xBB\xBF" << test::read_file(dir + "/routes.geojson");
  const RoutesDocument doc = read_routes_geojson(dir + "/bom.geojson");
  EXPECT_EQ(doc.uavs.size(), sample_document().uavs.size());
}

// Exports are made from the waypoints: a route line that no longer matches them (moved in
// an editor, or with a NaN position) is refused instead of flying another route than shown.
TEST(RoutesGeoJson, ReaderRefusesALineApartFromItsWaypoints) {
  const std::string dir = test::temp_dir("routes-line");
  write_routes_geojson(sample_document(), dir + "/routes.geojson", {});
  const std::string text = test::read_file(dir + "/routes.geojson");
  const auto line = text.find("\"LineString\", \"coordinates\": [ [ ");
  ASSERT_NE(line, std::string::npos) << text.substr(0, 2000);
  const size_t first = line + std::string("\"LineString\", \"coordinates\": [ [ ").size();
  for (const std::string replacement : {"1.5", "NaN"}) {
    std::string moved = text;
    moved.replace(first, moved.find(',', first) - first, replacement);
    std::ofstream(dir + "/moved.geojson") << moved;
    try {
      read_routes_geojson(dir + "/moved.geojson");
      ADD_FAILURE() << "accepted a line starting at " << replacement;
    } catch (const Error& e) {
      EXPECT_EQ(e.code(), ExitCode::Data) << e.what();
      EXPECT_NE(std::string(e.what()).find("moved.geojson"), std::string::npos) << e.what();
    }
  }
}

// The wind and launch-spacing members (--wind, --stagger): written only when set, read back,
// and a broken wind member refused naming it.
TEST(RoutesGeoJson, WindAndLandingMembersRoundTrip) {
  const std::string dir = test::temp_dir("routes-wind");
  RoutesDocument in = sample_document();
  in.wind_speed_mps = 8;
  in.wind_from_deg = 270;
  for (auto& u : in.uavs) {
    u.flight_time_s = u.duration_s;
    u.worst_wind_from_deg = 95.5;
    u.land_s = u.start_s + u.duration_s;
    u.hold_s = 0;
    for (size_t i = 0; i < u.points.size(); ++i) u.points[i].ground_speed_mps = i ? 7.25 : 0;
  }
  write_routes_geojson(in, dir + "/wind.geojson", {});
  const RoutesDocument back = read_routes_geojson(dir + "/wind.geojson");
  EXPECT_DOUBLE_EQ(back.wind_speed_mps, 8);
  EXPECT_DOUBLE_EQ(back.wind_from_deg, 270);
  EXPECT_FALSE(back.wind_worst_case);
  ASSERT_EQ(back.uavs.size(), in.uavs.size());
  EXPECT_DOUBLE_EQ(back.uavs[0].worst_wind_from_deg, 95.5);
  EXPECT_DOUBLE_EQ(back.uavs[0].land_s, in.uavs[0].land_s);
  EXPECT_DOUBLE_EQ(back.uavs[0].hold_s, 0);
  EXPECT_DOUBLE_EQ(back.uavs[0].points[1].ground_speed_mps, 7.25);
  // Without them, none is written or read.
  write_routes_geojson(sample_document(), dir + "/calm.geojson", {});
  const std::string calm = test::read_file(dir + "/calm.geojson");
  for (const char* key : {"wind", "flight_time_s", "ground_speed_mps", "land_s", "hold_s"})
    EXPECT_EQ(calm.find(key), std::string::npos) << key;
  EXPECT_LT(read_routes_geojson(dir + "/calm.geojson").wind_speed_mps, 0);
  // A wind without a direction must say it is the worst case; a negative speed is refused.
  std::string text = test::read_file(dir + "/wind.geojson");
  const std::string member = "\"wind\": { \"speed_mps\": 8.0, \"from_deg\": 270.0 }";
  const auto pos = text.find(member);
  ASSERT_NE(pos, std::string::npos) << text.substr(0, 600);
  for (const std::string bad : {"\"wind\": { \"speed_mps\": 8.0 }", "\"wind\": { \"speed_mps\": -8.0, \"from_deg\": 270.0 }"}) {
    std::string t = text;
    t.replace(pos, member.size(), bad);
    std::ofstream(dir + "/bad.geojson") << t;
    try {
      read_routes_geojson(dir + "/bad.geojson");
      ADD_FAILURE() << "accepted " << bad;
    } catch (const Error& e) {
      EXPECT_EQ(e.code(), ExitCode::Data);
      EXPECT_NE(std::string(e.what()).find("wind"), std::string::npos) << e.what();
    }
  }
}

TEST(RoutesGeoJson, NamesTheHeatcoverThatWroteItAndKeepsItOnACopy) {
  const std::string dir = test::temp_dir("routes-version");
  write_routes_geojson(sample_document(), dir + "/routes.geojson", {});
  // Top level, as JSON readers see it (python3's json, not our reader).
  const auto top = test::run_shell("/usr/bin/python3 -c 'import json,sys; print(json.load(open(sys.argv[1]))"
                                   "[\"heatcover_version\"])' " + test::shell_quote(dir + "/routes.geojson"));
  ASSERT_EQ(top.exit_code, 0) << top.err;
  EXPECT_EQ(top.out, version_string() + "\n");
  const RoutesDocument back = read_routes_geojson(dir + "/routes.geojson");
  EXPECT_EQ(back.heatcover_version, version_string());
  // A document read from another version's file is written again under that version.
  RoutesDocument older = sample_document();
  older.heatcover_version = "0.0.9+abc1234";
  write_routes_geojson(older, dir + "/copy.geojson", {});
  EXPECT_EQ(read_routes_geojson(dir + "/copy.geojson").heatcover_version, "0.0.9+abc1234");
}

TEST(RoutesGeoJson, AFileWithoutAVersionStillReads) {
  const std::string dir = test::temp_dir("routes-noversion");
  write_routes_geojson(sample_document(), dir + "/routes.geojson", {});
  std::string text = test::read_file(dir + "/routes.geojson");
  const std::string member = "\"heatcover_version\": \"" + version_string() + "\",\n";
  const size_t at = text.find(member);
  ASSERT_NE(at, std::string::npos) << text.substr(0, 300);
  text.erase(at, member.size());
  std::ofstream(dir + "/old.geojson") << text;
  const RoutesDocument back = read_routes_geojson(dir + "/old.geojson");
  EXPECT_EQ(back.heatcover_version, "");
  EXPECT_EQ(back.uavs.size(), 2u);
}
