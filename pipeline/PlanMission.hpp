#pragma once
// The plan stage as a library call: heat raster + fleet parameters -> routes document.
// `heatcover plan` and `heatcover run` both call plan_mission; it never prints or exits.
// GDAL-dependent glue (reading the raster, launch points in lon/lat, WGS84 output) lives
// here so that plan/ stays free of GDAL.
#include <cstdint>
#include <string>
#include <utility>
#include <vector>

#include "core/Progress.hpp"
#include "core/Units.hpp"
#include "export/RoutesGeoJson.hpp"
#include "geo/HeatRaster.hpp"
#include "plan/Metrics.hpp"
#include "plan/Planner.hpp"

namespace heatcover::pipeline {

struct PlanOptions {
  std::string heat_path;                 // "-" = stdin (a streamable GeoTIFF)
  int uavs = 1;
  std::vector<heatcover::Budget> endurance;  // one for every UAV, or one per UAV
  std::string algorithm = "best";
  // Start cells: launch points (WGS84 lon/lat), or grid cells (row, col), one for every
  // UAV or one per UAV; with neither, random usable cells drawn from `seed`.
  std::vector<std::pair<double, double>> launch_lonlat;
  std::vector<std::pair<int, int>> start_cells;
  uint64_t seed = 1;
  double altitude_m = 40;
  double speed_mps = 15;
  double hover_s = 2;
  bool return_to_launch = false;
  // --no-fly: polygons (any OGR layer, any CRS) rasterised with ALL_TOUCHED onto the grid
  // (geo/MissionVectors.hpp); no waypoint in, and no segment through, a no-fly cell.
  std::string no_fly_path;
  plan::PlannerOptions planner;
  std::string stage = "plan";
};

struct PlannedMission {
  geo::HeatRaster heat;
  plan::HeatGraph graph;
  plan::Fleet fleet;
  plan::Plan plan;
  plan::PlanMetrics metrics;
  std::vector<std::string> no_fly_wkt;  // --no-fly polygons in WGS84 (for geofences)
  out::RoutesDocument routes;
};

// Reads options.heat_path and plans. Throws Error: Usage (bad option values), Input/Data/
// Crs (the raster), Infeasible (launch outside the grid or on no-data, endurance too short
// for one step).
PlannedMission plan_mission(const PlanOptions& options, const ProgressFn& progress);
// The same with a heat raster already in memory (run).
PlannedMission plan_mission(geo::HeatRaster heat, const PlanOptions& options, const ProgressFn& progress);

// Builds the fleet (start cells, budgets) for a graph on `grid`; exposed for tests.
plan::Fleet make_fleet(const plan::HeatGraph& graph, const geo::CellGrid& grid,
                       const PlanOptions& options);

// The routes document (WGS84 coordinates of cell centres, per-waypoint lengths and times,
// fleet totals from the independent metrics).
out::RoutesDocument make_routes_document(const PlannedMission& mission, const PlanOptions& options);

}  // namespace heatcover::pipeline
