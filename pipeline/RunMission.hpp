#pragma once
// `heatcover run` as a library call: tile, classify, plan and export in one process,
// everything into one output folder, plus the mission record. The folder's files are
// built in a hidden sibling folder and moved into place only when every stage succeeded,
// so a failure or Ctrl-C leaves the folder as it was.
#include <string>
#include <vector>

#include "classify/Classify.hpp"
#include "core/Progress.hpp"
#include "export/Export.hpp"
#include "pipeline/PlanMission.hpp"

namespace heatcover::pipeline {

struct RunOptions {
  std::string image;                    // IMAGE (optional with a land-cover raster)
  std::string output_dir;               // -o DIR
  classify::ClassifyOptions classify;   // labels / model / landcover and their options
  PlanOptions plan;                     // fleet, budgets, launches, algorithm
  out::ExportOptions export_options;    // firmware, DEM
  std::vector<std::string> records;     // extra mission records to append to (--record)
  std::string launch_file;              // recorded as an input when given
  // Samples per cell side of cells.gpkg's statistics (tile's --max-pixels-per-cell;
  // 0 = tile's default). run's --max-pixels-per-cell, when given, sets it and classify's.
  int cells_max_pixels_per_cell = 0;
  bool overwrite = false;
};

struct RunResult {
  classify::ClassifyResult classification;
  PlannedMission mission;
  long long mission_id = 0;             // id in DIR/mission.gpkg
  std::vector<std::string> files;       // what is in DIR now (pipeline/RunOutputs.hpp)
  std::string files_summary;            // the same, in short (run_outputs_summary)
};

// Every check that can be made before any work, one line each, Error(Usage) naming "run":
// -o DIR and IMAGE (or a land-cover raster) given, the classify, plan and export options
// (classify::validate, pipeline::validate, out::validate), --end rtl only with the return
// budgeted. run_mission calls it first.
void validate(const RunOptions& options);

RunResult run_mission(const RunOptions& options, const ProgressFn& progress);

}  // namespace heatcover::pipeline
