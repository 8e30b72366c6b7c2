// heatcover plan HEAT.tif -o ROUTES.geojson: a thin command over pipeline::plan_mission.
#include <cstdio>

#include "core/AtomicOutput.hpp"
#include "core/Error.hpp"
#include "core/Log.hpp"
#include "core/Units.hpp"
#include "geo/MissionVectors.hpp"
#include "pipeline/Cli.hpp"
#include "pipeline/Commands.hpp"
#include "pipeline/PlanMission.hpp"

namespace heatcover::cli {
namespace {

plan::FleetOrder parse_order(const std::string& s) {
  if (s == "round-robin") return plan::FleetOrder::RoundRobin;
  if (s == "sequential") return plan::FleetOrder::Sequential;
  fail(ExitCode::Usage, "plan", "", "--order '" + s + "': expected round-robin or sequential");
}

std::string summary_line(const pipeline::PlannedMission& m) {
  char buf[256];
  std::snprintf(buf, sizeof buf, "%s, %zu UAV%s: R = %.1f (%.1f%% of the bound %.1f), sigma = %.1f%% (%d of %d cells), length = %s",
                m.plan.algorithm.c_str(), m.fleet.uavs.size(), m.fleet.uavs.size() == 1 ? "" : "s",
                m.metrics.total_reward, 100 * m.metrics.bound_ratio, m.metrics.upper_bound,
                100 * m.metrics.cover_rate, m.metrics.covered_cells, m.graph.vertex_count(),
                format_length(m.metrics.total_length_m).c_str());
  return buf;
}

}  // namespace

int plan_command(int argc, char** argv) {
  CommonOptions common;
  pipeline::PlanOptions opt;
  std::string output, order = "sequential", altitude = "40m", speed = "15m/s", hover = "2s",
                      time_limit = "2s";
  std::vector<std::string> endurance, launch, start_cell;
  std::string launch_file;
  po::options_description desc("Options");
  desc.add_options()
      ("input", po::value(&opt.heat_path), "heat raster (GeoTIFF, one pixel per cell, heat in [0,1]); - = stdin")
      ("output,o", po::value(&output), "routes GeoJSON to write (- = stdout)")
      ("uavs", po::value(&opt.uavs), "number of UAVs (default: 1, or the count of repeated --launch/--start-cell/--endurance)")
      ("endurance", po::value(&endurance)->composing(), "per-UAV budget: a length (10.8km) or a flight time (25min); once for all, or once per UAV")
      ("algorithm", po::value(&opt.algorithm)->default_value("best"), "best (the optimiser, default), zigzag, greedy, heuristic-greedy or svrec")
      ("launch", po::value(&launch)->composing(), "launch point lon,lat (WGS84); once for all, or once per UAV")
      ("start-cell", po::value(&start_cell)->composing(), "start cell row,col; once for all, or once per UAV")
      ("seed", po::value(&opt.seed)->default_value(1), "seed for random start cells (without --launch/--start-cell)")
      ("altitude", po::value(&altitude), "flight altitude above launch (default 40m)")
      ("speed", po::value(&speed), "cruise speed (default 15m/s)")
      ("hover", po::value(&hover), "hover time over each covered cell (default 2s)")
      ("r-th", po::value(&opt.planner.r_th)->default_value(opt.planner.r_th), "SVReC skip threshold r_th")
      ("box", po::value(&opt.planner.box)->default_value(opt.planner.box), "SVReC VwRR box side in cells (odd)")
      ("order", po::value(&order), "fleet order: sequential (default: each UAV in turn plans its whole route) or round-robin (one step each in turn)")
      ("return", po::bool_switch(&opt.return_to_launch), "every UAV returns to its launch cell (the way back counts)")
      ("time-limit", po::value(&time_limit), "time limit for anytime optimisers (default 2s)")
      // Mission vectors (geo/MissionVectors.hpp).
      ("no-fly", po::value(&opt.no_fly_path), "no-fly zones: polygons in any OGR format and CRS (no waypoint or segment inside)")
      ("launch-file", po::value(&launch_file), "launch sites: points in any OGR format and CRS, optional integer field 'uavs'")
      ("iterations", po::value(&opt.planner.max_iterations), "optimiser iterations (reproducible runs; default: until --time-limit)");
  add_common_options(desc, common);
  po::positional_options_description pos;
  pos.add("input", 1);
  ParsedArgs args = parse("plan", argc, argv, desc, pos, common);
  if (args.help) {
    print_help("plan", "HEAT.tif -o ROUTES.geojson [options]",
               "Plans UAV routes over a heat raster (MAEl-CPP) and writes them as GeoJSON (RFC 7946, WGS84).",
               desc);
    return 0;
  }
  if (opt.heat_path.empty()) fail(ExitCode::Usage, "plan", "", "no heat raster given (heatcover plan HEAT.tif -o ROUTES.geojson)");
  if (output.empty()) fail(ExitCode::Usage, "plan", "", "no output given (-o ROUTES.geojson, or -o - for stdout)");
  for (const auto& e : endurance) opt.endurance.push_back(parse_budget(e, "endurance"));
  for (const auto& l : launch) opt.launch_lonlat.push_back(parse_lonlat(l, "launch"));
  for (const auto& s : start_cell) opt.start_cells.push_back(parse_rowcol(s, "start-cell"));
  if (!launch_file.empty()) {
    // One launch point per UAV from the file (a site's `uavs` field repeats it).
    if (!launch.empty()) fail(ExitCode::Usage, "plan", "", "give --launch or --launch-file, not both");
    opt.launch_lonlat = geo::launch_points_per_uav(geo::read_launch_file(launch_file, "plan"));
  }
  if (!args.vm.count("uavs")) {
    size_t n = 1;
    for (size_t k : {endurance.size(), opt.launch_lonlat.size(), start_cell.size()}) n = std::max(n, k);
    opt.uavs = int(n);
  }
  opt.altitude_m = parse_length_m(altitude, "altitude");
  opt.speed_mps = parse_speed_mps(speed, "speed");
  opt.hover_s = parse_duration_s(hover, "hover");
  opt.planner.order = parse_order(order);
  opt.planner.time_limit_s = parse_duration_s(time_limit, "time-limit");
  // --iterations alone: a fixed amount of work, the same plan on every machine.
  if (args.vm.count("iterations") && !args.vm.count("time-limit")) opt.planner.time_limit_s = 0;
  opt.planner.seed = opt.seed;

  // Refuse an existing output before any work is done.
  check_writable_target(output, common.overwrite, "plan");
  const ProgressFn progress = make_progress(common);
  const pipeline::PlannedMission m = pipeline::plan_mission(opt, progress);
  out::RoutesWriteOptions wo;
  wo.overwrite = common.overwrite;
  out::write_routes_geojson(m.routes, output, wo);

  log_info("plan", summary_line(m));
  for (size_t u = 0; u < m.fleet.uavs.size(); ++u) {
    const auto& um = m.metrics.uavs[u];
    char buf[200];
    std::snprintf(buf, sizeof buf, "uav %zu: start row %d col %d, R = %.1f, %d cells, %s, %s", u + 1,
                  m.fleet.uavs[u].start.row, m.fleet.uavs[u].start.col, um.reward, um.covered_cells,
                  format_length(um.length_m).c_str(), format_duration(um.duration_s).c_str());
    log_info("plan", buf);
  }
  return 0;
}

}  // namespace heatcover::cli
