#pragma once
// What `heatcover run` puts into its output folder, in one table: every file's name, the
// stage that writes it, the export format (for the files export_all() writes), when it is
// written and a one-line summary. run_mission() writes and moves exactly these files (a
// missing one is an internal error, exit 1, and DIR is left as it was), report.json lists
// them, and `run --help` and the summary print them.
#include <string>
#include <vector>

#include "export/Export.hpp"

namespace heatcover::pipeline {

// The names the run code itself writes under (the table uses the same constants).
namespace run_file {
inline const std::string cells = "cells.gpkg";
inline const std::string classes = "classes.gpkg";
inline const std::string heat = "heat.tif";
inline const std::string routes = "routes.geojson";
inline const std::string quicklook = "quicklook.png";
inline const std::string report = "report.json";
inline const std::string record = "mission.gpkg";
}  // namespace run_file

enum class RunOutputWhen {
  Always,
  WithImage,      // only when IMAGE is given (tile runs; not with --landcover alone)
  WithClassNames  // only when the heat raster has class names (heat.class.qml)
};

struct RunOutput {
  std::string name;           // the file name; per-UAV export files: the pattern ("uav<K>.plan")
  std::string writer;         // the stage that writes it: tile, classify, plan, export, run, record
  std::string export_format;  // written by export_all() in this registered format; "" otherwise
  RunOutputWhen when = RunOutputWhen::Always;
  std::string summary;        // one line for `run --help`
};

// Every output of run, in the folder's documented order.
const std::vector<RunOutput>& run_outputs();

// What decides the optional outputs.
struct RunFacts {
  bool image = true;        // IMAGE given (tile ran)
  bool class_names = true;  // the heat raster has class names
};
bool expected(const RunOutput& output, const RunFacts& facts);

// The file names run writes into DIR for these routes (per-UAV files expanded), in order.
// export_options decide the parts of routes over a waypoint ceiling (.kmz, .csv).
std::vector<std::string> run_output_names(const out::RoutesDocument& routes, const RunFacts& facts = {},
                                          const out::ExportOptions& export_options = out::ExportOptions{});
// Every name must be a file in work_dir, else Error(Internal, exit 1) "expected output was
// not written" naming dest_dir/name (a stage skipped a file of the table: a bug).
void require_run_outputs(const std::string& work_dir, const std::string& dest_dir,
                         const std::vector<std::string>& names);
// What run asks export_all() for: the table's export files and its quick look.
out::ExportAllOptions run_export_all_options(const out::ExportOptions& export_options);
// One line per output for `run --help`: name, writer, summary, condition.
std::string run_outputs_help();
// "cells.gpkg, classes.gpkg, ..., 6 x uav<K>.plan, ..." for the summary on stderr.
std::string run_outputs_summary(const out::RoutesDocument& routes, const RunFacts& facts,
                                const out::ExportOptions& export_options = out::ExportOptions{});

}  // namespace heatcover::pipeline
