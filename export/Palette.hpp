#pragma once
// Colours shared by KML styles and the quick-look PNG, so a UAV has the same colour
// everywhere. UAVs get cool, saturated colours (no reds, oranges or yellows) so that they
// stand out on the yellow-orange-red heat scale.
#include <array>
#include <cstdio>
#include <string>

namespace heatcover::out {

struct Rgb {
  unsigned char r, g, b;
};

inline Rgb uav_colour(int uav) {
  static const std::array<Rgb, 10> kPalette = {{{31, 119, 180}, {44, 160, 44}, {148, 103, 189},
                                                 {23, 190, 207}, {227, 119, 194}, {0, 0, 140},
                                                 {70, 70, 70}, {0, 128, 128}, {120, 200, 90},
                                                 {100, 60, 160}}};
  return kPalette[static_cast<size_t>((uav - 1) % 10 + 10) % 10];
}

// "#RRGGBBAA" as OGR style strings want it.
inline std::string ogr_colour(Rgb c, unsigned char alpha = 255) {
  char buf[16];
  std::snprintf(buf, sizeof buf, "#%02X%02X%02X%02X", c.r, c.g, c.b, alpha);
  return buf;
}

// The heat colour scale (shared by the cells of the KML and the quick look), ColorBrewer
// YlOrRd: pale yellow (0, nobody) through orange to dark red (1, people in danger).
inline Rgb heat_colour(double heat) {
  static const std::array<Rgb, 5> kStops = {{{255, 255, 204}, {254, 217, 118}, {253, 141, 60},
                                              {227, 26, 28}, {128, 0, 38}}};
  if (!(heat > 0)) return kStops[0];
  if (heat >= 1) return kStops[4];
  const double t = heat * 4;
  const int i = static_cast<int>(t);
  const double f = t - i;
  auto mix = [&](unsigned char a, unsigned char b) {
    return static_cast<unsigned char>(a + (b - a) * f + 0.5);
  };
  return {mix(kStops[i].r, kStops[i + 1].r), mix(kStops[i].g, kStops[i + 1].g),
          mix(kStops[i].b, kStops[i + 1].b)};
}

}  // namespace heatcover::out
