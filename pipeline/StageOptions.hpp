#pragma once
// The command-line options of every stage, each declared once (a function adding them to
// an options_description, bound to the stage's library options struct) and used by the
// stage's own command, by `run` (which takes the options of every stage it runs) and by the
// benchmarks that share them. Parsing only: text -> values (units, names); the range and
// consistency checks are the library's validate() (geo/Tiler.hpp, classify/Classify.hpp,
// pipeline/PlanMission.hpp, export/Export.hpp, pipeline/RunMission.hpp).
//
//   tile group      --cell-size -t_srs --src-nodata --max-pixels-per-cell --threads + grid
//                   (info, tile, classify, run)
//   classify group  --labels --model --profile ... (classify, run)
//   flight group    --altitude --speed --hover (plan, export; run: plan's)
//   plan group      --uavs --endurance --launch ... (plan, run, bench sorties)
//   search options  --seed --order --time-limit --iterations --r-th --box --threads
//                   (plan, run, bench paper, bench best, bench top)
//   export group    --firmware --amsl --dem --end --camera (export, run; export also --uav --heat)
//   common          -q -v --progress --overwrite -of -co --config --config-file (Cli.hpp)
#include <cstdint>
#include <string>
#include <vector>

#include "classify/Classify.hpp"
#include "export/Export.hpp"
#include "geo/Tiler.hpp"
#include "pipeline/Cli.hpp"
#include "pipeline/GridCli.hpp"
#include "pipeline/PlanMission.hpp"

namespace heatcover::cli {

// Which options a stage declares: a command declares all of them, `run` leaves out the
// per-stage inputs and outputs (it names those files itself) and the ones another stage
// of run already declares (--seed, --threads, --altitude, --speed, --hover).
enum class StageScope { Command, Run };

// --cell-size with units (core/Units.hpp); errors name the stage open (the command).
double cell_size_option(const std::string& text);

// --threads N | ALL_CPUS (tile, classify, plan, run, bench best and top): declared into
// desc, bound to `threads`; threads_option gives the number (core/Threads.hpp
// parse_threads; an empty --threads '' is refused).
void add_threads_option(po::options_description& desc, std::string& threads);
int threads_option(const po::variables_map& vm, const std::string& threads);

// --max-pixels-per-cell N: samples per cell side, for tile's statistics (0 = up to 128) or
// classify's features (default 32, 0 = every pixel); one name, one meaning.
enum class PixelsFor { Statistics, Features };
void add_max_pixels_option(po::options_description& desc, int& value, PixelsFor what);

// ---- tile group (info, tile, classify, run)
struct TileCli {
  std::string cell_size = "40m";
  std::string t_srs;
  std::string src_nodata;  // --src-nodata VALUE
  int max_pixels = 0;      // --max-pixels-per-cell (info and tile; classify has its own)
  GridCli grid;            // --grid-origin, --grid-crs, --grid-from, --srcwin, --projwin
  std::string threads;     // --threads N | ALL_CPUS (empty: GDAL_NUM_THREADS, else ALL_CPUS)
};
struct TileScope {
  bool max_pixels = true;  // declare --max-pixels-per-cell (classify declares its own)
  bool threads = true;     // declare --threads (info reads no pixels)
};
void add_tile_options(po::options_description& desc, TileCli& t, TileScope scope);
// Parses the units into grid, read and threads (threads may be null for info).
void finish_tile_options(const TileCli& t, const po::variables_map& vm, geo::GridOptions& grid,
                         geo::PixelReadOptions& read, int* threads);

// ---- classify group (classify, run); includes the tile group (classify tiles IMAGE here)
struct ClassifyCli {
  classify::ClassifyOptions options;
  TileCli tile;
  std::string reduce;
  bool no_context = false;
  bool no_window = false;
  bool cv_cells = false;
  bool no_balance = false;
  bool no_pair_weights = false;
  bool no_unknown = false;
  std::string heat_from = "argmax";
  std::vector<std::string> labels;  // --labels, repeatable
  bool footprints = false;          // --footprints (classify/Footprints.hpp)
};
void add_classify_options(po::options_description& desc, ClassifyCli& c, StageScope scope);
// Parses the units and names; errors name the stage open (the command).
void finish_classify_options(ClassifyCli& c, const po::variables_map& vm, const CommonOptions& common);

// ---- flight group (plan, export): unset strings keep the default (plan: 40m and the
// vehicle profile's; export: the routes file's).
struct FlightCli {
  std::string altitude, speed, hover;
};
enum class FlightFor { Plan, Export };
void add_flight_options(po::options_description& desc, FlightCli& f, FlightFor what);

// ---- search options (plan, run, bench paper, best, top): one declaration each.
void add_seed_option(po::options_description& desc, uint64_t& seed, const char* help);
void add_order_option(po::options_description& desc, std::string& order);
void add_time_limit_option(po::options_description& desc, std::string& time_limit, const char* help);
void add_iterations_option(po::options_description& desc, long& iterations, const char* help);
void add_exchange_every_option(po::options_description& desc, long& exchange_every);
void add_svrec_options(po::options_description& desc, plan::PlannerOptions& planner);  // --r-th, --box
// "sequential" | "round-robin"
plan::FleetOrder order_option(const std::string& text);
// --time-limit (units) and --iterations into planner: --iterations alone is a fixed amount
// of work (no time limit), the same plan on every machine.
void finish_search_options(plan::PlannerOptions& planner, const po::variables_map& vm, const std::string& time_limit,
                           long iterations);

// --algorithm (plan: one; bench paper and speed: repeatable), --return (plan, bench paper,
// bench best), --trials (bench paper, best, sorties), --sizes and --kinds (bench best and
// sorties): one declaration each, the value semantic (default, composing) the caller's.
void add_algorithm_option(po::options_description& desc, po::value_semantic* value, const std::string& help);
void add_return_option(po::options_description& desc, bool& value, const char* help);
void add_trials_option(po::options_description& desc, int& trials, const char* help);
void add_map_options(po::options_description& desc, std::string& sizes, std::string& kinds, const char* sizes_help,
                     const char* kinds_help);

// ---- plan group (plan, run, bench sorties)
struct PlanCli {
  pipeline::PlanOptions options;
  FlightCli flight;
  std::string order = "sequential", time_limit = "2s";
  long iterations = -1;
  std::vector<std::string> endurance, launch, start_cell;
  std::string launch_file;
  std::string record;  // --record FILE.sqlite: append the mission (plan, run)
  bool with_return = false, no_return = false;
  std::string reserve = "0";
  std::string vehicle;  // --vehicle FILE or built-in name
  std::string threads;  // --threads N or ALL_CPUS (empty: GDAL_NUM_THREADS, else ALL_CPUS)
  std::string max_range, camera_hfov, camera_vfov, altitude_step, stagger, min_separation;
  std::string turnaround = "0";  // --turnaround (with --sorties)
  std::string footprint;  // --footprint (with --covered)
  std::string wind;       // --wind SPEED[@FROM] (pipeline/WindAndLaunch.hpp)
  std::string pod, sweep_width, subject;  // detection (docs/detection.md)
};

void add_plan_options(po::options_description& desc, PlanCli& p, StageScope scope);
void finish_plan_options(PlanCli& p, const po::variables_map& vm);

// ---- export group (export, run)
struct ExportCli {
  out::ExportOptions options;
  FlightCli flight;  // export only (run: plan's --altitude, --speed, --hover)
  std::string firmware, end;
  int max_waypoints = 0;  // --max-waypoints (0: not given)
};
void add_export_options(po::options_description& desc, ExportCli& e, StageScope scope);
void finish_export_options(ExportCli& e, const po::variables_map& vm, const CommonOptions& common);

// The stderr lines that close `plan` and `run`: fleet totals, then one line per UAV.
std::vector<std::string> plan_summary_lines(const pipeline::PlannedMission& m);

}  // namespace heatcover::cli
