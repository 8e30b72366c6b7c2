#pragma once
// The paper's experiments (Section V, Tables I, II and III) on our maps, as a library call
// (`heatcover bench paper` formats the result). No GDAL here: the real-scene map comes in
// as a HeatGraph.
//
// Maps: "scene" (the paper's 19 x 20 City Park; ours is a 19 x 20 real-scene heat map or,
// by default, the documented stand-in scene_standin()), and seeded random 50 x 50 and
// 100 x 100 maps of both kinds of plan/RandomMaps.hpp (a new map every trial).
// Settings exactly as the paper: n = 1 with d_m = 90/150 (scene), 250/550 (50 x 50),
// 1100/2100 (100 x 100); n = 6 with d_m = 180/300, 450/1050, 1800/4200, each UAV getting
// d_m / 6. In a trial every algorithm gets the same map and the same random start cells.
#include <cstdint>
#include <string>
#include <vector>

#include "core/Progress.hpp"
#include "plan/HeatGraph.hpp"
#include "plan/Planner.hpp"
#include "plan/PlannerRegistry.hpp"
#include "plan/RandomMaps.hpp"

namespace heatcover::plan {

struct Stat {
  double mean = 0;
  double std = 0;  // sample standard deviation (0 for one value)
  int count = 0;
};
Stat make_stat(const std::vector<double>& values);

// One column of the paper's tables.
struct PaperSetting {
  std::string map;     // "scene", "50x50", "100x100"
  MapKind kind = MapKind::Independent;  // for random maps
  int rows = 0, cols = 0;
  int uavs = 1;
  double d_m = 0;      // fleet total; each UAV gets d_m / uavs
};

// The paper's twelve columns per random-map kind (the scene columns once).
std::vector<PaperSetting> paper_settings();

struct PaperCell {
  PaperSetting setting;
  std::string algorithm;
  Stat sigma, reward, bound_ratio, wall_ms;
  // Table III (scene columns with the larger d_m only): time to reach R = 200/400/600/800,
  // over the trials that reach it (count = how many did).
  std::vector<Stat> time_to_r;
};

struct PaperBenchOptions {
  int trials = 20;
  uint64_t seed = 1;
  std::vector<std::string> algorithms = paper_planner_names();  // the paper's four (plan/Planners.cpp)
  PlannerOptions planner;
  HeatGraph scene;  // empty (0 x 0): scene_standin()
  double speed_mps = 15, hover_s = 2, cell_size_m = 40;
  // Also every algorithm with Uav::return_to_start on the same maps and starts, as a
  // column named "<algorithm>+return" (the way home counts against d_m).
  bool return_variants = false;
};

inline const std::vector<double>& table3_targets() {
  static const std::vector<double> t = {200, 400, 600, 800};
  return t;
}

struct PaperBenchResult {
  std::vector<PaperCell> cells;
  int trials = 0;
  double seconds = 0;
};

// --trials from 1 to 100000, known algorithms, the planner's limits (plan::validate of
// PlannerOptions): one line each, Error(Usage) naming the open stage (DefaultStage "bench"). run_paper_bench calls it.
void validate(const PaperBenchOptions& options);

PaperBenchResult run_paper_bench(const PaperBenchOptions& options, const ProgressFn& progress);

// The default scene: the clustered generator, 19 x 20, seed 2022 (see README).
HeatGraph scene_standin();

// Parameter study for SVReC's defaults: mean R / bound over all columns (both random-map
// kinds and the scene) for each r_th, box and fleet order.
struct SweepPoint {
  double r_th = 0;
  int box = 0;
  FleetOrder order = FleetOrder::RoundRobin;
  std::string algorithm;
  double mean_bound_ratio = 0;
  double mean_reward_n1 = 0, mean_reward_n6 = 0;
};
std::vector<SweepPoint> run_parameter_sweep(const PaperBenchOptions& options, const ProgressFn& progress);

}  // namespace heatcover::plan
