#pragma once
// Command-line options of the classify and plan stages, declared once and used by their
// own commands and by `run` (which takes the options of every stage).
#include <string>
#include <vector>

#include "classify/Classify.hpp"
#include "pipeline/Cli.hpp"
#include "pipeline/GridCli.hpp"
#include "pipeline/PlanMission.hpp"

namespace heatcover::cli {

// --cell-size with units, positive; errors carry the command's stage name.
double cell_size_option(const std::string& text, const std::string& stage);

// What the options of `classify` bind to before they are checked.
struct ClassifyCli {
  classify::ClassifyOptions options;
  std::string cell_size = "40m";
  std::string src_nodata;  // --src-nodata VALUE (as `tile`)
  std::string reduce = "majority";
  bool no_context = false;
  bool no_window = false;
  bool cv_cells = false;
  bool no_balance = false;
  bool no_unknown = false;
  std::string heat_from = "argmax";
  std::vector<std::string> labels;  // --labels, repeatable
  GridCli grid;                     // --grid-origin, --grid-crs, --grid-from, --srcwin, --projwin
  std::string threads;              // --threads N | ALL_CPUS (empty: GDAL_NUM_THREADS, else ALL_CPUS)
};

// --threads (tile, classify, run): declared into desc, bound to `threads`; threads_option
// gives the number (core/Threads.hpp parse_threads; an empty --threads '' is refused).
void add_threads_option(po::options_description& desc, std::string& threads);
int threads_option(const po::variables_map& vm, const std::string& threads, const std::string& stage);

// Which options a stage declares: a command declares all of them, `run` leaves out the
// per-stage inputs and outputs (it names those files itself) and shared ones (--seed).
enum class StageScope { Command, Run };

void add_classify_options(po::options_description& desc, ClassifyCli& c, StageScope scope);
// Parses the units and checks combinations; stage names the command in errors.
void finish_classify_options(ClassifyCli& c, const po::variables_map& vm, const CommonOptions& common,
                             const std::string& stage);

struct PlanCli {
  pipeline::PlanOptions options;
  std::string order = "sequential", altitude = "40m", speed = "15m/s", hover = "2s",
              time_limit = "2s";
  std::vector<std::string> endurance, launch, start_cell;
  std::string launch_file;
  std::string record;  // --record FILE.sqlite
  bool with_return = false, no_return = false;
  std::string reserve = "0";
  std::string vehicle;  // --vehicle FILE or built-in name
  std::string threads;  // --threads N or ALL_CPUS (empty: GDAL_NUM_THREADS, else ALL_CPUS)
  std::string max_range, camera_hfov, camera_vfov, altitude_step, stagger, min_separation;
  std::string turnaround = "0";  // --turnaround (with --sorties)
  std::string footprint;  // --footprint (with --covered)
};

void add_plan_options(po::options_description& desc, PlanCli& p, StageScope scope);
void finish_plan_options(PlanCli& p, const po::variables_map& vm, const std::string& stage);

// The stderr lines that close `plan` and `run`: fleet totals, then one line per UAV.
std::vector<std::string> plan_summary_lines(const pipeline::PlannedMission& m);

}  // namespace heatcover::cli
