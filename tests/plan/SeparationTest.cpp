// Minimum separation on constructed two-UAV cases whose answer is known.
#include <gtest/gtest.h>

#include <cmath>

#include "plan/Separation.hpp"

using namespace heatcover::plan;

namespace {
FlightTrack track(double x0, double y0, double x1, double y1, double start, double alt = 40) {
  FlightTrack t;
  t.altitude_m = alt;
  t.start_s = start;
  t.x_m = {x0, x1};
  t.y_m = {y0, y1};
  t.eta_s = {start + 2, start + 12};  // 2 s climb, 10 s leg
  t.hold_s = {0, 3};
  t.end_s = start + 20;
  return t;
}
}  // namespace

TEST(Separation, TwoUavsPassingTwentyMetresApart) {
  // Opposite directions on parallel lines 20 m apart, level at t = 2 + 5 s.
  const Separation s = min_separation({track(0, 0, 100, 0, 0), track(100, 20, 0, 20, 0)}, 0.1);
  EXPECT_TRUE(s.shared_layer);
  EXPECT_NEAR(s.min_m, 20, 1e-6);
  EXPECT_NEAR(s.time_s, 7, 0.11);
  EXPECT_EQ(s.a, 0);
  EXPECT_EQ(s.b, 1);
}

TEST(Separation, HoverAndClimbCountAtTheirPositions) {
  double x = 0, y = 0;
  const FlightTrack t = track(0, 0, 100, 0, 5);
  EXPECT_FALSE(track_position(t, 4.9, x, y));  // not yet airborne
  ASSERT_TRUE(track_position(t, 6, x, y));     // climbing over the launch
  EXPECT_EQ(x, 0);
  ASSERT_TRUE(track_position(t, 12, x, y));    // half-way along the leg
  EXPECT_NEAR(x, 50, 1e-9);
  ASSERT_TRUE(track_position(t, 18, x, y));    // hovering then descending at the end
  EXPECT_EQ(x, 100);
  EXPECT_FALSE(track_position(t, 25.1, x, y));  // landed
}

TEST(Separation, LayersAndStaggerSeparate) {
  // The same launch and the same route: together they are 0 m apart ...
  EXPECT_NEAR(min_separation({track(0, 0, 100, 0, 0), track(0, 0, 100, 0, 0)}).min_m, 0, 1e-9);
  // ... on two layers they never share one ...
  const Separation layers = min_separation({track(0, 0, 100, 0, 0, 40), track(0, 0, 100, 0, 0, 45)});
  EXPECT_FALSE(layers.shared_layer);
  EXPECT_TRUE(std::isinf(layers.min_m));
  // ... and 30 s apart they are never airborne together.
  EXPECT_FALSE(min_separation({track(0, 0, 100, 0, 0), track(0, 0, 100, 0, 30)}).shared_layer);
  // 5 s apart on the same route: 30 m at the second's take-off (the first 3 s into its leg),
  // but the second reaches the last cell at t = 17 while the first still hovers and descends
  // there (until t = 20): they meet.
  const Separation close = min_separation({track(0, 0, 100, 0, 0), track(0, 0, 100, 0, 5)}, 0.1);
  EXPECT_NEAR(close.min_m, 0, 0.01);
  EXPECT_GE(close.time_s, 17 - 0.11);
  FlightTrack a = track(0, 0, 100, 0, 0), b = track(0, 0, 100, 0, 5);
  a.end_s = 15;  // lands right after its hover
  b.end_s = 16;
  EXPECT_NEAR(min_separation({a, b}, 0.1).min_m, 20, 1.01);  // at t = 15: 100 against 80
}
