// --vehicle profiles: the bundled file is the built-in default, both formats read, bad
// profiles refused with one-line errors naming the file and the line or key.
#include <gtest/gtest.h>

#include <fstream>

#include "core/Error.hpp"
#include "pipeline/VehicleProfileFile.hpp"
#include "support/TestSupport.hpp"

using namespace heatcover;

namespace {
const std::string kBundled = std::string(HEATCOVER_SAMPLES) + "/vehicles/quadcopter.ini";

void expect_same(const plan::VehicleProfile& a, const plan::VehicleProfile& b) {
  EXPECT_EQ(a.name, b.name);
  EXPECT_DOUBLE_EQ(a.cruise_speed_mps, b.cruise_speed_mps);
  EXPECT_DOUBLE_EQ(a.accel_mps2, b.accel_mps2);
  EXPECT_DOUBLE_EQ(a.decel_mps2, b.decel_mps2);
  EXPECT_DOUBLE_EQ(a.climb_mps, b.climb_mps);
  EXPECT_DOUBLE_EQ(a.descent_mps, b.descent_mps);
  EXPECT_DOUBLE_EQ(a.hover_s, b.hover_s);
  EXPECT_DOUBLE_EQ(a.takeoff_s, b.takeoff_s);
  EXPECT_DOUBLE_EQ(a.landing_s, b.landing_s);
  EXPECT_DOUBLE_EQ(a.turn_speed_mps, b.turn_speed_mps);
}

std::string error_of(const std::string& text) {
  try {
    pipeline::parse_vehicle_profile(text, "v.ini");
  } catch (const Error& e) {
    EXPECT_EQ(e.code(), ExitCode::Data) << e.what();
    return e.message();
  }
  return "accepted";
}
}  // namespace

TEST(VehicleProfile, BundledFileIsTheBuiltInDefault) {
  expect_same(pipeline::read_vehicle_profile(kBundled), plan::default_quadcopter());
  expect_same(pipeline::read_vehicle_profile("quadcopter"), plan::default_quadcopter());
  EXPECT_EQ(pipeline::read_vehicle_profile("paper").name, "paper");
}

TEST(VehicleProfile, IniAndJsonGiveTheSameProfile) {
  const auto ini = pipeline::parse_vehicle_profile(
      "; hexacopter\n[vehicle]\nname = hexa\ncruise_speed_mps = 10\naccel_mps2 = 1.5 # slow\nlanding_s=20\n", "h.ini");
  const auto json = pipeline::parse_vehicle_profile(
      R"({"name": "hexa", "cruise_speed_mps": 10, "accel_mps2": 1.5, "landing_s": 20})", "h.json");
  expect_same(ini, json);
  EXPECT_DOUBLE_EQ(ini.accel_mps2, 1.5);
  EXPECT_DOUBLE_EQ(ini.decel_mps2, 2.5);  // left out: the default's
}

TEST(VehicleProfile, BadProfilesAreRefused) {
  EXPECT_NE(error_of("acel_mps2 = 2").find("unknown key 'acel_mps2'"), std::string::npos);
  EXPECT_NE(error_of("x\n\naccel_mps2 = fast").find("line 1"), std::string::npos);
  EXPECT_NE(error_of("accel_mps2 = fast").find("not a number"), std::string::npos);
  EXPECT_NE(error_of("accel_mps2 = 0").find("accel_mps2 must be positive"), std::string::npos);
  EXPECT_NE(error_of("hover_s = -1").find("hover_s"), std::string::npos);
  EXPECT_NE(error_of("hover_s = 1\nhover_s = 2").find("twice"), std::string::npos);
  EXPECT_NE(error_of("turn_speed_mps = 20").find("above cruise"), std::string::npos);
  EXPECT_NE(error_of("[battery]\n").find("section"), std::string::npos);
  EXPECT_NE(error_of("   \n").find("empty"), std::string::npos);
  EXPECT_NE(error_of("{\"accel_mps2\": \"2\"}").find("must be a number"), std::string::npos);
  EXPECT_NE(error_of("{\"accel_mps2\": [2]}").find("not a number"), std::string::npos);
  EXPECT_NE(error_of("{\"accel_mps2\": 2").find("JSON"), std::string::npos);
  EXPECT_NE(error_of("accel_mps2 = nan").find("accel_mps2"), std::string::npos);
}

TEST(VehicleProfile, CommandLineRefusesABadProfileWithOneLine) {
  const std::string dir = test::temp_dir("vehicle");
  {
    std::ofstream(dir + "/bad.ini") << "cruise_speed_mps = 12\ndecel_mps2 = -3\n";
  }
  const std::string heat = dir + "/none.tif";  // never read: the profile is refused first
  auto r = test::run_heatcover({"plan", heat, "-o", dir + "/r.geojson", "--endurance", "8km", "--vehicle",
                                dir + "/bad.ini"});
  EXPECT_EQ(r.exit_code, 4) << r.err;
  EXPECT_EQ(r.err, "ERROR: plan: " + dir + "/bad.ini: decel_mps2 must be positive\n");
  auto missing = test::run_heatcover({"plan", heat, "-o", dir + "/r.geojson", "--endurance", "8km", "--vehicle",
                                      dir + "/nope.ini"});
  EXPECT_EQ(missing.exit_code, 3) << missing.err;
  EXPECT_EQ(test::list_dir(dir), std::vector<std::string>{"bad.ini"});
}
