// out::validate and out::firmware_from_name (export/ExportOptionsCheck.cpp): the export
// options' checks as library calls, with the command line's messages.
#include <gtest/gtest.h>

#include "core/Error.hpp"
#include "export/Export.hpp"
#include "support/TestSupport.hpp"
#include "core/ErrorContext.hpp"

using namespace heatcover;

namespace {
std::string usage_error(const out::ExportOptions& o) { return test::usage_error([&] { out::validate(o); }); }
}  // namespace

TEST(ExportOptionsCheck, RangesAndTheDem) {
  out::ExportOptions o;
  EXPECT_NO_THROW(out::validate(o));
  o.uav = -1;
  EXPECT_NE(usage_error(o).find("export: --uav must be 1 or more"), std::string::npos);
  o = {};
  o.altitude_m = 0;
  EXPECT_NE(usage_error(o).find("--altitude must be positive"), std::string::npos);
  o = {};
  o.speed_mps = -3;
  EXPECT_NE(usage_error(o).find("--speed must be positive"), std::string::npos);
  o = {};
  o.hover_s = -1;
  EXPECT_NE(usage_error(o).find("--hover must not be negative"), std::string::npos);
  o = {};
  o.amsl = true;
  {
    const ScopedStage run("run");  // the caller's stage names the error
    EXPECT_NE(usage_error(o).find("run: --amsl needs --dem FILE"), std::string::npos);
  }
  o.dem_path = "dem.tif";
  EXPECT_NO_THROW(out::validate(o));
}

TEST(ExportOptionsCheck, WaypointCeilingAndDjiAircraft) {
  out::ExportOptions o;
  o.max_waypoints = 1;
  EXPECT_NE(usage_error(o).find("export: --max-waypoints must be 2 or more"), std::string::npos);
  o.max_waypoints = 2;
  EXPECT_NO_THROW(out::validate(o));
  o = {};
  o.dji_drone = "M30T";  // case-insensitive
  EXPECT_NO_THROW(out::validate(o));
  o.dji_app = "fly";
  EXPECT_NE(usage_error(o).find("--dji-drone m30t (Matrice 30T) flies with DJI Pilot 2, not DJI Fly"), std::string::npos);
  o = {};
  o.dji_drone = "inspire3";
  {
    const ScopedStage run("run");
    EXPECT_NE(usage_error(o).find("run: --dji-drone 'inspire3': unknown aircraft"), std::string::npos);
  }
}

// The routes are never read when an option is out of range.
TEST(ExportOptionsCheck, ExportRoutesChecksFirst) {
  out::RoutesDocument empty;  // no UAV: a data error, were the options accepted
  out::ExportOptions o;
  o.speed_mps = 0;
  try {
    out::export_routes(empty, "/nonexistent/out.kml", o);
    FAIL();
  } catch (const Error& e) {
    EXPECT_EQ(e.code(), ExitCode::Usage) << e.what();
  }
}

TEST(ExportOptionsCheck, FirmwareNames) {
  EXPECT_EQ(out::firmware_from_name("ardupilot"), out::Firmware::ArduPilot);
  EXPECT_EQ(out::firmware_from_name("apm"), out::Firmware::ArduPilot);
  EXPECT_EQ(out::firmware_from_name("PX4"), out::Firmware::Px4);
  try {
    const ScopedStage run("run");
    out::firmware_from_name("betaflight");
    FAIL();
  } catch (const Error& e) {
    EXPECT_EQ(e.code(), ExitCode::Usage);
    EXPECT_STREQ(e.what(), "run: --firmware must be ardupilot or px4, got 'betaflight'");
  }
}
