// Missions flown as exported stay within their budget: every .plan, .waypoints, .kmz and .csv that
// `run` and `plan` + `export` write on the Haiti sample, read back with their own parsers
// (GDAL's JSON reader, a TAB split, python zipfile + xml.etree, a comma split) and measured
// independently of the planner (PROJ's WGS84 geodesic and a great circle on the mean-radius
// sphere), flies home -> waypoints -> home (or -> landing) within endurance minus reserve.
#include <geodesic.h>
#include <gtest/gtest.h>

#include <cpl_json.h>

#include <algorithm>
#include <cmath>
#include <map>
#include <sstream>
#include <string>
#include <vector>

#include "support/HaitiFixture.hpp"
#include "support/TestSupport.hpp"

using namespace heatcover;

namespace {
const std::string kImage = std::string(HEATCOVER_SAMPLES) + "/haiti/rgbn.tif";
const std::string kLabels = std::string(HEATCOVER_SAMPLES) + "/haiti/labels.geojson";
const std::string kLaunch = std::string(HEATCOVER_SAMPLES) + "/haiti/launch.geojson";

struct Flight {
  double home_lat = 0, home_lon = 0;
  std::vector<std::pair<double, double>> path;  // lat, lon of the positioned items, in order
  int last_command = 0;
};

double haversine_m(double lat1, double lon1, double lat2, double lon2) {
  const double d = M_PI / 180, r = 6371008.8;
  const double a = std::pow(std::sin((lat2 - lat1) * d / 2), 2) +
                   std::cos(lat1 * d) * std::cos(lat2 * d) * std::pow(std::sin((lon2 - lon1) * d / 2), 2);
  return 2 * r * std::asin(std::sqrt(a));
}
double geodesic_m(double lat1, double lon1, double lat2, double lon2) {
  static geod_geodesic g = [] {
    geod_geodesic x;
    geod_init(&x, 6378137, 1 / 298.257223563);
    return x;
  }();
  double s = 0;
  geod_inverse(&g, lat1, lon1, lat2, lon2, &s, nullptr, nullptr);
  return s;
}

// The horizontal length flown: from home through every positioned item; RTL (20) flies
// back to home, LAND (21) and LOITER (17) end where they are.
double flown_m(const Flight& f, double (*dist)(double, double, double, double)) {
  double len = 0, lat = f.home_lat, lon = f.home_lon;
  for (const auto& [la, lo] : f.path) {
    len += dist(lat, lon, la, lo);
    lat = la, lon = lo;
  }
  if (f.last_command == 20) len += dist(lat, lon, f.home_lat, f.home_lon);
  return len;
}

Flight read_plan(const std::string& path) {
  CPLJSONDocument doc;
  EXPECT_TRUE(doc.Load(path)) << path;
  const CPLJSONObject mission = doc.GetRoot().GetObj("mission");
  Flight f;
  const CPLJSONArray home = mission.GetArray("plannedHomePosition");
  f.home_lat = home[0].ToDouble();
  f.home_lon = home[1].ToDouble();
  const CPLJSONArray items = mission.GetArray("items");
  for (int i = 0; i < items.Size(); ++i) {
    const int cmd = items[i].GetInteger("command");
    const CPLJSONArray p = items[i].GetArray("params");
    if (cmd == 16 || cmd == 21 || cmd == 17) f.path.emplace_back(p[4].ToDouble(), p[5].ToDouble());
    f.last_command = cmd;
  }
  return f;
}

Flight read_waypoints(const std::string& path) {
  std::istringstream in(test::read_file(path));
  std::string line;
  std::getline(in, line);
  EXPECT_EQ(line, "QGC WPL 110");
  Flight f;
  while (std::getline(in, line)) {
    std::vector<double> v;
    std::istringstream fields(line);
    std::string field;
    while (std::getline(fields, field, '\t')) v.push_back(std::stod(field));
    EXPECT_EQ(v.size(), 12u) << line;
    if (v.size() != 12) continue;
    const int seq = int(v[0]), cmd = int(v[3]);
    if (seq == 0) {
      f.home_lat = v[8], f.home_lon = v[9];
      continue;
    }
    if (cmd == 16 || cmd == 21 || cmd == 17) f.path.emplace_back(v[8], v[9]);
    f.last_command = cmd;
  }
  return f;
}

bool ends_with(const std::string& s, const std::string& end) {
  return s.size() > end.size() && s.compare(s.size() - end.size(), end.size(), end) == 0;
}

// DJI WPML KMZ files read by tests/tools/read_kmz.py (python zipfile + xml.etree), by
// path: home is the take-off point (waypoint 0, the launch); goHome flies back to it like
// an RTL (20), autoLand lands where it is (21), noAction hovers there (17).
struct KmzFlight {
  Flight flight;
  std::vector<double> heights;
};
std::map<std::string, KmzFlight> read_kmz(const std::vector<std::string>& paths) {
  std::map<std::string, KmzFlight> out;
  if (paths.empty()) return out;
  std::string args;
  for (const auto& p : paths) args += " " + test::shell_quote(p);
  const auto r = test::run_shell("python3 " + test::shell_quote(std::string(HEATCOVER_SOURCE_DIR) + "/tests/tools/read_kmz.py") +
                                 args);
  EXPECT_EQ(r.exit_code, 0) << r.out << r.err;
  EXPECT_EQ(r.out.find("missing"), std::string::npos) << r.out;
  std::istringstream in(r.out);
  std::string line;
  KmzFlight* k = nullptr;
  int index = 0;
  while (std::getline(in, line)) {
    std::istringstream ls(line);
    std::string tag, a, b, c, d;
    ls >> tag >> a >> b >> c >> d;
    if (tag == "file") k = &out[line.substr(5)], k->flight = Flight{}, k->heights.clear(), index = 0;
    if (!k) continue;
    Flight& f = k->flight;
    if (tag == "config" && a == "finishAction") f.last_command = b == "goHome" ? 20 : b == "autoLand" ? 21 : 17;
    if (tag != "wp") continue;
    EXPECT_EQ(std::stoi(a), index++) << line;
    f.path.emplace_back(std::stod(c), std::stod(b));
    k->heights.push_back(std::stod(d));
    f.home_lat = f.path.front().first, f.home_lon = f.path.front().second;
  }
  return out;
}

// Every ground-station file in dir flies within limit_m; returns how many were checked.
// A .kmz also holds exactly its .plan's waypoints (0.5 m) and altitudes.
int check_folder(const std::string& dir, double limit_m, int expected_end) {
  int n = 0;
  std::vector<std::string> kmz_files;
  for (const auto& name : test::list_dir(dir))
    if (ends_with(name, ".kmz")) kmz_files.push_back(dir + "/" + name);
  const auto kmzs = read_kmz(kmz_files);
  for (const auto& name : test::list_dir(dir)) {
    const bool plan = ends_with(name, ".plan"), wpl = ends_with(name, ".waypoints"), kmz = ends_with(name, ".kmz");
    if (!plan && !wpl && !kmz) continue;
    const std::vector<double> heights = kmz ? kmzs.at(dir + "/" + name).heights : std::vector<double>{};
    const Flight f = plan ? read_plan(dir + "/" + name) : kmz ? kmzs.at(dir + "/" + name).flight : read_waypoints(dir + "/" + name);
    if (kmz) {
      const std::string plan_name = dir + "/" + name.substr(0, name.size() - 4) + ".plan";
      const Flight p = read_plan(plan_name);
      CPLJSONDocument doc;
      EXPECT_TRUE(doc.Load(plan_name));
      std::vector<double> plan_heights;
      for (const auto& item : doc.GetRoot().GetArray("mission/items"))
        if (item.GetInteger("command") == 16) plan_heights.push_back(item.GetArray("params")[6].ToDouble());
      EXPECT_EQ(plan_heights.size(), heights.size()) << name;
      EXPECT_EQ(p.path.size(), f.path.size() + (p.last_command == 20 ? 0 : 1)) << name;
      for (size_t i = 0; i < std::min(heights.size(), plan_heights.size()) && i < p.path.size(); ++i) {
        EXPECT_LT(haversine_m(f.path[i].first, f.path[i].second, p.path[i].first, p.path[i].second), 0.5) << name << " " << i;
        EXPECT_DOUBLE_EQ(heights[i], plan_heights[i]) << name << " " << i;
      }
    }
    EXPECT_GT(f.path.size(), 2u) << name;
    EXPECT_EQ(f.last_command, expected_end) << name;
    const double geo = flown_m(f, geodesic_m), gc = flown_m(f, haversine_m);
    EXPECT_LE(geo, limit_m) << name << " flies " << geo << " m (WGS84 geodesic)";
    EXPECT_LE(gc, limit_m) << name << " flies " << gc << " m (great circle)";
    // The budget is used, not thrown away.
    EXPECT_GT(geo, 0.8 * limit_m) << name;
    ++n;
  }
  return n;
}

class FlyAsExported : public ::testing::Test {
 protected:
  // run's own outputs (default return, 20% reserve) with the sample's model, trained once
  // per build (support/HaitiFixture.hpp), and its heat raster for the plan + export cases.
  // The run folder made once per build (support/HaitiFixture.hpp: haiti_run_dir, `run` with
  // the sample's model, --launch-file, --endurance 8km --reserve 20% --iterations 200).
  static void SetUpTestSuite() { dir_ = &test::haiti_run_dir(); }
  static const std::string* dir_;
};
const std::string* FlyAsExported::dir_ = nullptr;

TEST_F(FlyAsExported, RunDefaultsReturnHomeWithinEnduranceLessReserve) {
  // Six UAVs, each with a .plan, a .waypoints and a .kmz named after its launch site.
  EXPECT_EQ(check_folder(*dir_, 8000 * 0.8, 20), 18);
  EXPECT_TRUE(test::file_exists(*dir_ + "/uav1-north-river-bed-beside-the-road-bridge.plan"));
  EXPECT_TRUE(test::file_exists(*dir_ + "/uav6-south-river-bed.waypoints"));
  // Offline-safe KML: nothing to fetch (the only URLs are the KML and Atom namespaces, the
  // latter for the <atom:author> naming the heatcover that wrote it).
  const std::string kml = test::read_file(*dir_ + "/routes.kml");
  EXPECT_EQ(kml.find("<href>"), std::string::npos);
  size_t urls = 0;
  for (size_t at = kml.find("http"); at != std::string::npos; at = kml.find("http", at + 1)) ++urls;
  EXPECT_EQ(urls, 2u);
  EXPECT_NE(kml.find("xmlns=\"http://www.opengis.net/kml/2.2\""), std::string::npos);
  EXPECT_NE(kml.find("xmlns:atom=\"http://www.w3.org/2005/Atom\""), std::string::npos);
}

// Litchi: every file within 99 waypoints, each one of its .plan's waypoints in order, and a
// UAV's consecutive missions (-part<K>) together fly home -> waypoints -> home within the budget.
TEST_F(FlyAsExported, RunsLitchiMissionsStayUnderTheirCeilingAndFlyTheRouteWithinTheBudget) {
  int uavs = 0;
  for (const auto& name : test::list_dir(*dir_)) {
    if (!ends_with(name, ".plan")) continue;
    const std::string stem = name.substr(0, name.size() - 5);
    std::vector<std::string> parts;
    for (const auto& other : test::list_dir(*dir_))
      if (other == stem + ".csv" || (other.rfind(stem + "-part", 0) == 0 && ends_with(other, ".csv"))) parts.push_back(other);
    ASSERT_FALSE(parts.empty()) << stem;
    std::sort(parts.begin(), parts.end());
    const Flight p = read_plan(*dir_ + "/" + name);
    Flight f;
    f.home_lat = p.home_lat, f.home_lon = p.home_lon;
    f.last_command = 20;
    size_t at = 0;
    for (const auto& part : parts) {
      std::istringstream in(test::read_file(*dir_ + "/" + part));
      std::string line;
      std::getline(in, line);
      EXPECT_EQ(line.rfind("latitude,longitude,altitude(m),heading(deg),curvesize(m),rotationdir,gimbalmode", 0), 0u);
      int rows = 0;
      while (std::getline(in, line)) {
        ++rows;
        const double lat = std::stod(line), lon = std::stod(line.substr(line.find(',') + 1));
        while (at < p.path.size() && haversine_m(lat, lon, p.path[at].first, p.path[at].second) > 0.01) ++at;
        ASSERT_LT(at, p.path.size()) << part << " row " << rows << " is not one of the .plan's waypoints";
        if (f.path.empty() || f.path.back() != std::make_pair(lat, lon)) f.path.emplace_back(lat, lon);
      }
      EXPECT_LE(rows, 99) << part;
    }
    EXPECT_LE(flown_m(f, geodesic_m), 8000 * 0.8) << stem;
    ++uavs;
  }
  EXPECT_EQ(uavs, 6);
}

TEST_F(FlyAsExported, OpenRoutesLandAtTheLastWaypointAndRefuseAnUnbudgetedReturn) {
  const std::string base = test::temp_dir("fly-open");
  const std::string routes = base + "/routes.geojson";
  auto p = test::run_heatcover({"plan", *dir_ + "/heat.tif", "-o", routes, "--launch-file", kLaunch, "--endurance",
                                "2km", "--reserve", "300m", "--no-return", "--iterations", "200", "-q"});
  ASSERT_EQ(p.exit_code, 0) << p.err;
  ASSERT_EQ(test::run_shell("mkdir -p " + test::shell_quote(base + "/open")).exit_code, 0);
  for (const char* ext : {"plan", "waypoints"}) {
    auto e = test::run_heatcover({"export", routes, "-o", base + "/open/m." + ext, "-q"});
    ASSERT_EQ(e.exit_code, 0) << e.err;
  }
  // Open: home -> waypoints, then a landing at the last waypoint.
  EXPECT_EQ(check_folder(base + "/open", 1700, 21), 12);
  // Loiter on request, also within the budget (the loiter itself is the operator's call).
  ASSERT_EQ(test::run_shell("mkdir -p " + test::shell_quote(base + "/loiter")).exit_code, 0);
  auto l = test::run_heatcover({"export", routes, "-o", base + "/loiter/m.plan", "--end", "loiter", "-q"});
  ASSERT_EQ(l.exit_code, 0) << l.err;
  EXPECT_EQ(check_folder(base + "/loiter", 1700, 17), 6);
  // RTL on an open route would fly an unbudgeted way home: refused, nothing written.
  auto rtl = test::run_heatcover({"export", routes, "-o", base + "/rtl.plan", "--end", "rtl"});
  EXPECT_EQ(rtl.exit_code, 2);
  EXPECT_NE(rtl.err.find("--end rtl"), std::string::npos) << rtl.err;
  EXPECT_EQ(std::count(rtl.err.begin(), rtl.err.end(), '\n'), 1) << rtl.err;
  EXPECT_EQ(test::list_dir(base).size(), 3u);  // routes.geojson, open, loiter
}

TEST_F(FlyAsExported, ATimeBudgetWithAReturnAndALengthReserve) {
  // 10 min at 15 m/s with hover: the flown length is at most (600 s - 60 s) x 15 m/s.
  const std::string base = test::temp_dir("fly-time");
  const std::string routes = base + "/routes.geojson";
  auto p = test::run_heatcover({"plan", *dir_ + "/heat.tif", "-o", routes, "--launch-file", kLaunch, "--endurance",
                                "10min", "--reserve", "900m", "--iterations", "200", "-q"});
  ASSERT_EQ(p.exit_code, 0) << p.err;
  ASSERT_EQ(test::run_shell("mkdir -p " + test::shell_quote(base + "/gcs")).exit_code, 0);
  auto e = test::run_heatcover({"export", routes, "-o", base + "/gcs/m.waypoints", "-q"});
  ASSERT_EQ(e.exit_code, 0) << e.err;
  int n = 0;
  for (const auto& name : test::list_dir(base + "/gcs")) {
    const Flight f = read_waypoints(base + "/gcs/" + name);
    EXPECT_EQ(f.last_command, 20);
    EXPECT_LE(flown_m(f, geodesic_m), 540 * 15.0) << name;
    EXPECT_LE(flown_m(f, haversine_m), 540 * 15.0) << name;
    ++n;
  }
  EXPECT_EQ(n, 6);
}

// The routes' own figures, read with GDAL's JSON reader (not the planner's reader).
struct Leg {
  double lat, lon, eta, hold;
};
struct Uav {
  double layer = 0, start = 0, end = 0;
  std::vector<Leg> pts;
};
std::vector<Uav> read_routes(const std::string& path, double hover_s, double* min_sep) {
  CPLJSONDocument doc;
  EXPECT_TRUE(doc.Load(path));
  const CPLJSONObject root = doc.GetRoot();
  *min_sep = root.GetDouble("min_separation_m", -1);
  std::vector<Uav> uavs;
  const CPLJSONArray f = root.GetArray("features");
  for (int i = 0; i < f.Size(); ++i) {
    const CPLJSONObject p = f[i].GetObj("properties");
    const size_t k = size_t(p.GetInteger("uav") - 1);
    if (uavs.size() <= k) uavs.resize(k + 1);
    const CPLJSONArray c = f[i].GetObj("geometry").GetArray("coordinates");
    if (f[i].GetObj("geometry").GetString("type") == "LineString") {
      uavs[k].layer = p.GetDouble("layer_m");
      uavs[k].start = p.GetDouble("start_s");
      uavs[k].end = uavs[k].start + p.GetDouble("duration_s");
    } else {
      uavs[k].pts.push_back({c[1].ToDouble(), c[0].ToDouble(), p.GetDouble("eta_s"),
                             p.GetString("kind") == "transit" ? 0.0 : hover_s});
    }
  }
  return uavs;
}

TEST_F(FlyAsExported, RangeLayersStaggerSeparationAndCamera) {
  const std::string base = test::temp_dir("fly-sep");
  const std::string routes = base + "/routes.geojson";
  auto p = test::run_heatcover({"plan", *dir_ + "/heat.tif", "-o", routes, "--launch-file", kLaunch, "--endurance",
                                "4km", "--max-range", "1.2km", "--altitude-step", "5m", "--stagger", "30s",
                                "--camera-hfov", "84deg", "--camera-vfov", "62deg", "--iterations", "200"});
  ASSERT_EQ(p.exit_code, 0) << p.err;
  // 84 x 62 degrees from 40 m sees 72.0 x 48.1 m: a 40 m cell at 45 degrees needs 56.6 m.
  EXPECT_NE(p.err.find("72.0 x 48.1 m"), std::string::npos) << p.err;
  EXPECT_NE(p.err.find("fly at 47.1 m or higher"), std::string::npos) << p.err;
  EXPECT_NE(p.err.find("farthest"), std::string::npos) << p.err;
  double min_sep = -1;
  const auto uavs = read_routes(routes, 2, &min_sep);
  ASSERT_EQ(uavs.size(), 6u);
  for (size_t k = 0; k < 6; ++k) {
    // Three UAVs per site: layers 0, 5, 10 m; take-offs at least 30 s apart, the k-th no
    // earlier than k x 30 s (later where that spaces the arrivals back at the site).
    EXPECT_DOUBLE_EQ(uavs[k].layer, 5.0 * (k % 3)) << k;
    if (k % 3 == 0) {
      EXPECT_DOUBLE_EQ(uavs[k].start, 0) << k;
    }
    EXPECT_GE(uavs[k].start, 30.0 * (k % 3) - 1e-9) << k;
    for (size_t j = k - k % 3; j < k; ++j) EXPECT_GE(std::fabs(uavs[k].start - uavs[j].start), 30 - 1e-3) << k << " " << j;
    EXPECT_NEAR(uavs[k].pts.front().eta, uavs[k].start + 5 + (40 + uavs[k].layer) / 2.5, 1e-3);
    // Every waypoint within 1.2 km of the launch, measured on the sphere.
    for (const auto& w : uavs[k].pts)
      EXPECT_LE(haversine_m(uavs[k].pts[0].lat, uavs[k].pts[0].lon, w.lat, w.lon), 1200.0) << k;
  }
  // The minimum separation recomputed here: same layer only, positions interpolated in time.
  auto at = [](const Uav& u, double t, double& lat, double& lon) {
    if (t < u.start || t > u.end) return false;
    size_t i = 0;
    while (i + 1 < u.pts.size() && u.pts[i + 1].eta <= t) ++i;
    const Leg& a = u.pts[i];
    if (t <= a.eta + a.hold || i + 1 == u.pts.size() || t < a.eta) {
      lat = a.lat, lon = a.lon;
      return true;
    }
    const Leg& b = u.pts[i + 1];
    const double f = (t - a.eta - a.hold) / (b.eta - a.eta - a.hold);
    lat = a.lat + f * (b.lat - a.lat), lon = a.lon + f * (b.lon - a.lon);
    return true;
  };
  double mine = 1e9, t_end = 0;
  for (const auto& u : uavs) t_end = std::max(t_end, u.end);
  for (double t = 0; t <= t_end; t += 0.25)
    for (size_t a = 0; a < 6; ++a)
      for (size_t b = a + 1; b < 6; ++b) {
        double la1, lo1, la2, lo2;
        if (uavs[a].layer != uavs[b].layer || !at(uavs[a], t, la1, lo1) || !at(uavs[b], t, la2, lo2)) continue;
        mine = std::min(mine, haversine_m(la1, lo1, la2, lo2));
      }
  ASSERT_GT(min_sep, 0);
  EXPECT_NEAR(mine, min_sep, 8.0);  // both sampled; 15 m/s closing speeds
  // Asking for more than that refuses the plan and writes nothing; asking for less plans.
  const std::string strict = base + "/strict.geojson";
  auto r = test::run_heatcover({"plan", *dir_ + "/heat.tif", "-o", strict, "--launch-file", kLaunch, "--endurance",
                                "4km", "--max-range", "1.2km", "--altitude-step", "5m", "--stagger", "30s",
                                "--iterations", "200", "--min-separation", std::to_string(min_sep + 10) + "m"});
  EXPECT_EQ(r.exit_code, 6) << r.err;
  EXPECT_NE(r.err.find("--min-separation"), std::string::npos) << r.err;
  EXPECT_FALSE(test::file_exists(strict));
  // Without layers or stagger, UAVs sharing a launch take off together: 0 m.
  auto together = test::run_heatcover({"plan", *dir_ + "/heat.tif", "-o", strict, "--launch-file", kLaunch,
                                       "--endurance", "4km", "--iterations", "50", "--min-separation", "20m"});
  EXPECT_EQ(together.exit_code, 6) << together.err;
  // Each UAV's layer reaches the ground station files.
  ASSERT_EQ(test::run_shell("mkdir -p " + test::shell_quote(base + "/gcs")).exit_code, 0);
  auto e = test::run_heatcover({"export", routes, "-o", base + "/gcs/m.plan", "--camera", "-q"});
  ASSERT_EQ(e.exit_code, 0) << e.err;
  const Flight f3 = read_plan(base + "/gcs/m-uav3-north-river-bed-beside-the-road-bridge.plan");
  CPLJSONDocument d3;
  ASSERT_TRUE(d3.Load(base + "/gcs/m-uav3-north-river-bed-beside-the-road-bridge.plan"));
  const CPLJSONArray items = d3.GetRoot().GetObj("mission").GetArray("items");
  int shots = 0;
  for (int i = 0; i < items.Size(); ++i) {
    if (items[i].GetInteger("command") == 16) {
      EXPECT_DOUBLE_EQ(items[i].GetArray("params")[6].ToDouble(), 50);
    }
    shots += items[i].GetInteger("command") == 2000;
  }
  EXPECT_GT(shots, 10);
  EXPECT_EQ(f3.last_command, 20);
  // Range beyond the distance between the sites is refused (exit 6): the sites are ~1 km apart.
  auto far = test::run_heatcover({"plan", *dir_ + "/heat.tif", "-o", strict, "--launch-file", kLaunch,
                                  "--endurance", "4km", "--max-range", "500m"});
  EXPECT_EQ(far.exit_code, 6) << far.err;
  EXPECT_FALSE(test::file_exists(strict));
}

TEST(FlyOptions, BadReserveAndEndAreRefusedWithOneLine) {
  const std::string base = test::temp_dir("fly-bad");
  for (const std::vector<std::string>& extra :
       {std::vector<std::string>{"--reserve", "100%"}, {"--reserve", "-5%"}, {"--reserve", "lots"},
        {"--reserve", "9km"}, {"--return", "--no-return"}, {"--max-range", "0"}, {"--max-range", "far"},
        {"--altitude-step", "-5m"}, {"--stagger", "soon"}, {"--min-separation", "-1m"},
        {"--camera-hfov", "84deg"}, {"--camera-hfov", "190deg", "--camera-vfov", "62deg"}}) {
    std::vector<std::string> args = {"plan", kImage, "-o", base + "/r.geojson", "--endurance", "8km"};
    args.insert(args.end(), extra.begin(), extra.end());
    auto r = test::run_heatcover(args);
    EXPECT_EQ(r.exit_code, 2) << extra[0] << " " << extra.back() << ": " << r.err;
    EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << r.err;
    EXPECT_EQ(r.err.rfind("ERROR: ", 0), 0u) << r.err;
  }
  auto r = test::run_heatcover({"run", kImage, "--labels", kLabels, "--endurance", "8km", "--no-return", "--end",
                                "rtl", "-o", base + "/out"});
  EXPECT_EQ(r.exit_code, 2) << r.err;
  auto e = test::run_heatcover({"run", kImage, "--labels", kLabels, "--endurance", "8km", "--end", "home", "-o",
                                base + "/out"});
  EXPECT_EQ(e.exit_code, 2) << e.err;
  EXPECT_EQ(test::list_dir(base).size(), 0u);
}

}  // namespace
