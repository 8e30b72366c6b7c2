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
#include "pipeline/FlightBudget.hpp"
#include "plan/Detection.hpp"
#include "plan/DetectionPlan.hpp"
#include "plan/Metrics.hpp"
#include "plan/Planner.hpp"
#include "plan/Separation.hpp"
#include "plan/VehicleModel.hpp"
#include "plan/Wind.hpp"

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
  // Per UAV, the `name` of its launch site (--launch-file), for file names; may be empty.
  std::vector<std::string> launch_site_names;
  uint64_t seed = 1;
  double altitude_m = 40;
  double speed_mps = 15;
  double hover_s = 2;
  // The rest of the flight-time model (acceleration, climb, take-off, turns): times,
  // eta_s and duration_s come from it (plan/VehicleModel.hpp); its cruise speed and hover
  // are speed_mps and hover_s above. plan::VehicleProfile{} is the paper's model.
  plan::VehicleProfile vehicle = plan::default_quadcopter();
  // Every route ends at its launch cell and the way back counts (the default: a mission
  // flown as exported ends at home within its budget). false = the paper's open routes.
  bool return_to_launch = true;
  // Kept back from every endurance (--reserve 20%, 1km, 3min).
  Reserve reserve;
  // --max-range: no waypoint farther (ground metres) from its UAV's launch cell centre; 0 =
  // no limit. With several launch sites, only cells within range of every site are
  // planned (the intersection of the range disks, convex, so straight legs stay in range).
  double max_range_m = 0;
  // --camera-hfov / --camera-vfov (degrees, 0 = not given): warns when the footprint at
  // altitude_m does not contain a cell.
  double camera_hfov_deg = 0, camera_vfov_deg = 0;
  // UAVs sharing a launch cell: the k-th (0-based, in UAV order) flies at altitude_m +
  // k x altitude_step_m and takes off k x stagger_s after the first.
  double altitude_step_m = 0;
  double stagger_s = 0;
  // Refuse (ExitCode::Infeasible) a plan whose minimum separation is below this; 0 = none.
  double min_separation_m = 0;
  // --no-fly: polygons (any OGR layer, any CRS) rasterised with ALL_TOUCHED onto the grid
  // (geo/MissionVectors.hpp); no waypoint in, and no segment through, a no-fly cell.
  std::string no_fly_path;
  // --sorties K: every UAV flies K closed routes from its launch (return implied), each
  // within its endurance, turnaround_s on the ground between them (plan/Sorties.hpp).
  int sorties = 1;
  double turnaround_s = 0;
  // --covered SOURCE (repeatable): cells searched before (a mission record, routes, a
  // flown track; pipeline/CoveredCells.hpp) earn nothing and are flown over as transits;
  // with a detection model below POD 1 their value is scaled by (1 - POD) per earlier pass.
  std::vector<std::string> covered_sources;
  // --footprint: the camera swath's width for flown tracks; 0 = the cell size.
  double footprint_m = 0;
  // --resume POSITIONS: the listed UAVs are re-planned from where they are, with what they
  // have left, back to their launch cell; the others are dropped (pipeline/ResumePositions.hpp).
  std::string resume_path;
  plan::PlannerOptions planner;
  // ---- wind and launch spacing (pipeline/WindAndLaunch.hpp)
  // --wind: budgets bounded for this speed from any direction, times in it (plan/Wind.hpp).
  plan::Wind wind;
  // --pod, --sweep-width, --subject (docs/detection.md): Kind::None plans as if every pass
  // detected (POD 1), today's plans.
  plan::DetectionModel detection;
};

// ---- detection (docs/detection.md): the model's inputs and what the plan finds.
struct MissionDetection {
  bool active = false;   // a detection option was given
  bool certain = true;   // POD 1 everywhere: today's planning (and --covered as today)
  plan::DetectionPlanInput input;          // r_i, POD per pass, earlier passes (when not certain)
  std::vector<double> miss_before;         // prod(1 - POD) of the --covered passes per cell (empty: none)
  std::vector<uint16_t> passes_before;     // --covered passes per cell
  std::vector<double> poa;                 // --subject one
  plan::DetectionReport report;
  plan::DetectionPlanStats stats;
};

struct CoveredSourceCount {
  std::string source;  // as given
  std::string kind;    // record, routes, track
  long cells = 0;      // cells of the grid it marks (with or without heat)
};

struct PlannedMission {
  geo::HeatRaster heat;
  plan::HeatGraph graph;
  // One vehicle per UAV and sortie, sortie-major (plan/Sorties.hpp); without --sorties one
  // per UAV. plan, metrics and routes.uavs are in this order.
  plan::Fleet fleet;
  int uav_count = 0;
  plan::Plan plan;
  plan::PlanMetrics metrics;
  std::vector<std::string> no_fly_wkt;  // --no-fly polygons in WGS84 (for geofences)
  out::RoutesDocument routes;
  plan::Separation separation;  // between UAVs on one layer at one time
  // --covered: per source, and the cells with heat taken as searched before this plan.
  std::vector<CoveredSourceCount> covered_from;
  long precovered_cells = 0;
  // --resume: the 1-based UAV number of each planned route (empty = 1..n), each UAV's
  // endurance (its endurance_left), and the time of the positions on the first mission's clock (-1 = unknown).
  std::vector<int> uav_ids;
  std::vector<heatcover::Budget> uav_endurance;
  long long resumes_mission = 0;
  double resumes_at_s = -1;
  // ---- wind and launch spacing (pipeline/WindAndLaunch.hpp)
  // --wind: per vehicle its flight in the wind (the given direction, or its worst) and in
  // the direction worst for it; empty without --wind.
  std::vector<plan::WindFlight> wind_flights, worst_flights;
  double grid_north_deg = 0;
  // --stagger: take-offs were delayed so that arrivals at a shared launch are spaced.
  bool launches_spaced = false;
  MissionDetection detection;
};

// The checks of the option values and their combinations (fleet size, budgets, launches,
// ranges, sorties, the planner's limits), one line each, Error(Usage) naming the open stage (DefaultStage "plan").
// plan_mission calls it first.
void validate(const PlanOptions& options);

// Reads options.heat_path and plans. Throws Error: Usage (bad option values), Input/Data/
// Crs (the raster), Infeasible (launch outside the grid or on no-data, endurance too short
// for one step).
PlannedMission plan_mission(const PlanOptions& options, const ProgressFn& progress);
// The same with a heat raster already in memory (run).
PlannedMission plan_mission(geo::HeatRaster heat, const PlanOptions& options, const ProgressFn& progress);

// "uav 2" or, with several sorties, "uav 2 sortie 3" for vehicle v of the fleet.
std::string vehicle_label(const PlannedMission& m, size_t v);

// Builds the fleet (start cells, budgets) for a graph on `grid`; exposed for tests.
plan::Fleet make_fleet(const plan::HeatGraph& graph, const geo::CellGrid& grid,
                       const PlanOptions& options);

// The minimum separation of the planned fleet (plan/Separation.hpp), from the routes'
// etas and the cell centres in the grid CRS.
plan::Separation fleet_separation(const PlannedMission& mission);

// The routes document (WGS84 coordinates of cell centres, per-waypoint lengths and times,
// fleet totals from the independent metrics).
out::RoutesDocument make_routes_document(const PlannedMission& mission, const PlanOptions& options);

}  // namespace heatcover::pipeline
