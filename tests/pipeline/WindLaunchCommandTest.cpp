// plan --wind and --stagger through the real binary on the Haiti sample's heat (fixture):
// six UAVs at two shared launch sites with layers, --min-separation and --stagger are
// accepted, with and without layers; every two arrivals at a shared launch (over it and on
// the ground) are at least the stagger apart in routes.geojson, read here with GDAL's JSON
// reader; the landing order is printed; an impossible headwind and bad --wind text are
// refused in one line with nothing written.
#include <gtest/gtest.h>

#include <cpl_json.h>

#include <cmath>
#include <filesystem>
#include <map>

#include "geo/Gdal.hpp"
#include "support/HaitiFixture.hpp"
#include "support/TestSupport.hpp"

using namespace heatcover;
using test::run_heatcover;

namespace {

struct Arrival {
  int uav = 0;
  int row = 0, col = 0;
  double over_s = 0, land_s = 0;
};

std::vector<Arrival> arrivals(const std::string& path) {
  CPLJSONDocument doc;
  EXPECT_TRUE(doc.Load(path));
  std::map<int, Arrival> by_uav;
  std::map<int, int> last_seq;
  const CPLJSONArray features = doc.GetRoot().GetArray("features");
  for (int i = 0; i < features.Size(); ++i) {
    const CPLJSONObject p = features[i].GetObj("properties");
    const int uav = p.GetInteger("uav");
    Arrival& a = by_uav[uav];
    a.uav = uav;
    if (features[i].GetObj("geometry").GetString("type") == "LineString") {
      a.land_s = p.GetDouble("land_s", -1);
      EXPECT_NEAR(a.land_s, p.GetDouble("start_s") + p.GetDouble("duration_s"), 1e-3);
      EXPECT_EQ(p.GetDouble("hold_s", -1), 0);
    } else if (!last_seq.count(uav) || p.GetInteger("seq") > last_seq[uav]) {
      last_seq[uav] = p.GetInteger("seq");
      a.over_s = p.GetDouble("eta_s");
      a.row = p.GetInteger("row");
      a.col = p.GetInteger("col");
    }
  }
  std::vector<Arrival> out;
  for (const auto& [uav, a] : by_uav) out.push_back(a);
  return out;
}

void expect_spaced(const std::vector<Arrival>& arr, double gap) {
  int shared = 0;
  for (size_t a = 0; a < arr.size(); ++a)
    for (size_t b = a + 1; b < arr.size(); ++b) {
      if (arr[a].row != arr[b].row || arr[a].col != arr[b].col) continue;
      ++shared;
      EXPECT_GE(std::fabs(arr[a].over_s - arr[b].over_s), gap - 1e-3) << "uav " << arr[a].uav << " and " << arr[b].uav;
      EXPECT_GE(std::fabs(arr[a].land_s - arr[b].land_s), gap - 1e-3) << "uav " << arr[a].uav << " and " << arr[b].uav;
    }
  EXPECT_EQ(shared, 6);  // three UAVs at each of the two sites
}

std::vector<std::string> sample_args(const test::HaitiFixture& h, const std::string& out) {
  return {"plan", h.heat, "--launch-file", h.launch, "--endurance", "8km", "--reserve", "20%", "--min-separation",
          "20m", "--stagger", "30s", "--iterations", "300", "-o", out};
}

}  // namespace

TEST(WindLaunchCommand, SampleArrivalsAreSpacedWithAndWithoutLayers) {
  const auto& h = test::haiti();
  const std::string dir = test::temp_dir("wind-launch-command");
  for (const bool layers : {true, false}) {
    const std::string out = dir + (layers ? "/layers.geojson" : "/one-layer.geojson");
    auto args = sample_args(h, out);
    if (layers) args.insert(args.end(), {"--altitude-step", "5m", "--wind", "8m/s@270deg"});
    const auto r = run_heatcover(args);
    ASSERT_EQ(r.exit_code, 0) << r.err;
    expect_spaced(arrivals(out), 30);
    EXPECT_NE(r.err.find("landing order at south river bed: uav 4 at t = "), std::string::npos) << r.err;
    if (layers) {
      EXPECT_NE(r.err.find("wind 8.0 m/s from 270 deg"), std::string::npos) << r.err;
      EXPECT_NE(r.err.find(" in the wind, worst from "), std::string::npos) << r.err;
    }
  }
}

TEST(WindLaunchCommand, ImpossibleHeadwindAndBadTextAreOneLine) {
  const auto& h = test::haiti();
  const std::string dir = test::temp_dir("wind-launch-refused");
  const std::string out = dir + "/routes.geojson";
  const std::pair<const char*, int> cases[] = {{"20m/s", 6}, {"20m/s@270deg", 6}, {"8m/s@400deg", 2}, {"8ms@W", 2}};
  for (const auto& [wind, code] : cases) {
    auto args = sample_args(h, out);
    args.insert(args.end(), {"--wind", wind});
    const auto r = run_heatcover(args);
    EXPECT_EQ(r.exit_code, code) << wind << ": " << r.err;
    EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << r.err;
    EXPECT_NE(r.err.find("--wind"), std::string::npos) << r.err;
    EXPECT_FALSE(std::filesystem::exists(out)) << wind;
  }
}
