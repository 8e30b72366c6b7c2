// heatcover missions RECORD [--show ID]: lists or prints missions of a mission record; with
// --add ROUTES.geojson records routes planned earlier. A thin command over
// out::list_missions(), out::mission_json() and out::append_mission().
#include <cpl_json.h>

#include <cstdio>
#include <iostream>
#include <string>
#include <vector>

#include "core/CheckedFile.hpp"
#include "core/AtomicOutput.hpp"
#include "core/Error.hpp"
#include "core/Units.hpp"
#include "core/Log.hpp"
#include "export/JsonText.hpp"
#include "export/MissionRecord.hpp"
#include "export/RecordDetection.hpp"
#include "pipeline/Posterior.hpp"
#include "pipeline/Cli.hpp"
#include "pipeline/Commands.hpp"

namespace heatcover::cli {

namespace {

// v with `decimals` decimals right-aligned in `width` columns, or "-" there when v < 0 (unknown).
std::string number_or_dash(double v, int width, int decimals) {
  char b[48];
  if (v < 0) std::snprintf(b, sizeof b, "%*s", width, "-");
  else std::snprintf(b, sizeof b, "%*.*f", width, decimals, v);
  return b;
}

// --progress with a detection model (docs/detection.md): E and POS per mission and over the day.
void print_detection_progress(const std::string& file) {
  const auto det = out::record_detection_progress(file);
  if (!det.empty()) {
    std::printf("\n%-7s  %-11s  %7s  %12s  %8s  %12s  %8s\n", "mission", "model", "subject", "E", "POS", "E_day",
                "POS_day");
    for (const auto& d : det) {
      auto p4 = [](double v) { return number_or_dash(v, 8, 4); };
      std::printf("%-7lld  %-11s  %7s  %12.3f  %s  %12.3f  %s\n", d.mission, d.model.empty() ? "pod 1" : d.model.c_str(),
                  d.subject.empty() ? "-" : d.subject.c_str(), d.expected_reward, p4(d.pos).c_str(), d.day_expected_reward,
                  p4(d.day_pos).c_str());
    }
  }
}

// --posterior -o FILE.tif (pipeline/Posterior.hpp).
void write_posterior(const std::string& file, const std::string& output, const std::string& heat,
                     const CommonOptions& common) {
  pipeline::PosteriorOptions o;
  o.record_path = file;
  o.output = output;
  o.heat_path = heat;
  o.overwrite = common.overwrite;
  o.creation_options = common.creation_options;
  const auto r = pipeline::write_posterior(o);
  log_info("posterior heat (" + std::string(r.one_subject ? "one subject, normalised" : "many") + ") from " + r.heat_path +
           " after " + std::to_string(r.cells_passed) + " searched cells -> " + output);
}

// --progress: cells searched and R per mission and over the day, then E and POS.
void print_progress_table(const std::string& file) {
  const auto rows = out::record_progress(file);
  std::printf("%-7s  %7s  %12s  %12s  %7s  %12s  %7s\n", "mission", "cells", "R", "heat_total", "R/heat", "bound",
              "R/bound");
  for (const auto& r : rows) {
    auto num = [](double v) { return number_or_dash(v, 12, 3); };
    auto pct = [](double a, double b) {
      char t[32];
      if (b > 0) std::snprintf(t, sizeof t, "%6.1f%%", 100 * a / b);
      else std::snprintf(t, sizeof t, "%7s", "-");
      return std::string(t);
    };
    std::printf("%-7s  %7ld  %s  %s  %s  %s  %s\n", r.mission ? std::to_string(r.mission).c_str() : "all", r.cells,
                num(r.reward).c_str(), num(r.heat_total).c_str(), pct(r.reward, r.heat_total).c_str(),
                num(r.upper_bound).c_str(), pct(r.reward, r.upper_bound).c_str());
  }
  print_detection_progress(file);
}

// --positions-at T -o POSITIONS.csv: where each UAV of the mission is at T, for plan --resume.
void write_positions_at(const std::string& file, long long mission, const std::string& positions_at_text,
                        const std::string& output, const CommonOptions& common) {
  double t = 0;
  try {
    t = parse_duration_s(positions_at_text, "positions-at");
  } catch (const Error& e) {
    fail(ExitCode::Usage, "", e.message());
  }
  if (!(t >= 0)) fail(ExitCode::Usage, "", "--positions-at must not be negative");
  check_writable_target(output, common.overwrite);
  const long long id = mission > 0 ? mission : out::last_mission(file);
  const auto at = out::positions_at(file, id, t);
  std::string csv = "uav,lon,lat,endurance_left,sortie,mission,time_s\n";
  for (const auto& p : at) {
    char b[256];
    std::snprintf(b, sizeof b, "%d,%.7f,%.7f,%s,%d,%lld,%.3f\n", p.uav, p.lon, p.lat, p.endurance_left.c_str(), p.sortie,
                  id, t);
    csv += b;
  }
  AtomicOutput o(output, common.overwrite);
  write_file_checked(o.temp_path(), csv, output);
  o.commit();
  log_info(std::to_string(at.size()) + " UAVs of mission " + std::to_string(id) + " in flight at " +
                      format_duration(t) + " -> " + output);
}

// --add ROUTES.geojson [--heat HEAT.tif]: the routes as a new mission; prints its id.
void add_routes_as_mission(const std::string& file, const std::string& add, const std::string& heat) {
  out::MissionRecord m;
  m.command_line = command_line();
  m.routes = out::read_routes_geojson(add);
  m.inputs.push_back(out::describe_input(add, "routes"));
  m.cell_size_m = m.routes.cell_size_m;
  if (!heat.empty()) {
    geo::HeatReadOptions ro;
    const auto raster = geo::read_heat_raster(heat, ro);
    m.inputs.push_back(out::describe_input(heat, "heat"));
    m.grid_crs_wkt = raster.grid.crs_wkt;
    m.cell_size_m = raster.grid.cell_size_m;
    m.cells = out::cells_from_heat(raster, m.routes, false);
  }
  out::MissionRecordOptions ro;
  const long long id = out::append_mission(file, m, ro);
  std::printf("%lld\n", id);
  log_info("recorded mission " + std::to_string(id) + " in " + file);
}

// The list of missions: a table, or JSON with --json.
void print_missions(const std::string& file, bool json) {
  const auto missions = out::list_missions(file);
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
    return;
  }
  std::printf("%-4s  %-20s  %-16s  %4s  %10s  %7s  %10s  %s\n", "id", "created_utc", "algorithm", "uavs", "R",
              "sigma", "length_m", "inputs");
  for (const auto& m : missions)
    std::printf("%-4lld  %-20s  %-16s  %4d  %10.1f  %7.4f  %10.0f  %s\n", m.id, m.created_utc.c_str(),
                m.algorithm.c_str(), m.uav_count, m.total_reward, m.cover_rate, m.total_length_m, m.inputs.c_str());
}

}  // namespace

int missions_command(int argc, char** argv) {
  const std::string stage = "missions";
  CommonOptions common;
  std::string file, add, heat, output, positions_at_text;
  long long show = 0, mission = 0;
  bool json = false, waypoints = false, coverage = false, progress_table = false, posterior = false;
  po::options_description desc("Options");
  // RECORD is positional: --record means "append to this record" (plan, run), not "read".
  po::options_description hidden;
  hidden.add_options()("mission-record", po::value(&file), "mission record (.sqlite / .gpkg)");
  desc.add_options()
      ("show", po::value(&show), "print mission ID as JSON (mission, inputs with SHA-256, UAVs)")
      ("waypoints", po::bool_switch(&waypoints), "with --show: include every waypoint")
      ("json", po::bool_switch(&json), "list as JSON instead of a table")
      ("add", po::value(&add), "append the routes file ROUTES.geojson as a new mission (creates RECORD)")
      ("heat", po::value(&heat), "with --add: the heat raster the routes were planned on (cells, grid CRS)")
      ("coverage", po::bool_switch(&coverage), "write the cells searched over all missions (the coverage view) as polygons to -o FILE (.gpkg with a QGIS style)")
      ("positions-at", po::value(&positions_at_text), "write where each UAV of --mission (default the last) is at this time of its clock (e.g. 12min) to -o POSITIONS.csv, for plan --resume")
      ("mission", po::value(&mission), "with --positions-at: the mission (default the last)")
      ("posterior", po::bool_switch(&posterior), "write the heat after every recorded mission found no one, h x (1 - PODcum), to -o FILE.tif (docs/detection.md; --heat: another prior than the last mission's)")
      ("output,o", po::value(&output), "output file of --coverage or --positions-at");
  add_common_options(desc, common);
  po::options_description all;
  all.add(desc).add(hidden);
  po::positional_options_description pos;
  pos.add("mission-record", 1);
  // The old spelling `missions --record FILE` (read FILE) still parses, with a warning:
  // everywhere else --record FILE appends a mission to FILE.
  std::vector<std::string> arg_text(argv, argv + argc);
  bool deprecated_record = false;
  for (auto& a : arg_text) {
    if (a == "--record" || a.rfind("--record=", 0) == 0) {
      a.replace(0, 8, "--mission-record");
      deprecated_record = true;
    }
  }
  std::vector<char*> arg_ptrs;
  for (auto& a : arg_text) arg_ptrs.push_back(a.data());
  ParsedArgs args = parse(stage, argc, arg_ptrs.data(), all, pos, common);
  if (deprecated_record && !args.help)
    log_warning("--record FILE is deprecated here: give the record positionally (heatcover missions FILE); "
                       "--record means \"append the mission to FILE\" in plan and run");
  if (args.help) {
    print_help(stage, "RECORD [--show ID [--waypoints]] [--json] [--add ROUTES.geojson [--heat HEAT.tif]] [--progress] [--coverage -o FILE] [--positions-at T -o FILE] [--posterior -o FILE.tif]",
               "Lists the missions of a mission record (one line each: id, created UTC, algorithm, UAVs, R,\n"
               "cover rate, length, inputs), prints one as JSON with --show, or records routes with --add.\n"
               "--progress prints the cells searched and R per mission and overall (against the heat map's\n"
               "total and the plans' bounds, and E and POS with a detection model); --coverage -o FILE writes the\n"
               "searched cells as polygons; --posterior -o FILE.tif the heat after the recorded searches found no one.",
               desc);
    return 0;
  }
  if (file.empty()) fail(ExitCode::Usage, "", "missing the mission record (heatcover missions RECORD)");
  // --progress (a common option: missions has no long work to draw) prints the search's progress.
  progress_table = common.progress;
  if (int(coverage) + int(progress_table) + int(!positions_at_text.empty()) + int(!add.empty()) + int(args.vm.count("show") > 0) +
          int(posterior) > 1)
    fail(ExitCode::Usage, "", "give one of --add, --show, --coverage, --progress, --positions-at, --posterior");
  if ((coverage || !positions_at_text.empty() || posterior) && output.empty())
    fail(ExitCode::Usage, "", std::string(coverage ? "--coverage" : posterior ? "--posterior" : "--positions-at") + " needs -o FILE");
  if (!output.empty() && !coverage && positions_at_text.empty() && !posterior)
    fail(ExitCode::Usage, "", "-o applies to --coverage, --positions-at and --posterior");
  if (posterior) {
    check_writable_target(output, common.overwrite);
    write_posterior(file, output, heat, common);
    return 0;
  }
  if (coverage) {
    check_writable_target(output, common.overwrite);
    out::write_coverage_layer(file, output, common.output_format, common.overwrite);
    log_info("wrote the coverage of " + file + " to " + output);
    return 0;
  }
  if (progress_table) {
    print_progress_table(file);
    return 0;
  }
  if (!positions_at_text.empty()) {
    write_positions_at(file, mission, positions_at_text, output, common);
    return 0;
  }
  if (!add.empty()) {
    add_routes_as_mission(file, add, heat);
    return 0;
  }
  if (args.vm.count("show")) {
    std::cout << out::mission_json(file, show, waypoints);
    return 0;
  }
  print_missions(file, json);
  return 0;
}

}  // namespace heatcover::cli
