#pragma once
// `plan --resume POSITIONS`: where the UAVs still flying are, read from any OGR point layer
// (GeoJSON, GeoPackage, a CSV with lon/lat columns) with the fields
//   uav             1-based UAV number (required, each at most once)
//   endurance_left  what it has left: a length (3.2km) or a flight time (11min); optional,
//                   default its full endurance
//   sortie          the sortie it is flying (optional, default 1; kept for the record)
//   mission, time_s optional: the mission and the time on its clock the positions are from
//                   (missions --positions-at writes them), recorded with the resumed plan
// Points in the layer's CRS (WGS84 when it has none).
#include <optional>
#include <string>
#include <vector>

#include "core/Units.hpp"

namespace heatcover::pipeline {

struct UavPosition {
  int uav = 1;
  double lon = 0, lat = 0;
  std::optional<heatcover::Budget> endurance_left;
  int sortie = 1;
};

struct UavPositions {
  std::vector<UavPosition> uavs;   // in file order
  long long mission = 0;           // 0 = not given
  double time_s = -1;              // -1 = not given
};

// Throws Error(Input) when unreadable, Error(Data) for a missing or bad uav field, a
// duplicated uav, a bad endurance_left or sortie, a geometry that is not a point, no point.
UavPositions read_positions(const std::string& path);

}  // namespace heatcover::pipeline
