// heatcover plan HEAT.tif -o ROUTES.geojson: a thin command over pipeline::plan_mission.
#include <iostream>

#include "core/AtomicOutput.hpp"
#include "core/Error.hpp"
#include "core/Log.hpp"
#include "export/MissionRecord.hpp"
#include "pipeline/Cli.hpp"
#include "pipeline/Commands.hpp"
#include "pipeline/CoveredCells.hpp"
#include "pipeline/MissionRecording.hpp"
#include "pipeline/PlanMission.hpp"
#include "pipeline/StageOptions.hpp"
#include "plan/PlannerRegistry.hpp"

namespace heatcover::cli {

int plan_command(int argc, char** argv) {
  CommonOptions common;
  PlanCli p;
  std::string output;
  bool list_algorithms = false;
  po::options_description desc("Options");
  desc.add_options()("output,o", po::value(&output), "routes GeoJSON to write (- = stdout)")
      ("algorithms", po::bool_switch(&list_algorithms),
       "list the planners on stdout (name TAB summary, the default first) and exit");
  add_plan_options(desc, p, StageScope::Command);
  add_common_options(desc, common);
  po::positional_options_description pos;
  pos.add("input", 1);
  ParsedArgs args = parse("plan", argc, argv, desc, pos, common);
  if (args.help) {
    print_help("plan", "HEAT.tif -o ROUTES.geojson [options]",
               "Plans UAV routes over a heat raster (MAEl-CPP) and writes them as GeoJSON (RFC 7946, WGS84).\n\n"
               "Algorithms (--algorithm; anytime: --time-limit or --iterations, Ctrl-C keeps the best plan so far):\n" +
                   plan::planners_help(),
               desc);
    return 0;
  }
  if (list_algorithms) {
    for (const auto& e : plan::planner_registry()) std::cout << e.name << '\t' << e.summary << '\n';
    return 0;
  }
  pipeline::PlanOptions& opt = p.options;
  if (opt.heat_path.empty()) fail(ExitCode::Usage, "", "no heat raster given (heatcover plan HEAT.tif -o ROUTES.geojson)");
  if (output.empty()) fail(ExitCode::Usage, "", "no output given (-o ROUTES.geojson, or -o - for stdout)");
  finish_plan_options(p, args.vm);
  pipeline::validate(opt);  // the library's range checks, before any file is touched

  // Refuse an existing output before any work is done.
  check_writable_target(output, common.overwrite);
  if (!p.record.empty()) out::check_record_appendable(p.record);
  const ProgressFn progress = make_progress(common);
  const pipeline::PlannedMission m = pipeline::plan_mission(opt, progress);
  out::RoutesWriteOptions wo;
  wo.overwrite = common.overwrite;
  out::write_routes_geojson(m.routes, output, wo);

  for (const auto& line : plan_summary_lines(m)) log_info(line);
  if (!p.record.empty()) {
    pipeline::RecordInputs inputs;
    inputs.files = {{"heat", opt.heat_path == "-" ? std::string() : opt.heat_path},
                    {"no-fly", opt.no_fly_path},
                    {"launch-file", p.launch_file},
                    {"resume", opt.resume_path}};
    for (const auto& c : opt.covered_sources)
      inputs.files.push_back({"covered", pipeline::parse_covered_source(c).path});
    out::MissionRecordOptions ro;
    const long long id = out::append_mission(
        p.record, pipeline::make_mission_record(m, opt, inputs, pipeline::plan_options_json(opt)), ro);
    log_info("recorded mission " + std::to_string(id) + " in " + p.record);
  }
  return 0;
}

}  // namespace heatcover::cli
