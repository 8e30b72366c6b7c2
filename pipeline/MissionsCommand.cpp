// heatcover missions FILE [--show ID]: lists or prints missions of a mission record; with
// --add ROUTES.geojson records routes planned earlier. A thin command over
// out::list_missions(), out::mission_json() and out::append_mission().
#include <cpl_json.h>

#include <cstdio>
#include <iostream>

#include "core/Error.hpp"
#include "core/Log.hpp"
#include "export/JsonText.hpp"
#include "export/MissionRecord.hpp"
#include "pipeline/Cli.hpp"
#include "pipeline/Commands.hpp"

namespace heatcover::cli {

int missions_command(int argc, char** argv) {
  const std::string stage = "missions";
  CommonOptions common;
  std::string file, add, heat;
  long long show = 0;
  bool json = false, waypoints = false;
  po::options_description desc("Options");
  desc.add_options()
      ("record", po::value(&file), "mission record (.sqlite / .gpkg)")
      ("show", po::value(&show), "print mission ID as JSON (mission, inputs with SHA-256, UAVs)")
      ("waypoints", po::bool_switch(&waypoints), "with --show: include every waypoint")
      ("json", po::bool_switch(&json), "list as JSON instead of a table")
      ("add", po::value(&add), "append the routes file ROUTES.geojson as a new mission (creates FILE)")
      ("heat", po::value(&heat), "with --add: the heat raster the routes were planned on (cells, grid CRS)");
  add_common_options(desc, common);
  po::positional_options_description pos;
  pos.add("record", 1);
  ParsedArgs args = parse(stage, argc, argv, desc, pos, common);
  if (args.help) {
    print_help(stage, "FILE [--show ID [--waypoints]] [--json] [--add ROUTES.geojson [--heat HEAT.tif]]",
               "Lists the missions of a mission record (one line each: id, created UTC, algorithm, UAVs, R,\n"
               "cover rate, length, inputs), prints one as JSON with --show, or records routes with --add.",
               desc);
    return 0;
  }
  if (file.empty()) fail(ExitCode::Usage, stage, "", "missing the mission record (heatcover missions FILE)");
  if (!add.empty()) {
    out::MissionRecord m;
    m.command_line = command_line();
    m.routes = out::read_routes_geojson(add, stage);
    m.inputs.push_back(out::describe_input(add, "routes", stage));
    m.cell_size_m = m.routes.cell_size_m;
    if (!heat.empty()) {
      geo::HeatReadOptions ro;
      ro.stage = stage;
      const auto raster = geo::read_heat_raster(heat, ro);
      m.inputs.push_back(out::describe_input(heat, "heat", stage));
      m.grid_crs_wkt = raster.grid.crs_wkt;
      m.cell_size_m = raster.grid.cell_size_m;
      m.cells = out::cells_from_heat(raster, m.routes, false, stage);
    }
    out::MissionRecordOptions ro;
    ro.stage = stage;
    const long long id = out::append_mission(file, m, ro);
    std::printf("%lld\n", id);
    log_info(stage, "recorded mission " + std::to_string(id) + " in " + file);
    return 0;
  }
  if (args.vm.count("show")) {
    std::cout << out::mission_json(file, show, waypoints, stage);
    return 0;
  }
  const auto missions = out::list_missions(file, stage);
  if (json) {
    CPLJSONArray a;
    for (const auto& m : missions) {
      CPLJSONObject o;
      o.Add("id", static_cast<GInt64>(m.id));
      o.Add("created_utc", m.created_utc);
      o.Add("algorithm", m.algorithm);
      o.Add("uav_count", m.uav_count);
      o.Add("total_reward", m.total_reward);
      o.Add("cover_rate", m.cover_rate);
      o.Add("total_length_m", m.total_length_m);
      o.Add("inputs", m.inputs);
      a.Add(o);
    }
    std::cout << out::json_text(a) << "\n";
    return 0;
  }
  std::printf("%-4s  %-20s  %-16s  %4s  %10s  %7s  %10s  %s\n", "id", "created_utc", "algorithm", "uavs", "R",
              "sigma", "length_m", "inputs");
  for (const auto& m : missions)
    std::printf("%-4lld  %-20s  %-16s  %4d  %10.1f  %7.4f  %10.0f  %s\n", m.id, m.created_utc.c_str(),
                m.algorithm.c_str(), m.uav_count, m.total_reward, m.cover_rate, m.total_length_m, m.inputs.c_str());
  return 0;
}

}  // namespace heatcover::cli
