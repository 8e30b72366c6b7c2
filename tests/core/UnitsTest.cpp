#include "core/Units.hpp"

#include <gtest/gtest.h>

#include "core/Error.hpp"

using namespace heatcover;

TEST(Units, LengthsWithAndWithoutUnits) {
  EXPECT_DOUBLE_EQ(parse_length_m("40"), 40);
  EXPECT_DOUBLE_EQ(parse_length_m("40m"), 40);
  EXPECT_DOUBLE_EQ(parse_length_m("10.8km"), 10800);
  EXPECT_DOUBLE_EQ(parse_length_m(" 2 km "), 2000);
  EXPECT_NEAR(parse_length_m("100ft"), 30.48, 1e-9);
}

TEST(Units, DurationsIncludingCompound) {
  EXPECT_DOUBLE_EQ(parse_duration_s("90"), 90);
  EXPECT_DOUBLE_EQ(parse_duration_s("90s"), 90);
  EXPECT_DOUBLE_EQ(parse_duration_s("25min"), 1500);
  EXPECT_DOUBLE_EQ(parse_duration_s("1h30min"), 5400);
  EXPECT_DOUBLE_EQ(parse_duration_s("1.5h"), 5400);
}

TEST(Units, BudgetKindFollowsTheUnit) {
  EXPECT_EQ(parse_budget("10.8km").kind, Budget::Kind::Length);
  EXPECT_DOUBLE_EQ(parse_budget("10.8km").value, 10800);
  EXPECT_EQ(parse_budget("25min").kind, Budget::Kind::Duration);
  EXPECT_DOUBLE_EQ(parse_budget("25min").value, 1500);
  EXPECT_EQ(parse_budget("5000").kind, Budget::Kind::Length);
}

TEST(Units, TyposAreUsageErrorsNamingTheOption) {
  for (const char* bad : {"10kmm", "km", "", "abc", "10 k", "nan", "inf", "1e999", "10km5"}) {
    try {
      parse_length_m(bad, "endurance");
      FAIL() << "accepted '" << bad << "'";
    } catch (const Error& e) {
      EXPECT_EQ(e.code(), ExitCode::Usage) << bad;
      EXPECT_NE(std::string(e.what()).find("--endurance"), std::string::npos) << e.what();
    }
  }
  EXPECT_THROW(parse_duration_s("25mins"), Error);
  EXPECT_THROW(parse_duration_s("10km"), Error);
}

TEST(Units, SpeedsAndCoordinates) {
  EXPECT_DOUBLE_EQ(parse_speed_mps("15"), 15);
  EXPECT_DOUBLE_EQ(parse_speed_mps("15m/s"), 15);
  EXPECT_NEAR(parse_speed_mps("54km/h"), 15, 1e-12);
  auto ll = parse_lonlat("-72.25,18.55");
  EXPECT_DOUBLE_EQ(ll.first, -72.25);
  EXPECT_DOUBLE_EQ(ll.second, 18.55);
  EXPECT_THROW(parse_lonlat("18.55"), Error);
  EXPECT_THROW(parse_lonlat("200,10"), Error);
  EXPECT_THROW(parse_lonlat("10,95"), Error);
  auto rc = parse_rowcol("3,4");
  EXPECT_EQ(rc.first, 3);
  EXPECT_EQ(rc.second, 4);
  EXPECT_THROW(parse_rowcol("-1,4"), Error);
  EXPECT_THROW(parse_rowcol("1.5,4"), Error);
}
